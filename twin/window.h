#pragma once

// `sampleline window` (issue 27 item 3): the range of one setting inside which every timing
// check and sampling rule holds, at a failure rate of at most `max_failure_rate` of the
// cycles, under the scenario's feed fluctuation and the pile's randomness.
//
// 1. The closed forms (window_prediction.h) over `grid` values of the range: a sampling rule
//    that fails at every one is reported up front as independent of the key (and left out
//    of what the window asks); the longest run of values predicted to hold is the bracket,
//    its edges refined on the closed forms to the bit, each with the check that limits it.
// 2. The simulation confirms and refines: the bracket's centre must hold; from each
//    predicted edge it steps out (doubling) until a setting fails or the range ends, then
//    bisects between the last holding and the first failing setting to `tolerance`. Every
//    setting runs 1 replicate of `cycles` cycles with the same seed (common random numbers:
//    the settings differ only in the key). A setting holds when each timing check's point
//    estimate failed / checked is at most the limit (the 95 % upper bound is reported
//    beside it: with 0 failures of 1000 cycles it is 0.37 %, above the default 0.1 %, so
//    an upper-bound criterion would need 3 689 failure-free cycles before any setting could
//    hold), no dependent sampling rule fails and nothing else failed (an alarm, a cycle
//    without increment). docs/window.md.
// The settings share one cache of the burdens' trips (plant::PileTripCache, keyed by their
// exact inputs): a key that leaves the belts as they are (the vezin's) computes each
// cycle's trip once for the whole window; results are the same bits as without it.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/interrupt.h"
#include "twin/sweep_verdict.h"
#include "twin/twin.h"

namespace sampleline::twin {

struct WindowOptions {
  std::string key;
  std::optional<double> range_low, range_high;  // default: half to twice the scenario's value
  int cycles = 1000;
  double max_failure_rate = 0.001;
  std::optional<std::uint64_t> seed;  // default: the scenario's
  std::string pass_model = "geometric";
  int jobs = 1;                      // 2: the two edges side by side
  std::filesystem::path dir;         // each setting's results.json goes below it
  int grid = 401;                    // closed-form samples of the range
  double tolerance_of_range = 1e-4;  // bisection stops at this share of the range
  /// When it is requested, the settings running stop (their results.json marked partial),
  /// none starts, and the window returns what it has (WindowResult::interrupted). Null:
  /// runs to the end.
  const StopRequest* stop = nullptr;
  /// Called as each setting is simulated or taken from the folder, from the thread that ran
  /// it (progress; tests). Null: none.
  std::function<void(double value)> on_setting;
};

/// How each setting runs (one replicate of the window's cycles, its seed and pass model).
TwinOptions WindowRunOptions(const WindowOptions& options);

/// One setting simulated.
struct SimulatedSetting {
  double value = 0.0;
  bool holds = false;
  std::string worst_check;  // the timing check with the highest failure rate ("" : none)
  double worst_rate = 0.0, worst_high = 0.0;
  std::vector<std::string> failures;  // what failed beyond the limit, for a person
  SweepPointVerdict verdict;
};

/// A check that fails at every value of the range by the closed forms.
struct IndependentCheck {
  std::string check;      // "sampling rule RULE"
  std::string text;       // its words at the scenario's value
  bool constant = false;  // its figures are the same at every value: it does not depend on the key
};

struct WindowEdge {
  double predicted = 0.0;              // the closed forms' edge
  std::string predicted_check;         // what limits it there ("" : the range's end)
  bool at_range_end = false;           // the simulation holds up to the range's end
  double inside = 0.0, outside = 0.0;  // the last setting that held, the first that failed
  std::string limiting_check;          // the worst at `outside`
  double limiting_rate = 0.0, limiting_high = 0.0;
  bool complete = false;  // its search ended (false: interrupted, or never started)
};

struct WindowResult {
  std::string key, scenario;
  double range_low = 0.0, range_high = 0.0;
  std::vector<IndependentCheck> independent;
  bool predicted = false;  // the closed forms hold somewhere in the range
  bool found = false;      // the simulation holds somewhere (at the bracket's centre)
  std::string not_found;   // why not
  WindowEdge low, high;
  double turn_s = 0.0;  // one vezin turn at the scenario's setting: an increment's worth of time
  std::vector<SimulatedSetting> settings;  // by value
  /// The settings' pile trips (pile_trip_cache.h): questions the cache answered, and those
  /// it could not (computed). A key downstream of belt 2 leaves the trips as they are.
  std::uint64_t trips_reused = 0, trips_computed = 0;
  /// Stopped early (WindowOptions::stop): why ("interrupted by SIGINT"); the edges not
  /// complete were not found. "" : it ran to the end.
  std::string interrupted;
  int resumed = 0;  // settings taken from the folder (an earlier run of the request)
};

/// Each setting whose results.json in `options.dir` an earlier run of the same request
/// finished is taken from it (window_folder.h).
/// @throws scenarios::ScenarioError for a key that is not numeric or a bad range,
/// std::runtime_error when a simulation fails, std::invalid_argument when the folder holds a
/// setting of another configuration.
WindowResult FindWindow(const scenarios::Scenario& scenario, const WindowOptions& options);

}  // namespace sampleline::twin
