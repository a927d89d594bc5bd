#pragma once

// What the sampling line reports as it runs. The Twin forwards these to the bus
// (messaging/) and to the results recorder; the plant model knows nothing of either.
// Times are simulated time; `exact_s` fields carry CVODE-located instants in seconds.

#include <string>
#include <vector>

#include "kernel/sim_time.h"
#include "plant_models/config.h"

namespace sampleline::plant {

struct PrimaryCutEvent {
  kernel::SimTime time;  // when the cut ended (cutter parked)
  int cycle = 0;
  int direction = +1;  // +1: park A to park B, -1: back
  double start_s = 0.0, enter_s = 0.0, leave_s = 0.0, end_s = 0.0;
  double speed_enter_m_per_s = 0.0;  // when its leading edge entered the stream
  double speed_leave_m_per_s = 0.0;  // when its trailing edge left it
  bool constant_speed = true;        // at full speed across the whole stream
  PerClass increment_kg;             // the primary increment, per class
  bool stalled = false;              // a stall fault held it in the stream
};

struct VezinIncrementEvent {
  kernel::SimTime time;  // trailing edge left the stream
  int cycle = 0;
  int index = 0;  // 0-based within the cycle
  double enter_s = 0.0, leave_s = 0.0;
  double speed_m_per_s = 0.0;  // cutter speed at the cutting radius, mean over the pass
  PerClass fed_kg;             // stream mass that fell during the pass
  PerClass sample_kg;
  PerClass reject_kg;
  PerClass extraction_pct;      // per class; NaN where the class is absent (no extraction)
  bool has_extraction = false;  // false for an empty increment
};

enum class StationMode { kIdle, kAccelerating, kRunning, kStopping, kParked, kFault };
const char* ToString(StationMode mode);

struct StationStateEvent {
  kernel::SimTime time;
  std::string station;    // "primary_cutter", "vezin", "sample_belt_1", ...
  double position = 0.0;  // m (linear) or rad (rotor, 0..2 pi)
  double speed = 0.0;     // m/s or rad/s
  StationMode mode = StationMode::kIdle;
};

/// Coarse pile profile along a belt: mass per cell per class, cells from the tail.
struct PileProfileEvent {
  kernel::SimTime time;
  std::string belt;
  double cell_length_m = 0.0;
  double first_cell_m = 0.0;  // position of the first cell's tail end on the belt
  std::vector<PerClass> cells_kg;
};

enum class Severity { kInfo, kWarning, kAlarm, kCritical };
const char* ToString(Severity severity);

struct AlarmEvent {
  kernel::SimTime time;
  std::string rule;  // "sensor_missed_flag", "collector_overflow", "feeder_trip", ...
  Severity severity = Severity::kWarning;
  std::string text;
  std::vector<std::pair<std::string, double>> figures;  // named values behind it
};

enum class Verdict { kPass, kWarn, kFail };
const char* ToString(Verdict verdict);

/// One sampling-rule or timing check, with the figures and times behind it.
struct CheckResult {
  std::string rule;
  Verdict verdict = Verdict::kPass;
  std::string text;
  std::vector<std::pair<std::string, double>> figures;
  int cycle = -1;  // -1: applies to the configuration
};

struct CycleSummaryEvent {
  kernel::SimTime time;  // vezin parked
  int cycle = 0;
  double primary_cut_s = 0.0;
  double vezin_start_s = 0.0, vezin_stop_s = 0.0, vezin_park_s = 0.0;
  double park_angle_rad = 0.0;
  double pile_head_s = 0.0;  // head of the increment's body into the vezin feed (belts.cc)
  double pile_tail_s = 0.0;  // last material into the vezin feed
  int increments = 0;
  PerClass lot_kg;     // the primary increment fed to the line
  PerClass sample_kg;  // composite of the cycle
  PerClass reject_kg;
  PerClass lost_kg;  // reached the vezin while stopped (part of reject)
  PerClass extraction_pct;
  bool has_extraction = false;
  std::vector<CheckResult> checks;
};

/// Receives line events, in simulated-time order, on the simulation thread.
class LineObserver {
 public:
  virtual ~LineObserver() = default;
  virtual void OnPrimaryCut(const PrimaryCutEvent&) {}
  virtual void OnVezinStart(kernel::SimTime /*time*/, int /*cycle*/) {}
  virtual void OnVezinIncrement(const VezinIncrementEvent&) {}
  virtual void OnVezinStop(kernel::SimTime /*time*/, int /*cycle*/) {}
  virtual void OnVezinPark(kernel::SimTime /*time*/, int /*cycle*/, double /*angle_rad*/) {}
  virtual void OnCycleSummary(const CycleSummaryEvent&) {}
  virtual void OnStationState(const StationStateEvent&) {}
  virtual void OnPileProfile(const PileProfileEvent&) {}
  virtual void OnAlarm(const AlarmEvent&) {}
};

}  // namespace sampleline::plant
