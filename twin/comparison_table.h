#pragma once

// What `compare` prints: first, when the what-if fails a check the baseline passes, one
// line that says so; then the two runs' identity and the common random numbers' check
// upstream of the change; the per-class table (each run's mean, the paired difference per
// replicate, its mean, 95 % interval, p, significance and the replicates needed); the
// per-cycle figures side by side (increments, sample, timing margins); the timing checks
// and sampling rules of both; both verdicts; and last "Overall: ...".

#include <ostream>
#include <string>

#include "twin/comparison.h"

namespace sampleline::twin {

/// "WHAT-IF FAILS WHERE THE BASELINE PASSES: timing increment_tail_before_vezin_stop (3),
/// ..." or "" when it fails nothing new.
std::string NewFailuresLine(const Comparison& c);

/// Everything but the last line.
void PrintComparison(const Comparison& c, std::ostream& out);

/// "Overall: ..." (both pass, or which failed), the last line `compare` prints.
void PrintComparisonOverall(const Comparison& c, std::ostream& out);

}  // namespace sampleline::twin
