#include "scenarios/override.h"

#include "scenarios/scenario_error.h"

namespace sampleline::scenarios {

std::vector<Override> ParseOverrides(const std::vector<std::string>& flags) {
  std::vector<Override> out;
  for (const std::string& flag : flags) {
    const std::string origin = "--set " + flag;
    const std::size_t eq = flag.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ScenarioError(origin, 0, 0, "", "", "expected KEY=VALUE",
                          "a key listed by 'sampleline describe', '=', a value");
    out.push_back({flag.substr(0, eq), flag.substr(eq + 1), origin});
  }
  return out;
}

}  // namespace sampleline::scenarios
