#pragma once

// A `--set KEY=VALUE` flag: one key over a loaded file, before validation.

#include <string>
#include <vector>

namespace sampleline::scenarios {

/// One `--set KEY=VALUE` flag: applied over the loaded file before validation.
struct Override {
  std::string key;
  std::string value;   // YAML text: a number, a word, or a flow list for list keys
  std::string origin;  // "--set KEY=VALUE", as the user typed it (for messages)
};

/// Parses the text of `--set` flags ("KEY=VALUE"). @throws ScenarioError naming the flag.
std::vector<Override> ParseOverrides(const std::vector<std::string>& flags);

}  // namespace sampleline::scenarios
