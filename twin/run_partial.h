#pragma once

// What a run that stopped early (interrupt.h: SIGINT, SIGTERM) completed and what it
// missed: the replicate that was running when it stopped keeps the cycles it had
// completed, the replicates after it never ran. results.json's `partial` member, the
// report's banner and the terminal's line all come from here (docs/outputs.md, "An
// interrupted run"); a partial run is never taken as done by `run --resume` or a sweep.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "twin/cycle_ranges.h"
#include "twin/run_results.h"

namespace sampleline::twin {

/// A replicate the run did not complete: stopped midway (`started`) or never run.
struct ReplicateShortfall {
  int replicate = 0;  // 0-based
  bool started = false;
  int cycles_completed = 0;
  CycleRanges missed_cycles;  // 0-based
};

/// Every replicate an interrupted run did not complete, in order (none for a complete run).
std::vector<ReplicateShortfall> Shortfalls(const RunResults& results);

/// {reason, replicates_planned, replicates_completed, missed: [{replicate, started,
/// cycles_completed, missed_cycles: [[first, last], ...]}]}, indices 0-based or, with
/// `human_numbers`, counted from 1 (the report); null for a complete run.
nlohmann::json PartialJson(const RunResults& results, bool human_numbers);

/// A partial run's verdict (VerdictJson's object) says so: overall "partial", and the
/// headline starts with what was missed. Unchanged for a complete run.
void MarkVerdictPartial(const RunResults& results, nlohmann::json* verdict);

/// One line for people: "interrupted by SIGINT: 1 of 3 replicates completed; replicate 2
/// stopped after 2 of 5 cycles (cycles 3-5 not completed); replicate 3 not run".
std::string PartialSummary(const RunResults& results);

}  // namespace sampleline::twin
