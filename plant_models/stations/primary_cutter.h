#pragma once

// The primary cross-cut sampler (the study's station 2; docs/plant_model.md, "Stations"): its
// motion as a CVODE subsystem and the station that reacts to it (cut command, stall, park,
// overflow, constant-speed check, discharge of the increment to sample belt 1).
//
// Travel coordinate s (m) runs from 0 at the start park to travel() at the end park, the
// same for both directions (the station mirrors it for the reported position). With the
// stream's near edge `clearance` from the park, the aperture's leading edge is at
// u = s - clearance in the stream's frame, the stream occupies u in [0, W] and the
// aperture covers [u - A, u]. A trapezoidal drive profile: accelerate at a to the cutter
// speed V, cruise, decelerate at d to stop exactly at the far park.
//
// Continuous state (PrimaryState) [s, v, c] (and inert slots, see PrimaryState):
//   s' = v;  v' = a, 0, -d or 0 (drive mode accelerating, cruising, braking, stalled);
//   c' = overlap(u) / W   (seconds): the fraction of the stream the aperture intercepts,
//        integrated over time; a stream of per-class flow q_j gives q_j * dc to the cutter.
// The drive mode and the stall trigger are discrete (PrimaryDrive), held by the system
// and changed only by the station between integrations (the kernel restarts CVODE at
// every located crossing, and the station restarts it after any other change), so
// Derivatives and Witnesses are pure functions of (t, x) for a given drive.
//
// For a cutter at constant speed V across the stream, c = A / V over the cut, which gives
// the textbook increment Q A / V.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "kernel/continuous.h"
#include "kernel/simulator.h"
#include "plant_models/config.h"
#include "plant_models/mass_balance.h"
#include "plant_models/primary_kinematics.h"
#include "plant_models/stations/feeders.h"

namespace sampleline::plant {

class CycleBook;

/// The continuous state by name (the only place that knows its layout).
struct PrimaryState {
  /// Three states, and three inert slots (always 0, derivative 0) that keep CVODE's
  /// vector at the length the shipped results were computed with: its error norm is an
  /// RMS over the vector's length, so dropping them changes every step size (results by
  /// ~1e-10 relative, the particle stage's chaotically). Set kInert = 0 when re-baselining.
  static constexpr int kInert = 3;
  static constexpr int kSize = 3 + kInert;
  double s_m = 0.0;        // travel from the start park
  double v_m_per_s = 0.0;  // speed along the travel
  double c_s = 0.0;        // stream intercepted, in seconds of the whole stream

  static PrimaryState Of(std::span<const double> x) { return {x[0], x[1], x[2]}; }
  void WriteTo(std::span<double> x) const {
    x[0] = s_m;
    x[1] = v_m_per_s;
    x[2] = c_s;
    for (int i = 3; i < kSize; ++i) x[static_cast<std::size_t>(i)] = 0.0;
  }
};

/// The discrete drive: its mode, and whether a stall fault waits for the stream centre.
struct PrimaryDrive {
  enum class Mode { kAccelerating, kCruising, kBraking, kStalled };
  Mode mode = Mode::kAccelerating;
  bool stall_armed = false;
};

class PrimaryCutterSystem final : public kernel::ContinuousSystem {
 public:
  enum WitnessIndex {
    kEntersStream = 0,
    kLeavesStream = 1,
    kFullSpeed = 2,
    kBeginsBraking = 3,
    kArrivesAtPark = 4,
    kAtStreamCentre = 5,
  };

  /// @throws std::invalid_argument on a non-positive speed, aperture, ramp or width.
  explicit PrimaryCutterSystem(const PrimaryKinematics& kinematics);

  const PrimaryKinematics& kinematics() const { return k_; }
  const PrimaryDrive& drive() const { return drive_; }
  /// Between integrations only (see the file comment).
  void set_drive(const PrimaryDrive& drive) { drive_ = drive; }

  std::string name() const override { return "primary_cutter"; }
  int state_size() const override { return PrimaryState::kSize; }
  kernel::IntegratorSettings settings() const override;
  void Derivatives(double t_s, std::span<const double> x, std::span<double> dx) const override;
  std::vector<kernel::Witness> witnesses() const override;
  void Witnesses(double t_s, std::span<const double> x, std::span<double> g) const override;

 private:
  PrimaryKinematics k_;
  PrimaryDrive drive_;
};

/// The station: one cut per command, its reactions, its bucket and discharge chute.
class PrimaryCutter final : public StreamCut {
 public:
  /// Where a finished increment goes when its discharge has been laid (Belts::Lay).
  using DischargePort = std::function<void(int cycle, const PerClass& kg)>;

  /// Registers its events and its subsystem with `simulator`, and cuts into `feed`.
  /// @throws std::logic_error on a configuration the schema should have refused.
  PrimaryCutter(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book,
                FeedStation& feed);
  PrimaryCutter(const PrimaryCutter&) = delete;
  PrimaryCutter& operator=(const PrimaryCutter&) = delete;

  void ConnectDischarge(DischargePort port) { discharge_ = std::move(port); }
  /// The cut command of `cycle` at time `t`.
  void ScheduleCut(kernel::SimTime t, int cycle);
  /// Stall fault: the next time the cutter reaches the stream centre it stops there for
  /// `duration_s` (the cut in progress, if it has not passed the centre yet).
  void ArmStall(double duration_s);

  const PrimaryCutterSystem& system() const { return system_; }
  bool cutting() const { return cutting_; }
  /// Bucket, unbanked interception and discharge chute.
  void AddTo(MassBalance& balance) const;
  /// OnStationState for "primary_cutter".
  void PublishState() const;

  // StreamCut
  double TakeInterceptedSeconds() override;
  double InterceptedSeconds() const override;
  void Receive(const PerClass& kg) override;

 private:
  struct ChuteLoad {
    int cycle = 0;
    PerClass kg;
  };
  void Cut(int cycle);
  void OnWitness(int witness, double t_s, std::span<double> x);
  void Park(double t_s, std::span<double> x);
  void Discharge(int cycle);
  void SetDrive(PrimaryDrive::Mode mode);
  void RestartIntegration();

  const LineConfig& config_;
  kernel::Simulator& sim_;
  CycleBook& book_;
  FeedStation& feed_;
  DischargePort discharge_;
  PrimaryCutterSystem system_;
  kernel::SubsystemId id_ = -1;
  kernel::EventTypeId ev_cut_{}, ev_lay_{}, ev_stall_end_{};
  bool cutting_ = false;
  int cut_cycle_ = -1;
  double c_bank_ = 0.0;
  PerClass bucket_kg_;  // collected by the cut in progress
  std::vector<ChuteLoad> chute_;
  bool stall_pending_ = false;
  double stall_duration_s_ = 0.0;
};

}  // namespace sampleline::plant
