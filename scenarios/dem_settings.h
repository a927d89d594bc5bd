#pragma once

// The particle stage's settings as a scenario gives them (SI units), validated by the
// scenario schema. scenarios/ does not depend on dem/: twin/dem_factory maps this struct
// onto dem::DemConfig field by field, and tests/twin/dem_factory_test.cc checks that the
// defaults here are dem::DemConfig's (dem/dem_config.h has the sources of each figure).

#include <string>

namespace sampleline::scenarios {

struct DemMaterialSettings {
  double young_particle_pa = 1.0e7;
  double young_boundary_pa = 1.0e11;
  double poisson_ratio = 0.25;
  double restitution = 0.30;
  double rolling_friction = 0.69;
  double friction_particle_belt = 0.70;
  double friction_particle_sampler = 0.50;
  double friction_particle_particle = 0.90;
  double adhesion_distance_m = 0.00125;
  double adhesion_fraction = 0.58;
};

struct DemContactSettings {
  double restitution_scale = 1.0;
  double rolling_scale = 0.14;
  double friction_scale = 0.75;
  double soft_restitution_scale = 0.574;
  double soft_rolling_scale = 0.14;   // not calibrated yet, the impulse law's value
  double soft_friction_scale = 0.75;  // not calibrated yet, the impulse law's value
  bool soft_contacts = false;
  double reference_impact_speed_m_per_s = 2.4;
};

struct DemSettings {
  int threads = 1;
  double time_step_s = 1.6e-4;
  int solver_iterations = 10;
  double vezin_slice_depth_m = 0.0;  // 0: the whole stream depth
  double primary_slice_depth_m = 0.02;
  double lip_margin_m = 0.02;
  double injection_height_m = 0.035;
  double settle_max_s = 0.25;
  double rest_speed_m_per_s = 0.02;
  int rest_steps = 100;
  std::string contact_law = "impulse";       // impulse | hertz_mindlin
  std::string stream_model = "head_pulley";  // head_pulley | uniform_footprint
  double pulley_radius_m = 0.10;
  double belt_heading_rad = 0.0;
  double size_spread = 0.0;
  int size_spread_subclasses = 5;
  // The LIGGGHTS reference engine (pass_model: liggghts; dem/liggghts/liggghts_config.h).
  int liggghts_ranks = 1;
  std::string liggghts_hostfile;  // empty: this machine
  DemMaterialSettings material;
  DemContactSettings contact;
};

}  // namespace sampleline::scenarios
