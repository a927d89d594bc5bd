#pragma once

// The landings CSV of the belt-transfer experiment (dem/lab/belt_transfer_landing.h:
// seed,id,class,diameter_m,x1_m,z1_m,x2_m,z2_m,displacement_m,fate), read for the
// transfer's landing kernel (plant_models/fits/landing_kernel_fit.h).

#include <filesystem>
#include <string>
#include <vector>

#include "plant_models/config.h"
#include "plant_models/fits/landing_kernel_fit.h"

namespace sampleline::twin {

inline constexpr const char* kLandingHeader =
    "seed,id,class,diameter_m,x1_m,z1_m,x2_m,z2_m,displacement_m,fate";

/// The grains of `path` that landed in the pile (fate on_belt_2) and were on belt 1 when
/// the transfer started (z1_m above minus half of `drop_height_m`: a grain that bounced
/// off belt 1 during the pour lies on belt 2 already and did not make the transfer). Each
/// sample's run is `run_offset` + its seed. Every other fate (splashed, spilled) is valid and
/// skipped.
/// @throws std::invalid_argument (file:line: column 'value': what is allowed) on a bad
/// header, row, class or diameter of `material`, or a non-finite place of a landed grain.
std::vector<plant::LandingSample> ReadLandingCsv(const std::filesystem::path& path,
                                                 const plant::MaterialConfig& material,
                                                 double drop_height_m, long long run_offset);

}  // namespace sampleline::twin
