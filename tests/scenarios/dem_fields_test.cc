// The dem.* keys bind the engines' configuration structs directly (issue 26: no mirror of
// them in scenarios/). This test reads the structs' definitions from their headers, so a
// member added to dem::DemConfig (or to the LIGGGHTS engine's own settings) without a
// schema row, or a row whose member no engine reads, fails here without anyone updating
// a list of fields. What is deliberately not a key is listed below, each with why.

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/schema.h"

namespace sampleline::scenarios {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The source without its comments (string and character literals kept, so that a "//" in
// one is not taken for a comment).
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

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

struct Member {
  std::string type;  // as written, without qualifiers of the name ("DemMaterial", "double")
  std::string name;
};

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
  while (begin > 0 && (std::isalnum(static_cast<unsigned char>(declarator[begin - 1])) ||
                       declarator[begin - 1] == '_')) {
    --begin;
  }
  m.name = declarator.substr(begin, end - begin);
  std::string type = Trim(declarator.substr(0, begin));
  if (const std::size_t q = type.rfind("::"); q != std::string::npos) type = type.substr(q + 2);
  m.type = type;
  return !m.name.empty() && !m.type.empty();
}

// Every struct of `src` (comments stripped) with its data members, in order.
std::map<std::string, std::vector<Member>> ParseStructs(const std::string& src) {
  const std::string code = StripComments(src);
  std::map<std::string, std::vector<Member>> out;
  std::size_t pos = 0;
  while ((pos = code.find("struct ", pos)) != std::string::npos) {
    if (pos > 0 &&
        (std::isalnum(static_cast<unsigned char>(code[pos - 1])) || code[pos - 1] == '_')) {
      pos += 7;
      continue;
    }
    std::size_t i = pos + 7;
    std::string name;
    while (i < code.size() && std::isspace(static_cast<unsigned char>(code[i]))) ++i;
    while (i < code.size() &&
           (std::isalnum(static_cast<unsigned char>(code[i])) || code[i] == '_')) {
      name += code[i++];
    }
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

// The member paths of struct `root` below `prefix`, nested structs of the same header
// expanded ("dem.material.restitution").
void Leaves(const std::map<std::string, std::vector<Member>>& structs, const std::string& root,
            const std::string& prefix, std::vector<std::string>& out) {
  for (const Member& m : structs.at(root)) {
    if (structs.count(m.type) && m.type != root) {
      Leaves(structs, m.type, prefix + m.name + ".", out);
    } else {
      out.push_back(prefix + m.name);
    }
  }
}

// Members that are deliberately not scenario keys, and why.
const std::map<std::string, std::string>& NotKeys() {
  static const std::map<std::string, std::string> kNotKeys = {
      {"dem.parallel_min_pairs_per_thread", "a work-sharing threshold: same result either way"},
      {"dem.vtk_dir", "output, not physics: `run --vtk` sets it"},
      {"dem.vtk_every_steps", "output, not physics: the VTK frames' spacing"},
      {"dem.discharge.belt_speed_m_per_s", "the plant's belts.belt_2.speed (twin/dem_factory)"},
      {"dem.discharge.belt_width_m", "the plant's belts.belt_2.width (twin/dem_factory)"},
      {"liggghts.dem", "the scenario's dem.* (twin/dem_factory)"},
      {"liggghts.liggghts_program", "the program on PATH"},
      {"liggghts.mpirun_program", "the program on PATH"},
      {"liggghts.work_dir", "where a run writes (twin/dem_factory's work_dir)"},
      {"liggghts.keep_files", "compare-pass --keep-liggghts-files"},
      {"liggghts.time_step_s", "0: LIGGGHTS' own resolving step"},
      {"liggghts.slice_s", "compare-pass --liggghts-slice-s"},
      {"liggghts.max_wall_s", "a run's wall-clock cap, not physics"},
  };
  return kNotKeys;
}

struct Header {
  std::string root_struct;
  std::string prefix;  // the Scenario member holding it, with a dot
  std::string text;
};

std::vector<Header> EngineHeaders() {
  const fs::path src = SAMPLELINE_SOURCE_DIR;
  return {{"DemConfig", "dem.", ReadText(src / "dem/dem_config.h")},
          {"LiggghtsConfig", "liggghts.", ReadText(src / "dem/liggghts/liggghts_config.h")}};
}

// What is wrong between the headers' members and the schema's rows (empty: nothing).
std::vector<std::string> FieldProblems(const std::vector<Header>& headers) {
  std::vector<std::string> members;
  for (const Header& h : headers) {
    const auto structs = ParseStructs(h.text);
    if (!structs.count(h.root_struct)) return {h.root_struct + " not found"};
    Leaves(structs, h.root_struct, h.prefix, members);
  }
  std::map<std::string, std::vector<std::string>> rows;  // member -> keys binding it
  for (const detail::Param& p : detail::Schema()) {
    if (!p.member.empty()) rows[p.member].push_back(p.key);
  }
  std::vector<std::string> problems;
  const std::set<std::string> known(members.begin(), members.end());
  for (const std::string& m : members) {
    const bool exempt = NotKeys().count(m) > 0;
    const std::size_t n = rows.count(m) ? rows.at(m).size() : 0;
    if (!exempt && n == 0) problems.push_back(m + " has no schema row");
    if (exempt && n > 0) problems.push_back(m + " is listed as no key but has a row");
    if (n > 1) problems.push_back(m + " is bound by more than one row");
  }
  for (const auto& [m, keys] : rows) {
    if (!known.count(m)) problems.push_back(keys[0] + " binds " + m + ", not a parsed member");
  }
  for (const auto& [m, why] : NotKeys()) {
    if (!known.count(m)) problems.push_back("the no-key entry " + m + " is no member");
  }
  return problems;
}

TEST(SchemaDemFields, EveryEngineMemberHasItsRow) {
  const auto problems = FieldProblems(EngineHeaders());
  for (const std::string& p : problems) ADD_FAILURE() << p;
}

TEST(SchemaDemFields, EveryDemKeyBindsAMember) {
  int keys = 0;
  for (const detail::Param& p : detail::Schema()) {
    if (p.key.rfind("dem.", 0) != 0) continue;
    ++keys;
    EXPECT_FALSE(p.member.empty()) << p.key << ": built without SAMPLELINE_MEMBER";
  }
  EXPECT_GT(keys, 30);
}

// The check sees what a header change does: a member added without a row fails it, one
// in a comment does not.
TEST(SchemaDemFields, AMemberWithoutARowIsFound) {
  std::vector<Header> headers = EngineHeaders();
  std::string& text = headers[0].text;
  const std::string anchor = "struct DemConfig {";
  const std::size_t at = text.find(anchor);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + anchor.size(),
              "\n  // double commented_out = 1.0;\n  /* int also_not = 2; */\n"
              "  double dummy_field_m = 0.5;\n");
  EXPECT_EQ(FieldProblems(headers),
            std::vector<std::string>{"dem.dummy_field_m has no schema row"});
  const std::string knobs = "struct ContactKnobs {";
  text.insert(text.find(knobs) + knobs.size(), "\n  bool nested_dummy = false;\n");
  EXPECT_EQ(FieldProblems(headers),
            (std::vector<std::string>{"dem.dummy_field_m has no schema row",
                                      "dem.knobs.nested_dummy has no schema row"}));
}

// Every member a row binds is read by an engine: its name appears as a member access in
// the engines' sources (dem/, the configuration headers aside).
TEST(SchemaDemFields, EveryBoundMemberHasAConsumer) {
  const fs::path dem = fs::path(SAMPLELINE_SOURCE_DIR) / "dem";
  std::string sources;
  for (const auto& e : fs::recursive_directory_iterator(dem)) {
    const fs::path& p = e.path();
    if (p.extension() != ".cc" && p.extension() != ".h") continue;
    if (p.filename() == "dem_config.h" || p.filename() == "liggghts_config.h") continue;
    sources += StripComments(ReadText(p));
  }
  int checked = 0;
  for (const detail::Param& p : detail::Schema()) {
    if (p.member.empty()) continue;
    const std::string leaf = p.member.substr(p.member.rfind('.') + 1);
    bool read = false;
    for (std::size_t at = sources.find(leaf); at != std::string::npos && !read;
         at = sources.find(leaf, at + 1)) {
      const std::size_t after = at + leaf.size();
      const bool whole =
          after >= sources.size() ||
          !(std::isalnum(static_cast<unsigned char>(sources[after])) || sources[after] == '_');
      read = whole && at >= 2 && (sources[at - 1] == '.' || sources.compare(at - 2, 2, "->") == 0);
    }
    EXPECT_TRUE(read) << p.key << " binds " << p.member << ", which no engine source reads";
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace sampleline::scenarios
