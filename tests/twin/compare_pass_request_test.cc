// compare-pass's study-scale pass (twin/cli/compare_pass_command.h, PrimaryRequest): the
// primary cutter crossing the whole feed stream, timed as the vezin's passes are. No
// particle engine: the geometric model answers it.

#include <gtest/gtest.h>

#include "plant_models/config.h"
#include "plant_models/stations/geometric_pass.h"
#include "twin/cli/compare_pass_command.h"

namespace sampleline::twin {
namespace {

TEST(ComparePassRequest, ThePrimaryPassTakesThePlantsIncrement) {
  const plant::LineConfig line;  // the original settings (config.h)
  const plant::CutterPassRequest r = PrimaryRequest(line, 1);
  EXPECT_EQ(r.geometry.kind, plant::CutterKind::kPrimaryLinear);
  // The window: lip + A + W + lip at 0.45 m/s (8 mm lips, A 50 mm, W 300 mm): 0.8133 s.
  EXPECT_NEAR(r.window_end_s - r.window_start_s, (0.008 + 0.05 + 0.30 + 0.008) / 0.45, 1e-12);
  // The leading knife edge is at the stream's near edge at t = 1 s, at constant speed,
  // sampled over the whole window.
  ASSERT_FALSE(r.motion.empty());
  EXPECT_LT(r.motion.front().t_s, r.window_start_s);
  EXPECT_GT(r.motion.back().t_s, r.window_end_s);
  for (const auto& m : r.motion) {
    EXPECT_NEAR(m.position_m, r.stream.start_m + 0.45 * (m.t_s - 1.0), 1e-12);
  }

  // A correct cutter takes Q A_p / V = 20.28 kg/s x 0.05 m / 0.45 m/s = 2.253 kg, the
  // plant's nominal increment (config.h, "Derivation of the belt lengths"): what falls in
  // the window (the geometric model integrates the request's stream) times the correct
  // cutter's share.
  plant::GeometricPassModel geometric;
  const plant::CutterPassResult g = geometric.Pass(r);
  double fed = 0.0;
  for (double f : g.fed_kg) fed += f;
  const PassVariant primary{"primary", true, line.primary.aperture_m, 0.0, 0.45};
  EXPECT_NEAR(fed * IdealShare(line, primary), line.feed.total_rate_kg_per_s * 0.05 / 0.45, 1e-9);
  EXPECT_NEAR(fed * IdealShare(line, primary), 2.253, 0.001);
}

}  // namespace
}  // namespace sampleline::twin
