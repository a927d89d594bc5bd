#pragma once

// JSON pieces that results.json and the report page both carry: the scenario as run and
// the verdict's findings.

#include <nlohmann/json.hpp>
#include <vector>

#include "plant_models/cutter_at_stream.h"
#include "scenarios/scenario.h"
#include "twin/run_results.h"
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

/// The checks of every cycle counted once (check_rates.h), results.json's
/// `cycle_check_rates` (docs/outputs.md): {checked, passed, warned, failed, cycles,
/// cycles_failed, cycle_failure_rate: {rate, lower, upper, confidence}, by_check: [{rule,
/// margin_unit, checked, passed, warned, failed, failure_rate: {...}, margin_min, margin_p5,
/// margin_median, worst_failure: {replicate, cycle, margin, lost_kg, increment_kg,
/// lost_pct_of_increment} or null}]}; replicate and cycle as VerdictJson numbers them.
nlohmann::json CheckRatesJson(const CheckRates& rates, bool human_numbers);
/// {checked, passed, warned, failed}.
nlohmann::json CountsJson(const CheckCounts& counts);

/// A class's expected particle count in a replicate's composite and whether it resolves the
/// class (plant_models/expected_counts.h): {per_replicate, per_cycle, threshold, unresolved,
/// cycles_to_resolve, replicates_to_resolve}.
nlohmann::json ExpectedCountJson(const ClassStats& stats);

/// The cutters where they meet the stream (plant_models/cutter_at_stream.h):
/// [{cutter, inner_radius_mm, outer_radius_mm (null: linear), opening_inner_mm,
/// opening_outer_mm, speed_inner_m_per_s, speed_outer_m_per_s, rotor_rad_per_s and
/// sector_deg (null: linear)}, ...].
nlohmann::json CuttersJson(const std::vector<plant::CutterAtStream>& cutters);

}  // namespace sampleline::twin
