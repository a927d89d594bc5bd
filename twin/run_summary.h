#pragma once

// What `run` prints: the run's identity, per cycle (or summarised over many) the vezin
// increments, the sample mass and the timing verdict, the extraction table, the timing
// checks by rule, the sampling rules, the alarms with their times, the warnings, and
// last the overall verdict with the reasons for a failure.

#include <ostream>
#include <string>

#include "twin/run_results.h"
#include "twin/verdict.h"

namespace sampleline::twin {

/// Up to this many replicate x cycle rows the cycle table lists each; beyond it, a
/// summary (min, mean, max) and the cycles that failed.
inline constexpr int kMaxCycleRows = 12;

/// Everything but the overall verdict.
void PrintRunSummary(const RunResults& results, const RunVerdict& verdict, std::ostream& out);

/// The reasons for a failure (one line each, at most 12 and a count of the rest) and
/// then one line "Overall: ...", the last line `run` prints; for an interrupted run
/// (`partial`: run_partial.h, PartialSummary) "Overall: PARTIAL: <partial>; of what
/// completed, <verdict>".
void PrintOverall(const RunVerdict& verdict, std::ostream& out, const std::string& partial = "");

}  // namespace sampleline::twin
