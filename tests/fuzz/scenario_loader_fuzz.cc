// Fuzz target: the scenario loader and the run budget (docs/reliability.md).
//
// Contract under test (scenarios/scenario.h, twin/run_budget.h): for any bytes,
// LoadScenarioText either returns a scenario or throws ScenarioError, and CheckRunBudget
// on what loads either returns or throws ScenarioError. Any other exception escapes and
// is a finding (libFuzzer reports it as a crash), as is a crash, a sanitizer report, a
// hang (-timeout) or unbounded memory (-rss_limit_mb).

#include <cstddef>
#include <cstdint>
#include <string>

#include "scenarios/scenario.h"
#include "twin/run_budget.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sampleline::scenarios::Scenario scenario;
  try {
    scenario = sampleline::scenarios::LoadScenarioText(text, "fuzz.yaml");
  } catch (const sampleline::scenarios::ScenarioError&) {
    return 0;  // rejected with a located error: the expected outcome for most inputs
  }
  try {
    sampleline::twin::CheckRunBudget(scenario, sampleline::twin::RunCaps{});
  } catch (const sampleline::scenarios::ScenarioError&) {
    // Refused before any work.
  }
  return 0;
}
