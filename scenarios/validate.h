#pragma once

// The cross-field checks of a scenario (validate.cc), apart from the checks of one key
// against its own range (the reader's, from the schema).

#include "scenarios/scenario_config.h"

namespace sampleline::scenarios {

/// The cross-field checks (the one place for them), after every change (also run by
/// LoadScenario). Each error is located at the key it blames (Scenario::where).
void ValidateScenario(const Scenario& scenario);

}  // namespace sampleline::scenarios
