#pragma once

// JSON pieces that results.json and the report page both carry: the scenario as run and
// the verdict's findings.

#include <nlohmann/json.hpp>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/verdict.h"

namespace sampleline::twin {

/// [{key, unit, value, default, is_default}, ...]
nlohmann::json ParametersJson(const std::vector<scenarios::ResolvedParameter>& parameters);
/// ParametersJson read back. @throws nlohmann::json::exception when malformed.
std::vector<scenarios::ResolvedParameter> ParametersFromJson(const nlohmann::json& array);

/// {overall, headline, failures: [...], warnings: [...]}; replicate and cycle as 0-based
/// indices (results.json, like the LCM messages) or, with `human_numbers`, counted from 1
/// (the report page). Absent ones are null.
nlohmann::json VerdictJson(const RunVerdict& verdict, bool human_numbers);

}  // namespace sampleline::twin
