#pragma once

#include <filesystem>
#include <memory>

#include "plant_models/cutter_pass.h"
#include "scenarios/scenario.h"

namespace sampleline::twin {

/// The Bullet particle stage, configured from the scenario's `dem:` section.
/// With `vtk_dir`, every pass writes VTK frames there (`run --vtk`).
/// @throws std::invalid_argument on bad settings (naming the key).
std::unique_ptr<plant::CutterPassModel> MakeDemPassModel(const scenarios::Scenario& scenario,
                                                         const std::filesystem::path& vtk_dir = {});

}  // namespace sampleline::twin
