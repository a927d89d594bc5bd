#pragma once

// What a sweep leaves behind (twin/sweep.h runs it): its points' results and, for a
// complete sweep, each point's name, values and verdict (sweep_verdict.h).

#include <filesystem>
#include <string>
#include <vector>

#include "twin/run_results.h"
#include "twin/sweep_verdict.h"

namespace sampleline::twin {

struct SweepOutcome {
  std::string name;
  std::filesystem::path dir;
  std::vector<RunResults> points;
  /// Per point: its folder's name, its values (value_2: a grid's second parameter) and its
  /// verdict (from its results.json). Set for a complete sweep.
  std::string parameter, parameter_2;  // parameter_2 "": one parameter
  std::vector<std::string> point_names;
  std::vector<double> values, values_2;
  std::vector<SweepPointVerdict> verdicts;
  int resumed = 0;  // points taken from an earlier, interrupted run
  int ran = 0;
  double wall_seconds = 0.0;
  /// Why the sweep stopped before every point was done ("" : it is complete), and the
  /// points it left to a rerun (stopped midway, or not run).
  std::string interrupted;
  std::vector<std::string> unfinished;

  int FailedPoints() const {
    int failed = 0;
    for (const SweepPointVerdict& v : verdicts) failed += v.failed ? 1 : 0;
    return failed;
  }
};

}  // namespace sampleline::twin
