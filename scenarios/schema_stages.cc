// The pass models' keys: `dem.*` (the particle engines: each row binds a member of
// dem::DemConfig, or of dem::liggghts::LiggghtsConfig for the LIGGGHTS engine's own two, by
// SAMPLELINE_MEMBER; dem/dem_config.h gives the source of every default) and `geometric.*`
// (plant::GeometricPassOptions, its row by SAMPLELINE_MEMBER too). SI units, as in the
// engines' structs.

#include "scenarios/schema.h"

namespace sampleline::scenarios::detail {

namespace {

void AddGeometricParams(std::vector<Param>& s) {
  s.push_back(Number("geometric.edge_rebound_fraction", "", 1.0, 0, 1,
                     "Fraction of the particles striking a blade edge that bounce away (0: pure "
                     "centre-of-gravity rule; the default is measured on the particle stage by "
                     "`calibrate edge-rebound`, docs/plant_model.md)",
                     SAMPLELINE_MEMBER(geometric.edge_rebound_fraction)));
}

void AddDemNumericsParams(std::vector<Param>& s) {
  // Numerics of the stage. The time-step bound keeps Bullet's fixed step under the
  // tunnelling limit of docs/dem.md; below 1 us a pass would take hours.
  s.push_back(Integer("dem.threads", 1, 64, "Worker threads of the particle stage",
                      SAMPLELINE_MEMBER(dem.threads)));
  s.push_back(Number("dem.time_step_s", "s", 1.0, 1e-6, 1e-3, "Fixed Bullet time step",
                     SAMPLELINE_MEMBER(dem.time_step_s)));
  s.push_back(Integer("dem.solver_iterations", 1, 1000, "Constraint-solver iterations per step",
                      SAMPLELINE_MEMBER(dem.solver_iterations)));
  {
    Param p = Number("dem.vezin_slice_depth_m", "m", 1.0, 0.005, 1,
                     "Slice of the stream across the vezin cutter path that is simulated "
                     "(0: the whole stream depth; each particle's mass is scaled up)",
                     SAMPLELINE_MEMBER(dem.vezin_slice_depth_m));
    p.zero_allowed = true;
    s.push_back(std::move(p));
  }
  {
    Param p = Number("dem.primary_slice_depth_m", "m", 1.0, 0.005, 1,
                     "Slice of the stream across the primary cutter path that compare-pass's "
                     "primary particle pass simulates (the line's primary cutter is never a "
                     "particle pass; 0: the whole stream)",
                     SAMPLELINE_MEMBER(dem.primary_slice_depth_m));
    p.zero_allowed = true;
    s.push_back(std::move(p));
  }
  s.push_back(Number("dem.lip_margin_m", "m", 1.0, 0, 0.2,
                     "How far the lips reach beyond the stream along the slot (assumed)",
                     SAMPLELINE_MEMBER(dem.lip_margin_m)));
  s.push_back(Number("dem.injection_height_m", "m", 1.0, 0.001, 1,
                     "Height above the knife edges where particles enter the domain",
                     SAMPLELINE_MEMBER(dem.injection_height_m)));
  s.push_back(Number("dem.settle_max_s", "s", 1.0, 0, 10,
                     "Longest settling after the pass window (until every particle is "
                     "classified or at rest)",
                     SAMPLELINE_MEMBER(dem.settle_max_s)));
  s.push_back(Number("dem.rest_speed_m_per_s", "m/s", 1.0, 1e-4, 1,
                     "A particle slower than this relative to the cutter is at rest",
                     SAMPLELINE_MEMBER(dem.rest_speed_m_per_s)));
  s.push_back(Integer("dem.rest_steps", 1, 100000,
                      "Steps a particle must stay slow to count as at rest",
                      SAMPLELINE_MEMBER(dem.rest_steps)));

  s.push_back(Choice<dem::ContactLawKind>(
      "dem.contact_law",
      {{"impulse", dem::ContactLawKind::kImpulse},
       {"hertz_mindlin", dem::ContactLawKind::kHertzMindlin}},
      "Contact law of the particle stage: impulse contacts (restitution per impact) "
      "or the soft Hertz-Mindlin law (E, Poisson; its own resolving time step when "
      "dem.time_step_s is not given; docs/dem.md)",
      SAMPLELINE_MEMBER(dem.contact_law)));
  s.push_back(Choice<dem::StreamModel>(
      "dem.stream_model",
      {{"head_pulley", dem::StreamModel::kHeadPulley},
       {"uniform_footprint", dem::StreamModel::kUniformFootprint}},
      "Where the falling stream's particles come from: thrown off belt 2's head "
      "pulley (belt speed, pulley radius, drop height) or uniform over the vezin's "
      "stream footprint in vertical free fall",
      SAMPLELINE_MEMBER(dem.stream_model)));
  s.push_back(Number("dem.discharge.pulley_radius_m", "m", 1.0, 0.02, 2,
                     "Radius of belt 2's head pulley (assumed 0.1 m: a 200 mm drum)",
                     SAMPLELINE_MEMBER(dem.discharge.pulley_radius_m)));
  s.push_back(Number("dem.discharge.belt_heading_deg", "deg", kDeg, -180, 180,
                     "Direction belt 2 runs in the cutter frame, from the cutter path towards "
                     "across it (assumed 0: along the cutter's motion)",
                     SAMPLELINE_MEMBER(dem.discharge.belt_heading_rad)));
  {
    Param p = Number("dem.size_spread", "", 1.0, 0.01, 0.5,
                     "Size spread within a class: diameters uniform by number over "
                     "d (1 +- this) (0: one size per class, as the study)",
                     SAMPLELINE_MEMBER(dem.size_spread.fraction));
    p.zero_allowed = true;
    s.push_back(std::move(p));
  }
  s.push_back(Integer("dem.size_spread_subclasses", 1, 20,
                      "Sub-classes that resolve the size spread of each class",
                      SAMPLELINE_MEMBER(dem.size_spread.subclasses)));
}

void AddDemMaterialParams(std::vector<Param>& s) {
  // The study's DEM material parameters (docs/dem.md, "Contact mapping").
  const std::string m = "dem.material.";
  s.push_back(Number(m + "young_particle_pa", "Pa", 1.0, 1e5, 1e12,
                     "Young's modulus of the particles (used by soft contacts)",
                     SAMPLELINE_MEMBER(dem.material.young_particle_pa)));
  s.push_back(Number(m + "young_boundary_pa", "Pa", 1.0, 1e5, 1e12,
                     "Young's modulus of belts and sampler (used by soft contacts)",
                     SAMPLELINE_MEMBER(dem.material.young_boundary_pa)));
  s.push_back(Number(m + "poisson_ratio", "", 1.0, 0, 0.49,
                     "Poisson's ratio (assumed; used by soft contacts)",
                     SAMPLELINE_MEMBER(dem.material.poisson_ratio)));
  s.push_back(Number(m + "restitution", "", 1.0, 0, 1, "Coefficient of restitution",
                     SAMPLELINE_MEMBER(dem.material.restitution)));
  s.push_back(Number(m + "rolling_friction", "", 1.0, 0, 2,
                     "Rolling friction coefficient (torque = mu_r R* F_n)",
                     SAMPLELINE_MEMBER(dem.material.rolling_friction)));
  s.push_back(Number(m + "friction_particle_belt", "", 1.0, 0, 2, "Static friction particle-belt",
                     SAMPLELINE_MEMBER(dem.material.friction_particle_belt)));
  s.push_back(Number(m + "friction_particle_sampler", "", 1.0, 0, 2,
                     "Static friction particle-sampler",
                     SAMPLELINE_MEMBER(dem.material.friction_particle_sampler)));
  s.push_back(Number(m + "friction_particle_particle", "", 1.0, 0, 2,
                     "Static friction particle-particle",
                     SAMPLELINE_MEMBER(dem.material.friction_particle_particle)));
  s.push_back(Number(m + "adhesion_distance_m", "m", 1.0, 0, 0.01, "Gap below which adhesion acts",
                     SAMPLELINE_MEMBER(dem.material.adhesion_distance_m)));
  s.push_back(Number(m + "adhesion_fraction", "", 1.0, 0, 10,
                     "Adhesion force as a fraction of the lighter particle's weight",
                     SAMPLELINE_MEMBER(dem.material.adhesion_fraction)));
}

void AddDemContactParams(std::vector<Param>& s) {
  // The Bullet-side mapping of the contact law (docs/dem.md, "Virtual calibration").
  const std::string k = "dem.contact.";
  s.push_back(
      Number(k + "restitution_scale", "", 1.0, 0, 10,
             "Bullet restitution = restitution x this (calibrated 1.0, docs/calibration.md)",
             SAMPLELINE_MEMBER(dem.knobs.restitution_scale)));
  s.push_back(Number(k + "rolling_scale", "", 1.0, 0, 10,
                     "Bullet rolling lever arm = rolling_friction x R* x this (calibrated 0.14, "
                     "docs/calibration.md)",
                     SAMPLELINE_MEMBER(dem.knobs.rolling_scale)));
  s.push_back(Number(k + "friction_scale", "", 1.0, 0, 10,
                     "Bullet Coulomb cap = sliding friction x this (calibrated 0.75, "
                     "docs/calibration.md)",
                     SAMPLELINE_MEMBER(dem.knobs.friction_scale)));
  s.push_back(Number(k + "soft_restitution_scale", "", 1.0, 0.01, 3,
                     "Hertz-Mindlin dashpot sized for restitution x this (calibrated 0.574 by the "
                     "drop test, docs/calibration.md)",
                     SAMPLELINE_MEMBER(dem.knobs.soft_restitution_scale)));
  s.push_back(Number(k + "soft_rolling_scale", "", 1.0, 0, 10,
                     "Hertz-Mindlin rolling lever arm = rolling_friction x R* x this (not "
                     "calibrated yet, the impulse law's value 0.14, docs/calibration.md)",
                     SAMPLELINE_MEMBER(dem.knobs.soft_rolling_scale)));
  s.push_back(Number(k + "soft_friction_scale", "", 1.0, 0, 10,
                     "Hertz-Mindlin Coulomb cap = sliding friction x this (not calibrated yet, "
                     "the impulse law's value 0.75, docs/calibration.md)",
                     SAMPLELINE_MEMBER(dem.knobs.soft_friction_scale)));
  s.push_back(Number(k + "adhesion_scale", "", 1.0, 0, 10,
                     "Adhesion force = adhesion_fraction x weight x this, both laws (1.0: the "
                     "study's value; the design's third factor, docs/calibration.md)",
                     SAMPLELINE_MEMBER(dem.knobs.adhesion_scale)));
  s.push_back(Boolean(k + "soft_contacts",
                      "Per-contact stiffness and damping from Hertz and the restitution",
                      SAMPLELINE_MEMBER(dem.knobs.soft_contacts)));
  s.push_back(Number(k + "reference_impact_speed_m_per_s", "m/s", 1.0, 0.01, 100,
                     "Impact speed at which the Hertz stiffness is linearised (soft contacts)",
                     SAMPLELINE_MEMBER(dem.knobs.reference_impact_speed_m_per_s)));
}

void AddLiggghtsParams(std::vector<Param>& s) {
  // The LIGGGHTS reference engine (pass_model: liggghts, docs/dem.md "LIGGGHTS"): the same
  // dem.* physics, run as a child process on this many MPI ranks.
  s.push_back(Integer("dem.liggghts_ranks", 1, 4096,
                      "MPI ranks of each LIGGGHTS pass (1: liggghts alone; more: mpirun -np N)",
                      SAMPLELINE_MEMBER(liggghts.ranks)));
  s.push_back(Text("dem.liggghts_hostfile", {},
                   "Open MPI hostfile for the LIGGGHTS passes (empty: this machine only)",
                   SAMPLELINE_MEMBER(liggghts.hostfile)));
}

}  // namespace

void AddStageParams(std::vector<Param>& s) {
  AddGeometricParams(s);
  AddDemNumericsParams(s);
  AddDemMaterialParams(s);
  AddDemContactParams(s);
  AddLiggghtsParams(s);
}

}  // namespace sampleline::scenarios::detail
