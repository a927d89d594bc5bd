#pragma once

// Two halves of loading a scenario, for the sweep loader: the file's keys, then (after a
// sweep's own keys) the overrides, the required keys and the cross-field checks.

#include <string>
#include <vector>

#include "scenarios/override.h"
#include "scenarios/scenario_config.h"

namespace sampleline::scenarios::detail {

Scenario ParseUnvalidated(const std::string& text, const std::string& file);
void Finish(Scenario& sc, const std::vector<Override>& overrides);

}  // namespace sampleline::scenarios::detail
