#include "twin/dem_factory.h"

#include "dem/bullet_pass_model.h"
#include "dem/liggghts/liggghts_pass_model.h"

namespace sampleline::twin {

dem::DemConfig MakeDemConfig(const scenarios::DemSettings& s) {
  dem::DemConfig c;  // fields with no scenario key keep dem's defaults
  c.threads = s.threads;
  c.time_step_s = s.time_step_s;
  c.solver_iterations = s.solver_iterations;
  c.vezin_slice_depth_m = s.vezin_slice_depth_m;
  c.primary_slice_depth_m = s.primary_slice_depth_m;
  c.lip_width_m = s.lip_width_m;
  c.lip_margin_m = s.lip_margin_m;
  c.injection_height_m = s.injection_height_m;
  c.settle_max_s = s.settle_max_s;
  c.rest_speed_m_per_s = s.rest_speed_m_per_s;
  c.rest_steps = s.rest_steps;
  c.material.young_particle_pa = s.material.young_particle_pa;
  c.material.young_boundary_pa = s.material.young_boundary_pa;
  c.material.poisson_ratio = s.material.poisson_ratio;
  c.material.restitution = s.material.restitution;
  c.material.rolling_friction = s.material.rolling_friction;
  c.material.friction_particle_belt = s.material.friction_particle_belt;
  c.material.friction_particle_sampler = s.material.friction_particle_sampler;
  c.material.friction_particle_particle = s.material.friction_particle_particle;
  c.material.adhesion_distance_m = s.material.adhesion_distance_m;
  c.material.adhesion_fraction = s.material.adhesion_fraction;
  c.knobs.restitution_scale = s.contact.restitution_scale;
  c.knobs.rolling_scale = s.contact.rolling_scale;
  c.knobs.soft_contacts = s.contact.soft_contacts;
  c.knobs.reference_impact_speed_m_per_s = s.contact.reference_impact_speed_m_per_s;
  return c;
}

std::unique_ptr<plant::CutterPassModel> MakeDemPassModel(const scenarios::Scenario& scenario,
                                                         const std::filesystem::path& vtk_dir) {
  dem::DemConfig config = MakeDemConfig(scenario.dem);
  config.vtk_dir = vtk_dir.string();
  return std::make_unique<dem::BulletPassModel>(config);
}

dem::liggghts::LiggghtsConfig MakeLiggghtsConfig(const scenarios::DemSettings& settings,
                                                 const std::filesystem::path& work_dir) {
  dem::liggghts::LiggghtsConfig config;
  config.dem = MakeDemConfig(settings);
  config.ranks = settings.liggghts_ranks;
  config.hostfile = settings.liggghts_hostfile;
  config.work_dir = work_dir.string();
  return config;
}

std::unique_ptr<plant::CutterPassModel> MakeLiggghtsPassModel(
    const scenarios::Scenario& scenario, const std::filesystem::path& work_dir) {
  return std::make_unique<dem::liggghts::LiggghtsPassModel>(
      MakeLiggghtsConfig(scenario.dem, work_dir));
}

}  // namespace sampleline::twin
