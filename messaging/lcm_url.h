#pragma once

// LCM provider URLs, "scheme://ADDRESS?key=value&key=value", split once for every parser.

#include <string>
#include <utility>
#include <vector>

namespace sampleline::messaging {

struct LcmUrlParts {
  std::string address;                                       // between "scheme://" and '?'
  std::vector<std::pair<std::string, std::string>> options;  // in order; "" for a bare key
};

/// `url` must start with `scheme` ("udpm://", "file://"); the caller checked it.
LcmUrlParts SplitLcmUrl(const std::string& url, const std::string& scheme);

}  // namespace sampleline::messaging
