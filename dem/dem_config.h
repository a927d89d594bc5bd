#pragma once

// Configuration of the Bullet particle stage (dem/). SI units. The DEM parameters are
// the calibrated set of the DEM study (Minerals 2023, 13, 1460; the table in docs/dem.md,
// "Contact mapping"); the "knob" values are the
// Bullet-side mapping found by the virtual calibration (dem/lab/calibration.h, docs/dem.md).

#include <string>

namespace sampleline::dem {

/// The study's DEM material parameters (docs/dem.md, "Contact mapping").
struct DemMaterial {
  double young_particle_pa = 1.0e7;
  double young_boundary_pa = 1.0e11;  // belts and sampler
  double poisson_ratio = 0.25;        // assumed: no figure in the study; typical for rock
  double restitution = 0.30;
  double rolling_friction = 0.69;  // dimensionless, EDEM "type C": torque = mu_r R* F_n
  double friction_particle_belt = 0.70;
  double friction_particle_sampler = 0.50;
  double friction_particle_particle = 0.90;
  double adhesion_distance_m = 0.00125;
  double adhesion_fraction = 0.58;  // of the (lighter) particle's weight
};

/// Bullet-side scale factors of the mapping, from the designed experiment of
/// `sampleline calibrate` (docs/calibration.md, run of 2026-12-18: rolling 0.14, restitution
/// 1.0 from the drop test, friction 0.75, the point of the rolling x friction design that
/// reaches the 29 deg heap; its verification over 6 seeds is in docs/calibration.md, and
/// again with the overlap-free pour of 2026-12-22: 26.7 deg, sd 5.9, inside 29 +- 3):
/// Bullet restitution = restitution * restitution_scale; Bullet rolling friction (a
/// length) = rolling_friction * R* * rolling_scale.
struct ContactKnobs {
  double restitution_scale = 1.0;
  double rolling_scale = 0.14;
  /// Bullet Coulomb cap = the pair's sliding friction * friction_scale (the third knob of
  /// the designed experiment, dem/lab/calibration_design.h).
  double friction_scale = 0.75;
  /// The soft law (Hertz-Mindlin) sizes its dashpot for e * soft_restitution_scale: a
  /// contact that cannot pull rebounds faster than the dashpot's nominal e (0.39 at the
  /// nominal 0.30, docs/dem.md), so the drop test calibrates this factor (docs/calibration.md).
  double soft_restitution_scale = 0.574;
  /// The soft law's own rolling and friction scales (same meaning as rolling_scale and
  /// friction_scale, read only by HertzMindlinContactLaw). Not calibrated yet, the impulse
  /// law's values: the soft law's heap design (docs/calibration.md, "The soft law") has not
  /// chosen a set, so the defaults keep the soft law where it was when it shared the impulse
  /// law's knobs.
  double soft_rolling_scale = 0.14;
  double soft_friction_scale = 0.75;
  /// Adhesion force = the study's fraction of the lighter weight (DemMaterial) x this, read by
  /// both laws: the study's design varied the adhesion as its third factor (docs/physics.md), so
  /// the twin's design does too (docs/calibration.md). 1.0: the study's 0.58 itself.
  double adhesion_scale = 1.0;
  /// Soft contacts: Bullet's per-contact stiffness and damping (from Hertz and e).
  bool soft_contacts = false;
  /// Impact speed at which the Hertz stiffness is linearised (the stream's speed at the
  /// cutter lip after a 0.3 m drop: sqrt(2 g 0.3) = 2.4 m/s).
  double reference_impact_speed_m_per_s = 2.4;
};

/// Which contact law resolves the contacts (contact_laws.h).
enum class ContactLawKind { kImpulse, kHertzMindlin };

/// Where the falling stream's particles come from (stream_generator.h).
enum class StreamModel {
  /// Thrown off belt 2's head pulley (head_pulley_discharge.h): positions and velocities
  /// at the cutter from the belt speed, the pulley radius and the drop height.
  kHeadPulley,
  /// Uniform over the request's footprint (width x depth), vertical free fall from the drop
  /// height (the stage before issue 12 item 3; kept for comparisons and fixtures).
  kUniformFootprint,
};

/// Belt 2's head pulley and the bed on the belt (issue 12 item 3). The belt speed and width
/// are the plant's (`belts.belt_2.*`, copied by twin/dem_factory); the rest is assumed,
/// each value with its source in docs/dem.md ("The stream from the head pulley").
struct DischargeConfig {
  double belt_speed_m_per_s = 0.10;  // belt 2, assumed 10 cm/s (plant_models/config.h)
  double belt_width_m = 0.30;        // plant_models/config.h BeltConfig default (assumed)
  /// Pulley radius: assumed 0.1 m (a 200 mm drum, the smallest CEMA drum for a light
  /// 300 mm sample belt; no figure in the study).
  double pulley_radius_m = 0.10;
  /// Direction the belt runs, in the cutter frame, from the cutter path (+s) towards +q
  /// (across the path, radially outward for the vezin). Assumed 0: the belt runs along
  /// the cutter's motion, so the bed's thickness lies along the path.
  double belt_heading_rad = 0.0;
};

/// Optional size spread within a class (issue 12 item 2). The study simulated one size per
/// class, so the default is none. With spread s > 0 the diameters of a class
/// are uniform by number over [d (1 - s), d (1 + s)], resolved as `subclasses` equal-width
/// sub-classes of their own diameter and mass (size_spread_pass_model.h).
struct SizeSpreadConfig {
  double fraction = 0.0;
  int subclasses = 5;
};

struct DemConfig {
  /// Worker threads of the stage's task scheduler (1: everything on the calling thread).
  int threads = 1;
  /// Below this many broadphase pairs per thread the per-step pair loop runs on the calling
  /// thread (waking workers costs more); the result is the same either way.
  int parallel_min_pairs_per_thread = 2048;
  /// Fixed Bullet step. Tunnelling bound: (fall speed + cutter speed) * dt must stay under
  /// half the smallest radius: (2.43 + 1.05) m/s * 1.6e-4 s = 0.56 mm < 0.625 mm.
  double time_step_s = 1.6e-4;
  int solver_iterations = 10;
  /// Representative slice of the stream across the cutter path (along the slot). 0: the
  /// whole stream depth (every particle simulated). A slice of depth d of a stream of depth
  /// D simulates one sphere for every D / d of the stream (stream_generator.h).
  double vezin_slice_depth_m = 0.0;
  double primary_slice_depth_m = 0.02;
  /// Geometry the plant does not describe (assumed): how far the lips reach beyond the
  /// stream along the slot, height above the knife edges where particles enter the domain.
  /// (The lips' width is the cutter's, plant::CutterGeometry::lip_width_m.)
  double lip_margin_m = 0.02;
  double injection_height_m = 0.035;
  /// After the window: keep stepping until every particle is classified or at rest on the
  /// cutter (slower than rest_speed relative to it for rest_steps steps), at most this long.
  double settle_max_s = 0.25;
  double rest_speed_m_per_s = 0.02;
  int rest_steps = 100;
  /// Legacy VTK output (one file per frame); empty: off.
  std::string vtk_dir;
  int vtk_every_steps = 25;
  DemMaterial material;
  ContactKnobs knobs;
  /// kHertzMindlin needs a time step that resolves its contacts (about 1e-5 s for the fines,
  /// HertzMindlinContactLaw::MaxTimeStep); the stage refuses a longer one.
  ContactLawKind contact_law = ContactLawKind::kImpulse;
  StreamModel stream_model = StreamModel::kHeadPulley;
  DischargeConfig discharge;
  SizeSpreadConfig size_spread;
};

}  // namespace sampleline::dem
