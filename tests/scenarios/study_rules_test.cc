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
  const std::map<std::string, std::map<double, Flags>> expected = {
      {"aperture",
       {{15, {{"vezin_aperture_at_least_3D", "fail"}}},
        {22.5, {{"vezin_aperture_at_least_3D", "fail"}}},
        {30, {{"vezin_aperture_at_least_3D", "fail"}}},
        {45, {}},
        {60, {}}}},
      {"cutter_speed",
       {{45, {}},
        {60, {}},
        {75, {{"vezin_speed_at_most_0.6", "fail"}}},
        {90, {{"vezin_speed_at_most_0.6", "fail"}}},
        {105, {{"vezin_speed_at_most_0.6", "fail"}}}}},
      {"edge_angle",
       {{1, {{"vezin_edge_angle", "fail"}}},
        {20, {{"vezin_edge_angle", "fail"}}},
        {35, {{"vezin_edge_angle", "fail"}}},
        {50, {{"vezin_edge_angle", "warn"}}},
        {70, {}}}},
      {"feed_rate", {{60, {}}, {73, {}}, {90, {}}, {105, {}}, {120, {}}}},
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
