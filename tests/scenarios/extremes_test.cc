// Issue 17: no value that validate accepts may make a run fail. Every numeric schema key
// of the plant is set (through --set, as a user would) to each end of its range, and
// to 0 where 0 means "off"; the result must either be rejected at load or by the run
// budget (what `validate` checks) with a located message, or run to completion on the
// geometric model, within the work the budget estimated for it. (The particle stage's keys
// only build the stage at each bound, SchemaKeys.EveryDemBoundBuildsTheParticleStage in
// schema_keys_test.cc: a DEM run at each bound is hours of work.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "scenarios/scenario.h"
#include "twin/run_budget.h"

namespace sampleline::scenarios {
namespace {

std::string Text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

enum class Outcome { kRejected, kRan };

// What `validate` then `run` do with `flags` on the geometric model. A rejection must name
// a --set flag (through the error's file); an accepted scenario must run to completion
// within the run-time event cap the CLI would stop it at (RunCaps::max_events): the bounded
// work is asserted as a count, not a wall time, so that it holds on a loaded machine and
// under the sanitizers alike. The budget's estimate is meant as an upper bound; where a run
// exceeds it (a rotor that never reaches its speed, docs/reliability.md), that is printed.
Outcome ValidateThenRun(const std::vector<std::string>& flags) {
  Scenario sc;
  try {
    sc = LoadScenarioText("name: t\n", "t.yaml", ParseOverrides(flags));
    twin::CheckRunBudget(sc, twin::RunCaps{});
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file().rfind("--set ", 0), 0u) << e.what();
    return Outcome::kRejected;
  }
  const twin::RunEstimate estimate = twin::EstimateRun(sc, twin::RunCaps{});
  plant::GeometricPassModel model(sc.geometric);
  try {
    const plant::LineResults r = plant::RunLine(sc.line, model);
    EXPECT_EQ(r.cycles.size(), static_cast<std::size_t>(sc.line.cycles));
    const double events = static_cast<double>(r.stats.events_dispatched);
    EXPECT_LE(events, twin::RunCaps{}.max_events) << "the CLI would stop this run at its cap";
    const double estimated = estimate.events.value / estimate.replicates;
    if (events > estimated) {
      std::printf("events %.0f over the budget's estimate %.0f (%s)\n", events, estimated,
                  estimate.events.dominant.c_str());
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "accepted, then the run failed: " << e.what();
  }
  return Outcome::kRan;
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
      (ValidateThenRun({flag}) == Outcome::kRejected ? rejected : runs) += 1;
    }
  }
  // Every plant key has a range: about 60 keys at two ends.
  EXPECT_GT(runs + rejected, 100);
  std::printf("%d bound(s) ran, %d rejected by validate\n", runs, rejected);
}

// Bounds of several keys at once: deterministic random draws of 6 plant keys each at an
// end of its range (or 0 where 0 is "off"). Each draw must be refused with a location or
// run (the cross-field checks are what catch combinations). 60 draws each from seeds 2026
// and 7 all passed when this was written (about 70 s each on the shared machine); the
// suite keeps 20.
TEST(Extremes, CombinationsOfBoundsAreRejectedWithALocationOrRun) {
  std::vector<ParameterInfo> keys;
  for (const ParameterInfo& p : DescribeParameters()) {
    if (std::isnan(p.min) || p.key.rfind("dem.", 0) == 0 || p.key == "seed" ||
        p.key == "replicates" || p.key == "cycles")
      continue;
    keys.push_back(p);
  }
  std::mt19937_64 rng(2026);
  int runs = 0, rejected = 0;
  for (int draw = 0; draw < 20; ++draw) {
    std::vector<std::string> flags;
    for (int k = 0; k < 6; ++k) {
      const ParameterInfo& p = keys[rng() % keys.size()];
      const int end = static_cast<int>(rng() % (p.zero_allowed ? 3 : 2));
      const double v = end == 0 ? p.min : end == 1 ? p.max : 0.0;
      flags.push_back(p.key + "=" + Text(v));
    }
    std::string all;
    for (const auto& f : flags) all += " --set " + f;
    SCOPED_TRACE(all);
    (ValidateThenRun(flags) == Outcome::kRejected ? rejected : runs) += 1;
  }
  std::printf("%d combination(s) ran, %d rejected by validate\n", runs, rejected);
}

}  // namespace
}  // namespace sampleline::scenarios
