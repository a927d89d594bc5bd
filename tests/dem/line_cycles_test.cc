// Issue 12 item 6 with the particle stage in the line: a cycle's material stays in its
// cycle's books. What the stage holds when the vezin parks drains into that cycle's reject
// or is carried over explicitly (CycleRecord::carried_out_kg), and the next cycle books it
// as an input (carried_in_kg); nothing is charged across cycles silently.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem/bullet_pass_model.h"
#include "plant_models/per_class.h"
#include "plant_models/stations/line.h"

namespace sampleline::plant {
namespace {

TEST(DemLineCycles, EachCyclesBooksCloseExactlyPerClass) {
  LineConfig config;
  config.cycles = 3;
  config.state_sample_period_s = 0.0;
  // Flat blade tops (1 deg): fines come to rest on them and are still there when the
  // vezin parks, so there is something to carry over (with 70 deg only the stream's
  // part-sphere remainders would be).
  config.vezin.edge_angle_rad = DegToRad(1.0);
  dem::BulletPassModel model;
  const LineResults r = RunLine(config, model);
  ASSERT_EQ(r.cycles.size(), 3u);
  const std::size_t n = config.material.classes.size();
  double carried_total = 0.0;
  for (const CycleRecord& c : r.cycles) {
    EXPECT_TRUE(c.complete && !c.cut_short) << c.cycle;
    EXPECT_GE(c.increments.size(), 7u);  // the plant's 8 increments (config.h), give or take
    const double scale = Sum(c.lot_kg);
    for (std::size_t j = 0; j < n; ++j) {
      // lot + carried in = sample + reject + carried out, per class (round-off only).
      EXPECT_NEAR(c.lot_kg[j] + c.carried_in_kg[j],
                  c.sample_kg[j] + c.reject_kg[j] + c.carried_out_kg[j], 1e-12 * scale)
          << "cycle " << c.cycle << " class " << j;
      // What a cycle carries out is exactly what the next one books as carried in.
      const double in_expected =
          c.cycle == 0 ? 0.0 : r.cycles[static_cast<std::size_t>(c.cycle - 1)].carried_out_kg[j];
      EXPECT_EQ(c.carried_in_kg[j], in_expected) << "cycle " << c.cycle << " class " << j;
      EXPECT_GE(c.carried_out_kg[j], 0.0);
    }
    carried_total += Sum(c.carried_out_kg);
    std::printf("cycle %d: %zu increments, sample %.4f kg, carried in %.5f kg, out %.5f kg\n",
                c.cycle, c.increments.size(), Sum(c.sample_kg), Sum(c.carried_in_kg),
                Sum(c.carried_out_kg));
  }
  EXPECT_GT(carried_total, 0.0);  // the test saw something carried over
  // And the line's balance closes: the last cycle's carried-out material is what the stage
  // still holds (in flight).
  EXPECT_LT(r.balance.MaxRelativeResidual(), 1e-9);
}

}  // namespace
}  // namespace sampleline::plant
