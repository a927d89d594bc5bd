#include "messaging/lcm_url.h"

#include <sstream>

namespace sampleline::messaging {

LcmUrlParts SplitLcmUrl(const std::string& url, const std::string& scheme) {
  LcmUrlParts out;
  std::string rest = url.substr(scheme.size());
  std::string query;
  if (const auto q = rest.find('?'); q != std::string::npos) {
    query = rest.substr(q + 1);
    rest.resize(q);
  }
  out.address = rest;
  std::istringstream options(query);
  std::string option;
  while (std::getline(options, option, '&')) {
    if (option.empty()) continue;
    const auto eq = option.find('=');
    out.options.emplace_back(option.substr(0, eq),
                             eq == std::string::npos ? "" : option.substr(eq + 1));
  }
  return out;
}

}  // namespace sampleline::messaging
