#include "twin/dem_factory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/bullet_pass_model.h"
#include "dem/contact_laws.h"
#include "dem/contact_table.h"
#include "dem/liggghts/liggghts_pass_model.h"
#include "dem/size_spread_pass_model.h"

namespace sampleline::twin {

dem::DemConfig MakeDemConfig(const scenarios::DemSettings& s) {
  dem::DemConfig c;  // fields with no scenario key keep dem's defaults
  c.threads = s.threads;
  c.time_step_s = s.time_step_s;
  c.solver_iterations = s.solver_iterations;
  c.vezin_slice_depth_m = s.vezin_slice_depth_m;
  c.primary_slice_depth_m = s.primary_slice_depth_m;
  c.lip_margin_m = s.lip_margin_m;
  c.injection_height_m = s.injection_height_m;
  c.settle_max_s = s.settle_max_s;
  c.rest_speed_m_per_s = s.rest_speed_m_per_s;
  c.rest_steps = s.rest_steps;
  if (s.contact_law == "impulse") {
    c.contact_law = dem::ContactLawKind::kImpulse;
  } else if (s.contact_law == "hertz_mindlin") {
    c.contact_law = dem::ContactLawKind::kHertzMindlin;
  } else {
    throw std::invalid_argument("dem.contact_law: '" + s.contact_law +
                                "' is not impulse or hertz_mindlin");
  }
  if (s.stream_model == "head_pulley") {
    c.stream_model = dem::StreamModel::kHeadPulley;
  } else if (s.stream_model == "uniform_footprint") {
    c.stream_model = dem::StreamModel::kUniformFootprint;
  } else {
    throw std::invalid_argument("dem.stream_model: '" + s.stream_model +
                                "' is not head_pulley or uniform_footprint");
  }
  c.discharge.pulley_radius_m = s.pulley_radius_m;
  c.discharge.belt_heading_rad = s.belt_heading_rad;
  c.size_spread.fraction = s.size_spread;
  c.size_spread.subclasses = s.size_spread_subclasses;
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
  c.knobs.friction_scale = s.contact.friction_scale;
  c.knobs.soft_restitution_scale = s.contact.soft_restitution_scale;
  c.knobs.soft_rolling_scale = s.contact.soft_rolling_scale;
  c.knobs.soft_friction_scale = s.contact.soft_friction_scale;
  c.knobs.soft_contacts = s.contact.soft_contacts;
  c.knobs.reference_impact_speed_m_per_s = s.contact.reference_impact_speed_m_per_s;
  return c;
}

dem::DemConfig MakeDemConfig(const scenarios::Scenario& scenario) {
  dem::DemConfig c = MakeDemConfig(scenario.dem);
  c.discharge.belt_speed_m_per_s = scenario.line.belts.belt_2.speed_m_per_s;
  c.discharge.belt_width_m = scenario.line.belts.belt_2.width_m;
  const auto law = dem::MakeContactLaw(c);
  if (law->soft() && scenario.where.count("dem.time_step_s") == 0) {
    // The soft law's step must resolve its shortest contact (the smallest sphere of the
    // material, a sub-class of it with a size spread, on a wall); the world refuses longer.
    std::vector<double> diameters;
    for (const auto& k : scenario.line.material.classes) {
      diameters.push_back(k.diameter_m * (1.0 - c.size_spread.fraction));
    }
    const dem::ContactTable table(*law, diameters,
                                  scenario.line.material.particle_density_kg_per_m3);
    const double impulse_step = c.time_step_s;
    c.time_step_s = std::min(c.time_step_s, table.max_time_step_s());
    if (scenario.where.count("dem.rest_steps") == 0) {
      c.rest_steps = static_cast<int>(
          std::ceil(static_cast<double>(c.rest_steps) * impulse_step / c.time_step_s));
    }
  }
  return c;
}

std::unique_ptr<plant::CutterPassModel> MakeDemPassModel(const scenarios::Scenario& scenario,
                                                         const std::filesystem::path& vtk_dir) {
  dem::DemConfig config = MakeDemConfig(scenario);
  config.vtk_dir = vtk_dir.string();
  auto model = std::make_unique<dem::BulletPassModel>(config);
  if (config.size_spread.fraction > 0.0) {
    return std::make_unique<dem::SizeSpreadPassModel>(std::move(model), config.size_spread);
  }
  return model;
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
  dem::liggghts::LiggghtsConfig config = MakeLiggghtsConfig(scenario.dem, work_dir);
  // The same stream as the Bullet stage's: thrown off the plant's belt 2.
  config.dem.discharge = MakeDemConfig(scenario).discharge;
  const dem::SizeSpreadConfig spread = config.dem.size_spread;
  auto model = std::make_unique<dem::liggghts::LiggghtsPassModel>(std::move(config));
  if (spread.fraction > 0.0) {
    return std::make_unique<dem::SizeSpreadPassModel>(std::move(model), spread);
  }
  return model;
}

}  // namespace sampleline::twin
