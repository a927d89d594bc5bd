#pragma once

// The list sections of a scenario: material.classes, feed.feeders, faults. Item checks
// (types, ranges, sums, caps) live here; checks against other keys are in validate.cc.

#include <yaml-cpp/yaml.h>

#include "scenarios/reader.h"

namespace sampleline::scenarios::detail {

inline constexpr std::size_t kMaxClasses = 127;  // what a bus message can carry (codec)
inline constexpr std::size_t kMaxFeeders = 16;
inline constexpr std::size_t kMaxFaults = 1000;

void ParseClasses(const Context& ctx, const YAML::Node& node, Scenario& sc);
void ParseFeeders(const Context& ctx, const YAML::Node& node, Scenario& sc);
void ParseFaults(const Context& ctx, const YAML::Node& node, Scenario& sc);

}  // namespace sampleline::scenarios::detail
