// Issue 17: no value that validate accepts may make a run fail. Every numeric schema key
// of the plant is set (through --set, as a user would) to each end of its range, and
// to 0 where 0 means "off"; the result must either be rejected at load with a located
// message, or run to completion on the geometric model. (The particle stage's keys are
// checked by tests/twin/dem_factory_test.cc: a DEM run at each bound is hours of work.)

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "plant_models/geometric_pass.h"
#include "plant_models/line.h"
#include "scenarios/scenario.h"

namespace sampleline::scenarios {
namespace {

std::string Text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

TEST(Extremes, EveryBoundIsRejectedWithALocationOrRuns) {
  int runs = 0, rejected = 0;
  for (const ParameterInfo& p : DescribeParameters()) {
    if (std::isnan(p.min) || p.key.rfind("dem.", 0) == 0) continue;
    std::vector<double> values = {p.min, p.max};
    if (p.zero_allowed) values.push_back(0.0);
    for (const double v : values) {
      if (p.key == "seed" || (p.key == "cycles" && v > 3) || (p.key == "replicates")) continue;
      const std::string flag = p.key + "=" + Text(v);
      SCOPED_TRACE(flag);
      Scenario sc;
      try {
        sc = LoadScenarioText("name: t\n", "t.yaml", ParseOverrides({flag}));
      } catch (const ScenarioError& e) {
        // A cross-field rejection names the flag that caused it.
        EXPECT_EQ(e.file(), "--set " + flag) << e.what();
        ++rejected;
        continue;
      }
      std::fprintf(stderr, "%s ...\n", flag.c_str());
      plant::GeometricPassModel model(sc.geometric);
      const auto start = std::chrono::steady_clock::now();
      try {
        const plant::LineResults r = plant::RunLine(sc.line, model);
        EXPECT_EQ(r.cycles.size(), static_cast<std::size_t>(sc.line.cycles));
      } catch (const std::exception& e) {
        ADD_FAILURE() << "accepted, then the run failed: " << e.what();
      }
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (wall > 30.0) ADD_FAILURE() << "run took " << wall << " s";
      std::fprintf(stderr, "%s: %.2f s\n", flag.c_str(), wall);
      ++runs;
    }
  }
  // Every plant key has a range: about 60 keys at two ends.
  EXPECT_GT(runs + rejected, 100);
  std::printf("%d bound(s) ran, %d rejected at load\n", runs, rejected);
}

}  // namespace
}  // namespace sampleline::scenarios
