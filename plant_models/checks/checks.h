#pragma once

// Theory-of-sampling rule checks and timing checks (docs/plant_model.md, "Timing checks on a
// recorded timeline" and "Sampling rules of a configuration").
//
// The rule checks judge a configuration (and, per cycle, what the line recorded). The
// timing checks are pure functions of a recorded timeline plus the geometry, so they run
// the same on a live run and on cut sequences read back from an LCM log.

#include <optional>
#include <string>
#include <vector>

#include "plant_models/config.h"
#include "plant_models/line_events.h"
#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {

// ---- Recorded timeline ---------------------------------------------------------------

struct PrimaryCutTiming {
  double command_s = 0.0;  // cut command (the "primary cut" the vezin start counts from)
  double enter_s = 0.0;    // leading edge enters the stream
  double leave_s = 0.0;    // trailing edge leaves it
  double park_s = 0.0;     // arrives at the far park
  double speed_enter_m_per_s = 0.0;
  double speed_leave_m_per_s = 0.0;
  bool stalled = false;
};

struct IncrementTiming {
  double enter_s = 0.0;
  double leave_s = 0.0;
  double speed_m_per_s = 0.0;  // mean cutter speed at the cutting radius over the pass
};

/// Everything the timing checks need about one cycle. Fields that a source cannot fill
/// stay unset (std::nullopt) and the checks that need them say so.
struct CycleTimeline {
  int cycle = 0;
  std::optional<PrimaryCutTiming> primary;
  std::optional<double> vezin_start_s;
  std::optional<double> vezin_stop_s;
  std::optional<double> vezin_park_s;
  std::optional<double> park_angle_rad;
  /// First and last material into the vezin feed (no value: none arrived).
  std::optional<double> pile_head_s;
  std::optional<double> pile_tail_s;
  std::vector<IncrementTiming> increments;
};

/// The fixed figures the timing checks compare against.
struct TimingGeometry {
  double primary_speed_m_per_s = 0.45;
  double vezin_speed_m_per_s = 0.45;
  /// Relative speed shortfall tolerated before a cutter counts as not at full speed.
  double speed_tolerance = 0.01;
  VezinGeometry vezin;
  double start_delay_s = 120.0;
  double run_duration_s = 120.0;
  /// Time after the vezin start until the rotor is within speed_tolerance of its speed.
  double rotor_settle_s = 0.0;
  int min_increments = 7;

  /// @throws std::invalid_argument on a bad vezin configuration.
  static TimingGeometry FromConfig(const LineConfig& config);
};

/// Checks of one cycle: increment head after the vezin start (and the rotor at speed by
/// then), tail before the stop, vezin parked outside the stream, primary at constant speed,
/// at least `min_increments` increments, vezin at constant speed, and (with `next_cut_s`)
/// the cycle over before the next primary cut.
std::vector<CheckResult> CheckCycleTiming(const CycleTimeline& timeline,
                                          const TimingGeometry& geometry,
                                          std::optional<double> next_cut_s = std::nullopt);

/// CheckCycleTiming over consecutive cycles (the next cycle's cut time for the overlap).
std::vector<CheckResult> CheckTiming(const std::vector<CycleTimeline>& timelines,
                                     const TimingGeometry& geometry);

/// Rebuilds cycle timelines from line events alone: attach it to a live line, or feed it
/// the events decoded from an LCM log (the bus carries the same structs), then call
/// CheckTiming(recorder.timelines(), geometry). A CycleSummaryEvent with head and tail
/// both 0 means no material reached the vezin (a head at t = 0 cannot follow a cut).
class TimelineRecorder : public LineObserver {
 public:
  /// 0-based cycle indices it accepts (a year of cycles every 10 min is 52 560); an event
  /// with another throws std::invalid_argument. Log readers check first, with a location
  /// (messaging::CheckCycleFields).
  static constexpr int kMaxCycles = 100000;

  void OnPrimaryCut(const PrimaryCutEvent& event) override;
  void OnVezinStart(kernel::SimTime time, int cycle) override;
  void OnVezinIncrement(const VezinIncrementEvent& event) override;
  void OnVezinStop(kernel::SimTime time, int cycle) override;
  void OnVezinPark(kernel::SimTime time, int cycle, double angle_rad) override;
  void OnCycleSummary(const CycleSummaryEvent& event) override;
  /// The timelines in cycle order (cycles never seen are left out).
  std::vector<CycleTimeline> timelines() const;

 private:
  CycleTimeline& At(int cycle);
  std::vector<CycleTimeline> cycles_;
  std::vector<bool> seen_;
};

/// Worst verdict of a list (kPass for an empty one).
Verdict WorstVerdict(const std::vector<CheckResult>& checks);

// ---- Sampling rules of a configuration -----------------------------------------------

/// What the configuration predicts for one nominal cycle (derivation in config.h).
struct CyclePrediction {
  double increment_kg = 0.0;  // Q A_p / V
  double burden_length_belt_1_m = 0.0;
  double burden_discharge_s = 0.0;   // the body's discharge at belt 2's head (belt_2_burden.h)
  double pass_duration_s = 0.0;      // (A + w) / V of the vezin
  double turn_s = 0.0;               // 2 pi r / V
  double expected_increments = 0.0;  // (discharge + pass) / turn
  double head_after_cut_s = 0.0;     // pile head into the vezin feed, from the cut command
  /// From the first mass into the vezin feed to the last: the body and the landing
  /// kernel's thin tails (belt_2_burden.h; the rigid stream: burden_discharge_s).
  double material_discharge_s = 0.0;
  double tail_after_cut_s = 0.0;  // the last mass into the vezin feed, from the cut command
  double peak_vezin_increment_kg = 0.0;
};

/// @throws std::invalid_argument on a configuration the prediction cannot use.
CyclePrediction PredictCycle(const LineConfig& config);

/// aperture >= 3 D and >= 10 mm (both cutters), speed <= 0.6 m/s (both), primary at
/// constant speed across the stream (ramps fit in the park clearance), vezin radial
/// edges, vezin edge angle >= 50 deg (warn below the 59 deg internal friction angle),
/// >= 7 increments per primary increment (predicted), no cutter overflow (predicted).
std::vector<CheckResult> CheckSamplingRules(const LineConfig& config);

/// Per-cycle rule checks from recorded figures.
CheckResult CheckIncrementCount(int increments, int min_increments, int cycle);
/// The run's rule beside the predicted count: the fewest increments a cycle took over
/// `cycles` cycles (of every replicate) against the minimum; `fewest_cycle` (0-based) names
/// the first cycle that took that few.
CheckResult CheckIncrementsTaken(int fewest, int fewest_cycle, int cycles, int min_increments);
/// `where` says what volume the capacity is (VezinCapacityText), after the figures.
CheckResult CheckCutterOverflow(const char* rule, double increment_kg, double bulk_density,
                                double capacity_m3, int cycle, const std::string& where = "");

}  // namespace sampleline::plant
