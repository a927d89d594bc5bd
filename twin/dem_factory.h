#pragma once

#include <filesystem>
#include <memory>

#include "dem/dem_config.h"
#include "dem/liggghts/liggghts_config.h"
#include "plant_models/cutter_pass.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {

/// The particle stage's configuration from the scenario's validated `dem:` settings
/// (the schema in scenarios/ checked every key and range; this only maps fields).
dem::DemConfig MakeDemConfig(const scenarios::DemSettings& settings);

/// The Bullet particle stage, configured from the scenario's `dem:` section.
/// With `vtk_dir`, every pass writes VTK frames there (`run --vtk`).
std::unique_ptr<plant::CutterPassModel> MakeDemPassModel(const scenarios::Scenario& scenario,
                                                         const std::filesystem::path& vtk_dir = {});

/// The LIGGGHTS reference engine with the same dem.* physics (dem/liggghts/), on
/// dem.liggghts_ranks ranks. Each pass's script, meshes, dump and log go to a folder under
/// `work_dir` (a temporary folder when empty), kept when the pass fails.
dem::liggghts::LiggghtsConfig MakeLiggghtsConfig(const scenarios::DemSettings& settings,
                                                 const std::filesystem::path& work_dir = {});
std::unique_ptr<plant::CutterPassModel> MakeLiggghtsPassModel(
    const scenarios::Scenario& scenario, const std::filesystem::path& work_dir = {});

}  // namespace sampleline::twin
