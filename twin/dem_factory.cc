#include "twin/dem_factory.h"

#include <algorithm>
#include <cmath>

#include "dem/bullet_pass_model.h"
#include "dem/contact_laws.h"
#include "dem/contact_table.h"
#include "dem/liggghts/liggghts_pass_model.h"
#include "dem/size_spread_pass_model.h"

namespace sampleline::twin {

dem::DemConfig MakeDemConfig(const scenarios::Scenario& scenario) {
  // Fields with no scenario key keep dem's defaults. The belt that throws the stream is not
  // copied here: each pass request carries belt 2 as the line runs it (cutter_pass.h).
  dem::DemConfig c = scenario.dem;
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

dem::liggghts::LiggghtsConfig MakeLiggghtsConfig(const scenarios::Scenario& scenario,
                                                 const std::filesystem::path& work_dir) {
  dem::liggghts::LiggghtsConfig config = scenario.liggghts;
  // The same stream as the Bullet stage's: thrown off belt 2, which each request carries.
  config.dem = scenario.dem;
  config.work_dir = work_dir.string();
  return config;
}

std::unique_ptr<plant::CutterPassModel> MakeLiggghtsPassModel(
    const scenarios::Scenario& scenario, const std::filesystem::path& work_dir) {
  dem::liggghts::LiggghtsConfig config = MakeLiggghtsConfig(scenario, work_dir);
  const dem::SizeSpreadConfig spread = config.dem.size_spread;
  auto model = std::make_unique<dem::liggghts::LiggghtsPassModel>(std::move(config));
  if (spread.fraction > 0.0) {
    return std::make_unique<dem::SizeSpreadPassModel>(std::move(model), spread);
  }
  return model;
}

}  // namespace sampleline::twin
