#include "tests/scenarios/struct_fields.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace sampleline::scenarios::struct_fields {
namespace {

bool IsWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

// One data member from a member declaration ("double x = 1.0", "BeltConfig b{...}"); none
// for functions, types, aliases and access labels.
bool ParseMember(std::string decl, Member& m) {
  decl = Trim(decl);
  for (const char* skip :
       {"enum ", "struct ", "class ", "using ", "static ", "friend ", "typedef ", "template"}) {
    if (decl.rfind(skip, 0) == 0) return false;
  }
  const std::size_t init = decl.find_first_of("={");
  std::string declarator = Trim(decl.substr(0, init));
  if (declarator.empty() || declarator.find('(') != std::string::npos || declarator.back() == ':') {
    return false;
  }
  std::size_t end = declarator.size();
  std::size_t begin = end;
  while (begin > 0 && IsWordChar(declarator[begin - 1])) --begin;
  m.name = declarator.substr(begin, end - begin);
  std::string type = Trim(declarator.substr(0, begin));
  if (const std::size_t q = type.rfind("::"); q != std::string::npos) type = type.substr(q + 2);
  m.type = type;
  return !m.name.empty() && !m.type.empty();
}

}  // namespace

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string StripComments(const std::string& src) {
  std::string out;
  for (std::size_t i = 0; i < src.size(); ++i) {
    if (src.compare(i, 2, "//") == 0) {
      while (i < src.size() && src[i] != '\n') ++i;
      out += '\n';
    } else if (src.compare(i, 2, "/*") == 0) {
      const std::size_t end = src.find("*/", i + 2);
      i = end == std::string::npos ? src.size() : end + 1;
      out += ' ';
    } else if (src[i] == '"' || src[i] == '\'') {
      const char quote = src[i];
      out += src[i];
      for (++i; i < src.size() && src[i] != quote; ++i) {
        if (src[i] == '\\') out += src[i++];
        out += src[i];
      }
      if (i < src.size()) out += src[i];
    } else {
      out += src[i];
    }
  }
  return out;
}

Structs ParseStructs(const std::string& src) {
  const std::string code = StripComments(src);
  Structs out;
  std::size_t pos = 0;
  while ((pos = code.find("struct ", pos)) != std::string::npos) {
    if (pos > 0 && IsWordChar(code[pos - 1])) {
      pos += 7;
      continue;
    }
    std::size_t i = pos + 7;
    std::string name;
    while (i < code.size() && std::isspace(static_cast<unsigned char>(code[i]))) ++i;
    while (i < code.size() && IsWordChar(code[i])) name += code[i++];
    while (i < code.size() && std::isspace(static_cast<unsigned char>(code[i]))) ++i;
    pos = i;
    if (name.empty() || i >= code.size() || code[i] != '{') continue;  // a declaration
    std::vector<Member>& members = out[name];
    int depth = 1;
    std::string decl;
    for (++i; i < code.size() && depth > 0; ++i) {
      const char c = code[i];
      if (c == '{') ++depth;
      if (c == '}') --depth;
      if (depth == 0) break;
      decl += c;
      // A declaration ends at ';' in the struct's own braces, or where a member function's
      // body closes.
      const bool body_closed = c == '}' && depth == 1 && decl.find(')') < decl.find('{');
      if ((c == ';' && depth == 1) || body_closed) {
        if (c == ';') decl.pop_back();
        Member m;
        if (ParseMember(decl, m)) members.push_back(m);
        decl.clear();
      }
    }
    pos = i;
  }
  return out;
}

std::vector<std::string> MemberPaths(const Structs& structs, const std::string& root,
                                     const std::string& prefix) {
  std::vector<std::string> out;
  for (const Member& m : structs.at(root)) {
    if (structs.count(m.type) && m.type != root) {
      const std::vector<std::string> inner = MemberPaths(structs, m.type, prefix + m.name + ".");
      out.insert(out.end(), inner.begin(), inner.end());
    } else {
      out.push_back(prefix + m.name);
    }
  }
  return out;
}

std::vector<std::string> BindingProblems(const std::vector<std::string>& members, const Rows& rows,
                                         const NotKeys& not_keys) {
  std::vector<std::string> problems;
  const std::set<std::string> known(members.begin(), members.end());
  for (const std::string& m : members) {
    const bool exempt = not_keys.count(m) > 0;
    const std::size_t n = rows.count(m) ? rows.at(m).size() : 0;
    if (!exempt && n == 0) problems.push_back(m + " has no schema row");
    if (exempt && n > 0) problems.push_back(m + " is listed as no key but has a row");
    if (n > 1) problems.push_back(m + " is bound by more than one row");
  }
  for (const auto& [m, keys] : rows) {
    if (!known.count(m)) problems.push_back(keys[0] + " binds " + m + ", not a parsed member");
  }
  for (const auto& [m, why] : not_keys) {
    if (!known.count(m)) problems.push_back("the no-key entry " + m + " is no member");
  }
  return problems;
}

std::string SourcesBelow(const std::vector<std::filesystem::path>& dirs,
                         const std::set<std::string>& skip) {
  std::vector<std::filesystem::path> files;
  for (const std::filesystem::path& dir : dirs) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
      const std::filesystem::path& p = e.path();
      if (p.extension() != ".cc" && p.extension() != ".h") continue;
      if (skip.count(p.filename().string())) continue;
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  std::string sources;
  for (const std::filesystem::path& p : files) sources += StripComments(ReadText(p));
  return sources;
}

bool ReadsAsMember(const std::string& code, const std::string& name) {
  for (std::size_t at = code.find(name); at != std::string::npos; at = code.find(name, at + 1)) {
    const std::size_t after = at + name.size();
    const bool whole = after >= code.size() || !IsWordChar(code[after]);
    if (whole && at >= 2 && (code[at - 1] == '.' || code.compare(at - 2, 2, "->") == 0)) {
      return true;
    }
  }
  return false;
}

}  // namespace sampleline::scenarios::struct_fields
