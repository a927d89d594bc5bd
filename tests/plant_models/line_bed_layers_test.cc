// The bed's layering reaches the pass model (issue 14 item 3): every pass request the line
// builds carries, per stream segment, the discharging column's per-layer class flows, and
// they add up to the segment's flow.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "plant_models/per_class.h"
#include "plant_models/stations/geometric_pass.h"
#include "plant_models/stations/line.h"
#include "plant_models/stations/vezin_feed.h"

namespace sampleline::plant {
namespace {

/// The geometric model, keeping every request it answers.
class RecordingModel final : public CutterPassModel {
 public:
  std::string name() const override { return "recording"; }
  CutterPassResult Pass(const CutterPassRequest& request) override {
    requests.push_back(request);
    return inner.Pass(request);
  }
  GeometricPassModel inner;
  std::vector<CutterPassRequest> requests;
};

TEST(LineBedLayersTest, EveryPassCarriesTheColumnsLayersAndTheyAddUpToItsFlow) {
  LineConfig config;
  config.cycles = 1;
  config.state_sample_period_s = 0.0;
  RecordingModel model;
  RunLine(config, model);
  ASSERT_GE(model.requests.size(), 7u);
  const std::size_t layers = static_cast<std::size_t>(config.belts.segregation.grid_layers);
  // Share of the two coarsest classes in the top half of the bed and in the bottom half,
  // over the whole discharge: the segregated pile carries its coarse on top.
  double top = 0.0, bottom = 0.0, top_all = 0.0, bottom_all = 0.0;
  for (const CutterPassRequest& r : model.requests) {
    ASSERT_EQ(r.stream.bed_layers_kg_per_s.size(), r.stream.segments.size());
    for (std::size_t i = 0; i < r.stream.segments.size(); ++i) {
      const auto& bed = r.stream.bed_layers_kg_per_s[i];
      const PerClass& flow = r.stream.segments[i].flow_kg_per_s;
      if (Sum(flow) <= 0.0) continue;
      ASSERT_EQ(bed.size(), layers);
      PerClass sum(flow.size(), 0.0);
      for (const PerClass& layer : bed) AddTo(sum, layer);
      for (std::size_t j = 0; j < flow.size(); ++j) {
        EXPECT_NEAR(sum[j], flow[j], 1e-12 * Sum(flow));  // shares of one column sum to 1
      }
      const double dt = r.stream.segments[i].t1_s - r.stream.segments[i].t0_s;
      for (std::size_t k = 0; k < layers; ++k) {
        const double coarse = bed[k][3] + bed[k][4];
        (k >= layers / 2 ? top : bottom) += coarse * dt;
        (k >= layers / 2 ? top_all : bottom_all) += Sum(bed[k]) * dt;
      }
    }
  }
  // The layers hold equal volumes of their column, so a mixed bed has equal coarse shares
  // above and below; the default trip's pile is segregated (docs/segregation.md: the coarse
  // rise, percolation): the top half holds a larger coarse share.
  EXPECT_GT(top / top_all, 1.2 * bottom / bottom_all);
  std::printf("13.3 + 15 mm share of the bed's top half %.3f, bottom half %.3f\n", top / top_all,
              bottom / bottom_all);
}

TEST(LineBedLayersTest, TheFeedAddsConcurrentBedsAndSpreadsAMixedOneEvenly) {
  // Two sources at once (two piles discharging together): a layered one (2 layers, class 0
  // on the belt, class 1 on top) and a mixed one; the taken segment's layers are the
  // layered source's plus half of the mixed one's flow in each.
  VezinFeed feed(2);
  const kernel::SimTime t0 = kernel::SimTime::FromMicros(0);
  const kernel::SimTime t1 = kernel::SimTime::FromMicros(1000000);
  feed.Open(1, t0, 0, {1.0, 2.0}, {{1.0, 0.0}, {0.0, 2.0}});
  feed.Open(2, t0, 1, {4.0, 6.0});
  feed.Close(1, t1);
  feed.Close(2, t1);
  const VezinFeed::Taken taken = feed.TakeUntil(t1);
  ASSERT_EQ(taken.segments.size(), 1u);
  ASSERT_EQ(taken.bed_layers.size(), 1u);
  const std::vector<PerClass> expected = {{1.0 + 2.0, 0.0 + 3.0}, {0.0 + 2.0, 2.0 + 3.0}};
  EXPECT_EQ(taken.bed_layers[0], expected);
  EXPECT_EQ(taken.segments[0].flow_kg_per_s, (PerClass{5.0, 8.0}));
  // Mixed sources alone carry no layering (an empty entry: the mixed bed).
  VezinFeed mixed(2);
  mixed.Open(1, t0, 0, {1.0, 1.0});
  mixed.Close(1, t1);
  EXPECT_TRUE(mixed.TakeUntil(t1).bed_layers.at(0).empty());
}

}  // namespace
}  // namespace sampleline::plant
