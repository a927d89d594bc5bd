#pragma once

// The study's table of a run's extraction per size class, as `run` prints it.

#include <ostream>

#include "twin/run_results.h"

namespace sampleline::twin {

/// One row per replicate, then target, mean, 95 % half-width, limits, standard deviation
/// and variance; one column per size class.
void PrintSummaryTable(const RunResults& results, std::ostream& out);

}  // namespace sampleline::twin
