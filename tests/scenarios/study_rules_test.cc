// Issue #8: the sampling-rule checks flag, in the study's sweeps, the points that break
// the rules (aperture under 3 D, edge angles under the threshold, speed over 0.6 m/s)
// and no others. The verdicts depend on the configuration only, so this runs the
// shipped sweep files through the same SetParameter + CheckSamplingRules as a sweep.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "plant_models/checks/checks.h"
#include "scenarios/scenario.h"

namespace sampleline {
namespace {

using Flags = std::map<std::string, std::string>;  // rule -> "warn" or "fail"

Flags NonPassing(const scenarios::Scenario& sc) {
  Flags out;
  for (const auto& c : plant::CheckSamplingRules(sc.line)) {
    if (c.verdict != plant::Verdict::kPass) out[c.rule] = plant::ToString(c.verdict);
  }
  return out;
}

TEST(StudyRules, EachSweepFlagsExactlyThePointsThatBreakARule) {
  const std::filesystem::path repo = std::getenv("SAMPLELINE_SOURCE_DIR");
  const auto sweeps = scenarios::LoadSweeps(repo / "scenarios/study/all.yaml");
  // Expected non-passing rules per point, from the study's thresholds with D = 15 mm:
  //   aperture >= 3 D = 45 mm (and >= 10 mm: every level passes that one);
  //   edge angle >= 50 deg fails below, and below the 59 deg internal friction angle it
  //   warns (the study saw fines on the blade tops below 50 deg);
  //   cutter speed <= 0.6 m/s (60 cm/s passes, 75 and up fail);
  //   the feed rate breaks no rule at 60-120 t/h.
  //   and the vezin's speed is checked at the stream's outer edge, its fastest point (issue
  //   30): the study's speeds are stated at the inner edge (the shipped default), so every
  //   level's outer edge moves 137.1 / 97.1 = 1.41 x faster, 45 cm/s there 63.5 cm/s: every
  //   point of every sweep fails it (docs/study.md).
  const Flags speed = {{"vezin_speed_at_most_0.6", "fail"}};
  auto with_speed = [&speed](Flags f) {
    f.insert(speed.begin(), speed.end());
    return f;
  };
  const std::map<std::string, std::map<double, Flags>> expected = {
      {"aperture",
       {{15, with_speed({{"vezin_aperture_at_least_3D", "fail"}})},
        {22.5, with_speed({{"vezin_aperture_at_least_3D", "fail"}})},
        {30, with_speed({{"vezin_aperture_at_least_3D", "fail"}})},
        {45, speed},
        {60, speed}}},
      {"cutter_speed", {{45, speed}, {60, speed}, {75, speed}, {90, speed}, {105, speed}}},
      {"edge_angle",
       {{1, with_speed({{"vezin_edge_angle", "fail"}})},
        {20, with_speed({{"vezin_edge_angle", "fail"}})},
        {35, with_speed({{"vezin_edge_angle", "fail"}})},
        {50, with_speed({{"vezin_edge_angle", "warn"}})},
        {70, speed}}},
      {"feed_rate", {{60, speed}, {73, speed}, {90, speed}, {105, speed}, {120, speed}}},
  };
  ASSERT_EQ(sweeps.size(), expected.size());
  for (const auto& spec : sweeps) {
    ASSERT_TRUE(expected.count(spec.name)) << spec.name;
    for (const double v : spec.values) {
      scenarios::Scenario sc = spec.base;
      scenarios::SetParameter(sc, spec.parameter, v, spec.source);
      EXPECT_EQ(NonPassing(sc), expected.at(spec.name).at(v)) << spec.name << " = " << v;
    }
  }
}

}  // namespace
}  // namespace sampleline
