#pragma once

// The single-particle incline test of the virtual lab (issue 31 item 2; docs/physics.md, "DEM
// parameters"): a lone sphere set down at rest on a surface tilted by a, held for a while;
// the steepest tilt at which it stays, found by bisection. The surfaces are the study's
// three material pairs: a plate of the sampler's steel (mu 0.5) or of the belt (mu 0.7),
// and a particle bed, stood for by one fixed sphere of the same size with the line of
// centres tilted by a from the vertical (below). Beside it, the closed forms
// (rest_angle.h): the angle the law's mapped parameters give (what the engine should
// reproduce) and the angle the study's own parameters give (on the sampler's steel
// 41.6 deg: it slides when 0.5 (cos a + 0.58) = sin a; rolling, mu_r 0.69, holds it past
// that). The edge-angle question (fines on blade tops below 50 deg) depends on exactly that
// angle, so it is a response of the calibration design (calibration_design.h), not only a
// test.
//
// The particle bed. A sphere resting in the hollow of a bed has several contacts and no
// closed form; one contact with a sphere of its own size has one: the contact carries
// m g cos a + the adhesion along the line of centres and m g sin a across it, like a plate
// tilted by a, except that the rolling resistance's arm is mu_r R* with R* = R / 2, so the
// rolling coefficient of rest_angle.h is mu_r R* / R = mu_r / 2 (0.345: rolling governs, as
// against sliding's 0.9). The fixed sphere is a particle carried at zero velocity
// (ParticleWorld::Carry: kinematic, infinite mass in its contacts), so the pair is the
// engine's own particle-particle contact with the particle-particle friction, rolling arm
// and adhesion. The tilt is the angle of the line of centres from the vertical; beyond the
// rest angle the sphere rolls (or slides) off the fixed one, and the tilt grows as it goes.

#include "dem/contact_law.h"
#include "dem/dem_config.h"

namespace sampleline::dem {

struct InclineOptions {
  double diameter_m = 0.0025;  // the fines: what stays on blade tops
  double density_kg_per_m3 = 2830.0;
  /// The plate's surface (kSampler, kBelt), or kParticle: the fixed sphere of the same size.
  SurfaceKind surface = SurfaceKind::kSampler;
  /// How long the sphere is watched at each tilt. It moves when it is faster than
  /// moving_speed at the end or has gone a diameter: sliding or rolling at a tilt da above
  /// the critical one accelerates at about (5/7) g da, 1 cm/s after 0.5 s at da = 0.16 deg.
  double hold_s = 0.5;
  double moving_speed_m_per_s = 0.01;
  /// Bisection over [0, 90] deg down to this bracket (0.25 deg: 9 tilts).
  double resolution_rad = 0.25 * 3.14159265358979323846 / 180.0;
};

struct InclineTestResult {
  /// Steepest tilt at which the sphere stayed (rad; the bracket's lower end) and the
  /// shallowest at which it moved (the upper end; pi / 2 when it stayed at every tilt tried).
  double rest_angle_rad = 0.0;
  double moves_at_rad = 0.0;
  /// The closed forms (rest_angle.h): from the law's mapped friction cap and rolling arm
  /// with the adhesion it applies, and from the study's parameters as published.
  double mapped_rad = 0.0;
  double study_rad = 0.0;
  int tilts_tried = 0;
};

/// Runs the test with `config`'s law and knobs at `config`'s time step (see
/// SingleParticleTimeStep).
InclineTestResult RunInclineTest(const DemConfig& config, const InclineOptions& options = {});

/// The time step a single-particle test of a sphere of `diameter_m` runs at with `config`'s
/// law: the lab's kLabTimeStepS (calibration.h) for an impulse law, the soft law's resolving
/// step for that sphere (against the walls and its own size) when shorter.
double SingleParticleTimeStep(const DemConfig& config, double diameter_m, double density_kg_per_m3);

/// The closed-form rest angle of a lone sphere of the options' size on the options'
/// surface under `config`'s law as mapped (its friction cap and rolling arm over R, its
/// adhesion over the weight).
double MappedRestAngleRad(const DemConfig& config, const InclineOptions& options);

/// The same from the study's parameters (DemMaterial) with no scale knobs: sliding with the
/// pair's mu, rolling with mu_r R* / R (1 on a plate, 1/2 on a sphere of the same size), both
/// with the adhesion fraction as the normal force's boost; the smaller of the two.
double StudyRestAngleRad(const DemMaterial& material, SurfaceKind surface);

}  // namespace sampleline::dem
