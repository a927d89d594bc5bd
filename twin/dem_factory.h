#pragma once

#include <filesystem>
#include <memory>

#include "dem/dem_config.h"
#include "dem/liggghts/liggghts_config.h"
#include "plant_models/cutter_pass.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {

/// The whole scenario's particle-stage configuration: its `dem:` keys (scenario.dem, which
/// the schema binds directly), belt 2's speed and width from the plant (`belts.belt_2.*`,
/// the head pulley's discharge), and with the soft law, unless the scenario sets
/// `dem.time_step_s`, the law's resolving time step for the scenario's classes (rest_steps
/// scaled to keep the same rest time unless set).
dem::DemConfig MakeDemConfig(const scenarios::Scenario& scenario);

/// The Bullet particle stage, configured from the scenario's `dem:` section (with a size
/// spread, wrapped so that each class is resolved as its sub-classes).
/// With `vtk_dir`, every pass writes VTK frames there (`run --vtk`).
std::unique_ptr<plant::CutterPassModel> MakeDemPassModel(const scenarios::Scenario& scenario,
                                                         const std::filesystem::path& vtk_dir = {});

/// The LIGGGHTS reference engine with the same dem.* physics (dem/liggghts/): the scenario's
/// `dem:` keys with the stream thrown off the plant's belt 2 (the soft law's time step is
/// LIGGGHTS' own), on dem.liggghts_ranks ranks. Each pass's script, meshes, dump and log go
/// to a folder under `work_dir` (a temporary folder when empty), kept when the pass fails.
dem::liggghts::LiggghtsConfig MakeLiggghtsConfig(const scenarios::Scenario& scenario,
                                                 const std::filesystem::path& work_dir = {});
std::unique_ptr<plant::CutterPassModel> MakeLiggghtsPassModel(
    const scenarios::Scenario& scenario, const std::filesystem::path& work_dir = {});

}  // namespace sampleline::twin
