#include "messaging/dashboard/request_head.h"

#include <cstddef>
#include <optional>

namespace sampleline::messaging::dashboard {
namespace {

constexpr std::string_view kCrlf = "\r\n";

// RFC 7230 tchar: the characters of a method or a header name.
bool IsTokenChar(char c) {
  if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

bool IsToken(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!IsTokenChar(c)) return false;
  }
  return true;
}

// A header value may hold visible characters, spaces and tabs (and obs-text), no controls.
bool IsFieldValue(std::string_view s) {
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7f) return false;
  }
  return true;
}

char Lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

std::string LowerCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = Lower(c);
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool IsDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = Lower(c);
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Bytes a decoded path may hold: those of the page's file names (dashboard.cc) and '/'.
// No route matches another, so a path with one is answered 404 here.
bool IsPathByte(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' ||
         c == '.' || c == '_' || c == '-' || c == '~';
}

enum class PathResult { kOk, kMalformed, kUnroutable };

// The origin-form target's path (before '?' or '#'), percent-decoded once.
PathResult DecodePath(std::string_view target, std::string* path) {
  if (target.empty() || target.front() != '/') return PathResult::kMalformed;
  target = target.substr(0, target.find_first_of("?#"));
  bool routable = true;
  path->clear();
  for (std::size_t i = 0; i < target.size(); ++i) {
    char c = target[i];
    if (static_cast<unsigned char>(c) <= 0x20 || c == 0x7f) return PathResult::kMalformed;
    if (c == '%') {
      const int high = i + 2 < target.size() ? HexValue(target[i + 1]) : -1;
      const int low = high >= 0 ? HexValue(target[i + 2]) : -1;
      if (low < 0) return PathResult::kMalformed;
      c = static_cast<char>(high * 16 + low);
      i += 2;
    }
    routable = routable && IsPathByte(c);
    path->push_back(c);
  }
  return routable ? PathResult::kOk : PathResult::kUnroutable;
}

// "bytes=FIRST-LAST", "bytes=FIRST-" or "bytes=-SUFFIX", nothing else (no second range).
std::optional<std::string> SingleRange(std::string_view value) {
  constexpr std::string_view kUnit = "bytes=";
  if (value.size() < kUnit.size() || LowerCase(value.substr(0, kUnit.size())) != kUnit) {
    return std::nullopt;
  }
  const std::string_view spec = Trim(value.substr(kUnit.size()));
  const std::size_t dash = spec.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const std::string_view first = spec.substr(0, dash), last = spec.substr(dash + 1);
  // 18 digits stay below 2^63: httplib reads the numbers as signed 64-bit.
  const auto number = [](std::string_view s) {
    return s.empty() || (IsDigits(s) && s.size() <= 18);
  };
  if ((first.empty() && last.empty()) || !number(first) || !number(last)) return std::nullopt;
  if (!first.empty() && !last.empty() &&
      std::stoll(std::string(last)) < std::stoll(std::string(first))) {
    return std::nullopt;
  }
  return std::string(kUnit) + std::string(spec);
}

// The value lists gzip with a weight other than 0 ("gzip", "gzip;q=0.5"; not "gzip;q=0").
bool AcceptsGzip(std::string_view value) {
  while (!value.empty()) {
    const std::size_t comma = value.find(',');
    const std::string_view item = Trim(value.substr(0, comma));
    value = comma == std::string_view::npos ? std::string_view() : value.substr(comma + 1);
    const std::size_t semicolon = item.find(';');
    if (LowerCase(Trim(item.substr(0, semicolon))) != "gzip") continue;
    if (semicolon == std::string_view::npos) return true;
    const std::string weight = LowerCase(Trim(item.substr(semicolon + 1)));
    return !(weight.starts_with("q=0") && weight.find_first_not_of("0.", 3) == std::string::npos);
  }
  return false;
}

// What the header lines ask for, as far as it matters here.
struct HeaderFacts {
  bool malformed = false;
  bool body = false;
  bool close = false;
  bool keep_alive = false;
  bool gzip = false;
  int range_lines = 0;
  std::optional<std::string> range;
};

void ReadHeader(std::string_view name, std::string_view value, HeaderFacts* facts) {
  const std::string key = LowerCase(name);
  if (key == "content-length") {
    if (!IsDigits(value)) {
      facts->malformed = true;
    } else if (value.find_first_not_of('0') != std::string_view::npos) {
      facts->body = true;
    }
  } else if (key == "transfer-encoding") {
    facts->body = true;
  } else if (key == "connection") {
    const std::string tokens = LowerCase(value);
    facts->close = facts->close || tokens.find("close") != std::string::npos;
    facts->keep_alive = facts->keep_alive || tokens.find("keep-alive") != std::string::npos;
  } else if (key == "range") {
    ++facts->range_lines;
    facts->range = SingleRange(value);
  } else if (key == "accept-encoding") {
    facts->gzip = facts->gzip || AcceptsGzip(value);
  }
}

// The header lines of `block` after the request line; false if one cannot be read.
bool ReadHeaders(std::string_view lines, HeaderFacts* facts) {
  while (!lines.empty()) {
    const std::size_t end = lines.find(kCrlf);
    if (end == std::string_view::npos) return false;
    const std::string_view line = lines.substr(0, end);
    lines.remove_prefix(end + kCrlf.size());
    if (line.empty()) return lines.empty();  // the empty line ends the block
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos || !IsToken(line.substr(0, colon))) return false;
    const std::string_view value = Trim(line.substr(colon + 1));
    if (!IsFieldValue(value)) return false;
    ReadHeader(line.substr(0, colon), value, facts);
  }
  return false;  // no empty line
}

// The gatekeeper's answer to each refusal, in the order of RequestRefusal.
struct RefusalAnswer {
  int status;
  std::string_view reason, text;
};
constexpr RefusalAnswer kRefusalAnswers[] = {
    {400, "Bad Request", "malformed request\n"},
    {405, "Method Not Allowed", "only GET and HEAD\n"},
    {413, "Payload Too Large", "no request body is accepted\n"},
    {404, "Not Found", "not found\n"},
};

VettedRequest Refuse(RequestRefusal refusal) {
  const RefusalAnswer& answer = kRefusalAnswers[static_cast<std::size_t>(refusal)];
  VettedRequest r;
  r.refusal = refusal;
  r.status = answer.status;
  r.reason = answer.reason;
  r.text = answer.text;
  return r;
}

}  // namespace

VettedRequest VetRequestHead(std::string_view block) {
  const std::size_t line_end = block.find(kCrlf);
  if (line_end == std::string_view::npos) return Refuse(RequestRefusal::kMalformed);
  const std::string_view line = block.substr(0, line_end);
  const std::size_t first_space = line.find(' ');
  const std::size_t second_space =
      first_space == std::string_view::npos ? first_space : line.find(' ', first_space + 1);
  if (second_space == std::string_view::npos) return Refuse(RequestRefusal::kMalformed);
  const std::string_view method = line.substr(0, first_space);
  const std::string_view target = line.substr(first_space + 1, second_space - first_space - 1);
  const std::string_view version = line.substr(second_space + 1);
  if (!IsToken(method) || (version != "HTTP/1.1" && version != "HTTP/1.0")) {
    return Refuse(RequestRefusal::kMalformed);
  }
  std::string path;
  const PathResult path_result = DecodePath(target, &path);
  HeaderFacts facts;
  if (path_result == PathResult::kMalformed ||
      !ReadHeaders(block.substr(line_end + kCrlf.size()), &facts) || facts.malformed) {
    return Refuse(RequestRefusal::kMalformed);
  }
  // A body first: whatever the method, no worker is to wait for it.
  if (facts.body) return Refuse(RequestRefusal::kBody);
  if (method != "GET" && method != "HEAD") return Refuse(RequestRefusal::kMethod);
  if (path_result == PathResult::kUnroutable) return Refuse(RequestRefusal::kPath);

  VettedRequest r;
  r.admitted = true;
  r.kind = path == "/events" ? RequestKind::kEventStream : RequestKind::kOther;
  r.head = std::string(method) + " " + path + " " + std::string(version) + std::string(kCrlf);
  if (facts.close) {
    r.head += "Connection: close\r\n";
  } else if (facts.keep_alive) {
    r.head += "Connection: Keep-Alive\r\n";  // httplib keeps HTTP/1.0 open on this spelling
  }
  if (facts.range_lines == 1 && facts.range) {
    r.head += "Range: " + *facts.range + std::string(kCrlf);
  } else {
    r.range_dropped = facts.range_lines > 0;
  }
  if (facts.gzip) r.head += "Accept-Encoding: gzip\r\n";
  r.head += kCrlf;
  return r;
}

}  // namespace sampleline::messaging::dashboard
