#pragma once

#include <memory>

#include "dem/dem_config.h"
#include "plant_models/cutter_pass.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {

/// The particle stage's configuration from the scenario's validated `dem:` settings
/// (the schema in scenarios/ checked every key and range; this only maps fields).
dem::DemConfig MakeDemConfig(const scenarios::DemSettings& settings);

/// The Bullet particle stage, configured from the scenario's `dem:` section.
std::unique_ptr<plant::CutterPassModel> MakeDemPassModel(const scenarios::Scenario& scenario);

}  // namespace sampleline::twin
