#pragma once

// Plain configuration structs of the sampling line, in SI units. The scenario loader
// (scenarios/) fills them from plant units; defaults are the plant's original settings as
// the DEM study (Minerals 2023, 13, 1460) gives them (scenarios/cds_original.yaml). A value
// marked "assumed" or "derived" has no figure in the study and is a scenario parameter with
// this default (docs/plant_model.md, "Derived defaults").

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace sampleline::plant {

/// Standard gravity, as the study's DEM runs use it (m/s2): the one definition for the
/// plant's models and the particle engines.
inline constexpr double kGravityMPerS2 = 9.81;

constexpr double DegToRad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double TonnesPerHourToKgPerS(double t_per_h) { return t_per_h * 1000.0 / 3600.0; }

/// Masses, counts or flows indexed by size class (same order as MaterialConfig::classes).
using PerClass = std::vector<double>;

/// Mass of one sphere of `diameter_m` at `density_kg_per_m3` (kg): one particle of a class.
inline double SphereMassKg(double diameter_m, double density_kg_per_m3) {
  const double r = 0.5 * diameter_m;
  return density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

struct SizeClass {
  double diameter_m = 0.0;
  double mass_fraction = 0.0;  // of the feed, 0..1; the fractions sum to 1
};

struct MaterialConfig {
  std::vector<SizeClass> classes = {
      {0.0025, 0.25}, {0.0063, 0.25}, {0.0100, 0.30}, {0.0133, 0.15}, {0.0150, 0.05}};
  double particle_density_kg_per_m3 = 2830.0;
  double bulk_density_kg_per_m3 = 1700.0;
  // Not scenario keys: no station or pass model reads them yet (a key that changes nothing
  // would mislead; scenarios/ rejects material.moisture_pct and drawdown_angle_deg).
  double moisture_fraction = 0.023;  // wet basis
  double internal_friction_angle_rad = DegToRad(59.0);
  double repose_angle_rad = DegToRad(29.0);
  double drawdown_angle_rad = DegToRad(67.0);
  /// Top size D used by the sampling rules (d95 / largest class).
  double top_size_m = 0.015;
};

/// Mass of one particle of each class (kg): spheres of the class diameter.
inline PerClass ClassParticleMasses(const MaterialConfig& material) {
  PerClass out;
  for (const SizeClass& c : material.classes) {
    out.push_back(SphereMassKg(c.diameter_m, material.particle_density_kg_per_m3));
  }
  return out;
}

/// One feeder. Both discharge at one common point, so one cut crosses both streams.
struct FeederConfig {
  std::string name;
  double share = 0.5;  // of the combined nominal rate
};

struct FeedConfig {
  double total_rate_kg_per_s = TonnesPerHourToKgPerS(73.0);
  std::vector<FeederConfig> feeders = {{"feeder_1", 0.5}, {"feeder_2", 0.5}};
  /// Rate fluctuation: relative amplitude of a sinusoid of this period (0: steady).
  double rate_fluctuation = 0.0;
  double rate_fluctuation_period_s = 300.0;
  /// Slow change of size make-up: fines fraction shifts by +-this (absolute, 0..1) with
  /// this period, the coarse classes taking up the difference in proportion.
  double composition_drift = 0.0;
  double composition_drift_period_s = 3600.0;
  /// Width of the falling stream along the primary cutter's path (assumed).
  double stream_width_m = 0.30;
  /// The feed is piecewise constant over steps of this length (the fluctuation and drift
  /// are evaluated at each step's midpoint), so every mass in the balance is an exact sum.
  double feed_update_period_s = 1.0;
};

struct PrimaryCutterConfig {
  double aperture_m = 0.050;  // assumed
  double speed_m_per_s = 0.45;
  double acceleration_m_per_s2 = 1.5;  // assumed: drive ramps
  double deceleration_m_per_s2 = 1.5;  // assumed
  /// Distance from each park position to the near edge of the stream (assumed).
  double park_clearance_m = 0.20;
  double cut_interval_s = 600.0;  // assumed
  double first_cut_s = 10.0;      // time of the first cut command
  /// Seconds from the cutter leaving the stream until its discharge reaches belt 1, and
  /// how long the discharge lasts (assumed: continuous discharge chute). The duration sets
  /// how far the moving belt draws the burden out (see the derivation at BeltConfig).
  double discharge_delay_s = 1.0;
  double discharge_duration_s = 3.5;
  /// Volume the cutter bucket holds before it overflows (assumed: 0.05 m x 0.40 m slot,
  /// 0.30 m deep = 6 L, about 10 kg at bulk density; the nominal increment is 2.25 kg).
  /// Material above it spills back into the main stream (mill feed).
  double capacity_m3 = 0.006;
};

struct BeltConfig {
  std::string name;
  double speed_m_per_s = 0.0;
  double length_m = 0.0;  // from where the burden lands to the head pulley
  double width_m = 0.30;  // assumed: belt width the pile spreads on
};

/// Size segregation in the pile (docs/segregation.md).
struct SegregationConfig {
  bool enabled = true;
  /// Percolation velocity scale S0 (m/s) at unit shear rate and unit size-ratio term
  /// (Fan et al. 2014 fit: w_p = S0 * gamma_dot * ...); calibrated default, see docs.
  double percolation_scale_m = 0.0;  // 0: use the model's documented default
  /// Shear rate of the pile on a moving, vibrating belt (1/s), and at a transfer point.
  double belt_shear_rate_1_per_s = 0.0;      // 0: documented default
  double transfer_shear_rate_1_per_s = 0.0;  // 0: documented default
  /// Shear-driven diffusion coefficient scale (dimensionless, D = k * gamma_dot * d^2).
  double diffusion_scale = 0.0;  // 0: documented default
  int grid_cells = 40;           // along the pile
  int grid_layers = 10;          // through its depth
  /// Each replicate's pile is a draw of whole particles around the model's mean field
  /// (plant_models/pile/pile_realisation.h): the variance of a cell's particle count over the
  /// multinomial's. 1: independent particles (pure discreteness, the default until the
  /// particle runs' seed-to-seed spread measures it: EstimateOverdispersion, in
  /// tests/plant_models/pile_overdispersion.h until a command uses it); 0: no draw,
  /// the mean field itself (every replicate's pile identical).
  double pile_overdispersion = 1.0;
  /// The transfer's landing kernel (segregation_landing.h; docs/segregation.md, "The
  /// transfer's landing spread"): the displacement along belt 2 of a class-c grain from the
  /// rigid stream's place, Laplace or normal, mean shift + shift_per_ln_d ln(d_c / d_ref), sd
  /// spread (d_c / d_ref)^spread_exponent (m; + towards the head; d_ref the feed's mass-mean
  /// diameter). All 0 (here): the rigid stream, re-poured (the Transfer of the model before
  /// it was measured), the scenarios' default too; the measured kernel (WithMeasuredLanding)
  /// is an option (scenarios/scenario_config.h says why).
  double landing_spread_m = 0.0;
  double landing_spread_exponent = 0.0;
  double landing_shift_m = 0.0;
  double landing_shift_per_ln_d_m = 0.0;
  /// The kernel's family: asymmetric Laplace (true) or normal (false), and the Laplace
  /// kernel's tail scale behind over ahead (1: symmetric).
  bool landing_laplace = true;
  double landing_asymmetry = 1.0;
};

// Derivation of the belt lengths and of the burden length (docs/plant_model.md, section
// "Derived defaults", has the full table). Original settings: Q = 73 t/h = 20.28 kg/s,
// A_p = 0.05 m, V = 0.45 m/s: increment m = Q A_p / V = 2.253 kg = 1.325 L at 1700 kg/m3.
// Cut command t = 0: full speed after 0.30 s (0.0675 m at 1.5 m/s2), trailing edge leaves
// the stream at 0.30 + (0.2 + 0.30 + 0.05 - 0.0675) / 0.45 = 1.372 s; discharge onto belt
// 1 from 2.372 s to 5.872 s (delay 1 s, duration 3.5 s). The burden is a heap at the angle
// of repose (29 deg) drawn out by the belt: two half cones of radius r joined by a ridge
// of length l = v1 * 3.5 s = 0.105 m; volume (pi/3) tan29 r^3 + tan29 r^2 l = 1.325 L gives
// r = 0.105 m, burden length 2r + l = 0.316 m on belt 1, front 0.210 m ahead of the landing
// point. Front at the head of belt 1: 5.872 + (0.60 - 0.210) / 0.03 = 18.86 s; transfer
// 0.5 s; belt 2 (10.6 m at 0.10 m/s): head into the vezin feed at 125.4 s, i.e. 5.4 s after
// the vezin start (5 rotor time constants: at full speed). The burden discharges over
// 0.316 / 0.03 = 10.5 s (the stretch v2/v1 cancels), each pass window lasts 0.245 s (the
// 36 deg sector, the 40 mm stream at its centre and both lips' 8 mm tops, in angle at
// w = V / r_e, vezin.h) and a turn 2 pi r_e / V = 1.356 s, so (10.5 + 0.245) / 1.356 = 7.94
// passes meet material: 8
// increments (the plant's figure), tail at 135.9 s, well before the stop at 240 s.
// Improved settings (60 t/h, 0.34 m/s, belt 1 at 0.015 m/s): m = 2.451 kg, r = 0.121 m,
// l = 0.0525 m, burden 0.294 m, discharging over 19.6 s: 14.6 passes; head at 141.2 s,
// tail at 160.8 s: inside the window [120, 240] s.
// The lead's first guess (10.2 m, discharge 2 s) gave the head at 121 s, with the rotor
// still at 63 % of its speed, and a 9.7 s burden: 7.4 passes.
struct SampleBeltsConfig {
  BeltConfig belt_1{"sample_belt_1", 0.03, 0.60, 0.30};
  BeltConfig belt_2{"sample_belt_2", 0.10, 10.6, 0.30};
  /// Transfer point from belt 1 to belt 2: drop time (s).
  double transfer_time_s = 0.5;
  SegregationConfig segregation;
};

/// Where on the stream's radial span a vezin figure is stated (docs/scenarios.md, "Where the
/// aperture and the speed are stated"): its inner edge (the effective cutting radius), its
/// centre, its outer edge (cutting radius + stream depth), or a radius given beside it.
enum class StreamRadius { kInner, kCentre, kOuter, kRadius };

struct VezinConfig {
  double aperture_m = 0.060;
  /// Where `aperture_m` is the cutter's opening. The study gives only "cutter aperture (A)"
  /// with no radius; default the stream's inner edge (the narrowest opening it meets), so
  /// that the 60 mm and the 10 % split give the derived cutting radius below.
  StreamRadius aperture_at = StreamRadius::kInner;
  double aperture_radius_m = 0.0;  // with aperture_at kRadius (0: not used)
  /// Where the cutter moves at `cutter_speed_m_per_s`. Default the inner edge: the rotor
  /// then turns 0.74 times a second, and the burden, which passes the vezin in 10.5 s when
  /// belt 1 hands it to belt 2 rigidly, takes 7.9 increments: the plant's observed 8
  /// (docs/plant.md). At the outer edge (how docs/plant.md reads "Vmax") it would turn 1.41 x
  /// slower, 6 increments (5.7 predicted), which the observation contradicts. The price of the
  /// default: the cutter meets the stream's outer edge at 0.635 m/s, over the 0.6 m/s rule of
  /// thumb.
  StreamRadius cutter_speed_at = StreamRadius::kInner;
  double cutter_speed_radius_m = 0.0;  // with cutter_speed_at kRadius (0: not used)
  double edge_angle_rad = DegToRad(70.0);
  /// Inclination alpha of the sample chute below the throat (the study's 70 deg).
  double inclination_rad = DegToRad(70.0);
  /// Width of each lip's bevelled top from the knife edge outward (assumed: no figure in
  /// the study; 8 mm, the particle stage's earlier lip_width_m).
  double lip_width_m = 0.008;
  double cutter_speed_m_per_s = 0.45;  // Vmax, at cutter_speed_at
  /// Effective cutting radius r_e: the stream's inner edge (the narrowest opening it meets,
  /// cutter_pass.h), where the aperture and the speed are stated by default; the stream
  /// spans r_e .. r_e + stream_depth. Derived from the plant's
  /// 10 % split with radial edges (the study's vezin, station 5): a sector of 0.1 x 2 pi = 36 deg
  /// whose chord opening is A at r_e, r_e = A / (2 sin(pi x 0.1)) = 0.0971 m.
  double cutting_radius_m = 0.060 / (2.0 * std::sin(std::numbers::pi * 0.1));
  double blade_height_m = 0.05;  // assumed
  /// Angular position of the feed stream's centre, and its width along the cutter path
  /// at the cutting radius (assumed: the feed chute's footprint).
  double stream_angle_rad = 0.0;
  double stream_width_m = 0.04;
  /// Length of the stream footprint across the cutter path (radially; assumed).
  double stream_depth_m = 0.04;
  /// Free fall from the feed chute to the cutter lip (assumed).
  double drop_height_m = 0.3;
  /// The cutter's edges are radial (a correct rotary cutter).
  bool radial_edges = true;
  /// Period of the rotor-motion samples handed to the pass model (s).
  double pass_motion_sample_period_s = 0.005;
  /// Rotor dynamics (assumed): inertia, viscous drag, drive torque (set from the target
  /// speed by the model when 0), creep speed after the stop command, brake.
  double rotor_inertia_kg_m2 = 0.5;
  double rotor_drag_n_m_s = 0.5;
  double drive_torque_n_m = 0.0;  // 0: drag * target angular speed
  double creep_speed_fraction = 0.3;
  double brake_torque_n_m = 20.0;
  /// Park flag angle (outside the stream, where the position sensor stops the rotor).
  double park_angle_rad = DegToRad(180.0);
  /// Timing.
  double start_delay_s = 120.0;  // after each primary cut
  double run_duration_s = 120.0;
  /// Backup stop if the sensor never sees the flag after the stop command.
  double sensor_timeout_s = 10.0;
};

struct CollectorConfig {
  double capacity_kg = 50.0;  // assumed: lab sample bucket; overflow goes to the rejects
  /// The lab's change-over: every this many seconds of plant time (from the run's start)
  /// the composite in the collector is taken away and an empty collector put in place.
  /// Assumed: once per 8 h shift, the usual composite period of a plant's shift lab.
  /// 0: never (the collector fills and overflows).
  double change_period_s = 8.0 * 3600.0;
};

/// Rejects of the vezin (and collector overflow) run down a return belt system to the
/// mill feed belt.
struct RejectReturnConfig {
  double transit_s = 60.0;  // assumed
};

/// A fault an operator injects at a given time.
struct FaultConfig {
  enum class Kind { kSensorMiss, kFeederTrip, kBeltStop, kPrimaryStall };
  Kind kind = Kind::kSensorMiss;
  double time_s = 0.0;
  double duration_s = 0.0;  // trip / stop / stall length
  std::string target;       // feeder or belt name where it applies
  int count = 1;            // sensor misses: how many flag passes go unseen
};

/// Theory-of-sampling rule thresholds (docs/plant_model.md, "Sampling rules of a
/// configuration").
struct RulesConfig {
  double min_aperture_top_sizes = 3.0;
  double min_aperture_m = 0.010;
  double max_cutter_speed_m_per_s = 0.6;
  double min_edge_angle_rad = DegToRad(50.0);
  int min_increments = 7;
};

struct LineConfig {
  std::string name = "cds_original";
  std::uint64_t seed = 1;
  int cycles = 1;  // primary cuts to simulate (each with its vezin cycle)
  MaterialConfig material;
  FeedConfig feed;
  PrimaryCutterConfig primary;
  SampleBeltsConfig belts;
  VezinConfig vezin;
  CollectorConfig collector;
  RejectReturnConfig reject_return;
  std::vector<FaultConfig> faults;
  RulesConfig rules;
  /// Period of station-state samples for the bus (0: none).
  double state_sample_period_s = 0.1;
  /// Cells of the coarse pile profiles published on the bus.
  int pile_profile_cells = 10;
};

/// The primary cutter's nominal increment (kg), Q A_p / V: the feed's nominal rate over the
/// time the aperture takes to cross a point of the stream at full speed (the cutter at
/// constant speed across a uniform stream; the station's real increment follows its motion).
inline double NominalPrimaryIncrementKg(const LineConfig& line) {
  return line.feed.total_rate_kg_per_s * line.primary.aperture_m / line.primary.speed_m_per_s;
}

}  // namespace sampleline::plant
