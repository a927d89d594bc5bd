#include "dem/stream_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/dem/pass_fixtures.h"

namespace sampleline::dem {
namespace {

TEST(StreamGeneratorTest, WholeParticlesAndTheRemainderCarryTheWindowsMassPerClass) {
  testing::PassSpec spec;
  const plant::CutterPassRequest r = testing::MakePass(spec);
  const std::vector<double> m = plant::ClassParticleMasses(r.material);
  kernel::RandomEngine rng(7);
  const GeneratedStream g = GenerateStream(r, 0.0, {}, 100, rng);
  EXPECT_EQ(g.multiplicity, 1.0);  // the whole stream depth: every particle simulated
  const double window = r.window_end_s - r.window_start_s;
  std::vector<std::int64_t> n(g.fed_kg.size(), 0);
  for (const auto& p : g.particles) {
    ++n[static_cast<std::size_t>(p.class_index)];
    // Inside the window and the stream footprint.
    EXPECT_GE(p.cross_time_s, r.window_start_s);
    EXPECT_LE(p.cross_time_s, r.window_end_s);
    EXPECT_GE(p.s_m, r.stream.start_m);
    EXPECT_LE(p.s_m, r.stream.start_m + r.stream.width_m);
    EXPECT_LE(std::fabs(p.q_m), 0.5 * r.stream.depth_m);
  }
  for (std::size_t j = 0; j < g.fed_kg.size(); ++j) {
    // The integral of a constant flow over the window.
    EXPECT_NEAR(g.fed_kg[j], spec.flow_kg_per_s * spec.material.classes[j].mass_fraction * window,
                1e-15);
    // N_j = floor(M_j / m_j) whole spheres of their own mass; the rest, less than one
    // sphere, is carried.
    EXPECT_EQ(n[j], g.count[j]);
    EXPECT_EQ(g.count[j], static_cast<std::int64_t>(std::floor(g.fed_kg[j] / m[j])));
    EXPECT_GE(g.remainder_kg[j], 0.0);
    EXPECT_LT(g.remainder_kg[j], m[j]);
    EXPECT_NEAR(static_cast<double>(g.count[j]) * m[j] + g.remainder_kg[j], g.fed_kg[j], 1e-15);
  }
  // Ids are unique and continue from first_id.
  std::vector<bool> seen(g.particles.size(), false);
  for (const auto& p : g.particles) {
    const auto k = static_cast<std::size_t>(p.id - 100);
    ASSERT_LT(k, seen.size());
    EXPECT_FALSE(seen[k]);
    seen[k] = true;
  }
  for (std::size_t i = 1; i < g.particles.size(); ++i) {
    EXPECT_LE(g.particles[i - 1].cross_time_s, g.particles[i].cross_time_s);
  }
}

TEST(StreamGeneratorTest, ACoarseClassMayHaveNoParticleAndTheRemainderKeepsMassExact) {
  // A thin stream: per window the 15 mm class (5.0 g a sphere) carries far less than one
  // sphere, so most windows have none; carried from window to window, the remainders add up
  // to whole spheres, and over 40 windows spheres + the last remainder = all that fell.
  testing::PassSpec spec;
  spec.flow_kg_per_s = 0.02;
  const plant::CutterPassRequest r = testing::MakePass(spec);
  const std::size_t coarse = r.material.classes.size() - 1;
  const double m = plant::ClassParticleMasses(r.material)[coarse];
  kernel::RandomEngine rng(5);
  plant::PerClass carried;
  double fed = 0.0;
  std::int64_t spheres = 0;
  int empty_windows = 0;
  for (int i = 0; i < 40; ++i) {
    const GeneratedStream g = GenerateStream(r, 0.0, carried, 0, rng);
    ASSERT_LT(g.fed_kg[coarse], m);  // less than one sphere per window
    fed += g.fed_kg[coarse];
    spheres += g.count[coarse];
    empty_windows += g.count[coarse] == 0 ? 1 : 0;
    carried = g.remainder_kg;
  }
  EXPECT_GT(empty_windows, 0);
  EXPECT_GT(spheres, 0);
  EXPECT_NEAR(static_cast<double>(spheres) * m + carried[coarse], fed, 1e-15);
}

TEST(StreamGeneratorTest, ASliceSimulatesOneSphereForEveryDepthOverSlice) {
  testing::PassSpec spec;
  spec.kind = plant::CutterKind::kPrimaryLinear;
  spec.stream_depth_m = 0.3;
  spec.flow_kg_per_s = 20.0;
  const plant::CutterPassRequest r = testing::MakePass(spec);
  kernel::RandomEngine rng(3);
  const GeneratedStream g = GenerateStream(r, 0.03, {}, 0, rng);
  EXPECT_DOUBLE_EQ(g.slice_depth_m, 0.03);
  EXPECT_DOUBLE_EQ(g.multiplicity, 10.0);  // 0.3 m / 0.03 m
  // A 1/10 slice: floor(M / (10 m)) fines, each standing for 10 of the stream's.
  const double unit = 10.0 * plant::ClassParticleMasses(r.material).at(0);
  EXPECT_EQ(g.count[0], static_cast<std::int64_t>(std::floor(g.fed_kg[0] / unit)));
  EXPECT_NEAR(static_cast<double>(g.count[0]) * unit + g.remainder_kg[0], g.fed_kg[0], 1e-12);
}

TEST(StreamGeneratorTest, TheRequestsBeltThrowsTheStream) {
  // The belt that throws the stream travels in the pass request (plant_models/cutter_pass.h):
  // a request naming belt 2 at 5 cm/s and 40 cm wide gives, draw for draw, the stream of an
  // engine configured with that belt, whatever the engine's own belt (the default 10 cm/s,
  // 30 cm); and a request that names no belt gets the engine's, which throws another stream.
  testing::PassSpec spec;
  const plant::CutterPassRequest r = testing::MakePass(spec);
  ASSERT_EQ(r.geometry.kind, plant::CutterKind::kVezinRotary);  // the pulley throws for it
  StreamOptions engine;
  engine.model = StreamModel::kHeadPulley;
  StreamOptions configured = engine;
  configured.discharge.belt_speed_m_per_s = 0.05;
  configured.discharge.belt_width_m = 0.40;
  plant::CutterPassRequest named = r;
  named.stream.belt_speed_m_per_s = 0.05;
  named.stream.belt_width_m = 0.40;
  kernel::RandomEngine a(3), b(3), c(3);
  const GeneratedStream from_request = GenerateStream(named, 0.0, {}, 1, a, engine);
  const GeneratedStream from_engine = GenerateStream(r, 0.0, {}, 1, b, configured);
  const GeneratedStream engines_belt = GenerateStream(r, 0.0, {}, 1, c, engine);
  ASSERT_EQ(from_request.particles.size(), from_engine.particles.size());
  ASSERT_EQ(from_request.particles.size(), engines_belt.particles.size());
  ASSERT_FALSE(from_request.particles.empty());
  bool differs = false;
  for (std::size_t i = 0; i < from_request.particles.size(); ++i) {
    const StreamParticle& p = from_request.particles[i];
    const StreamParticle& q = from_engine.particles[i];
    EXPECT_EQ(p.s_m, q.s_m);
    EXPECT_EQ(p.q_m, q.q_m);
    EXPECT_EQ(p.cross_time_s, q.cross_time_s);
    EXPECT_EQ(p.v_s_m_per_s, q.v_s_m_per_s);
    EXPECT_EQ(p.v_z_m_per_s, q.v_z_m_per_s);
    const StreamParticle& e = engines_belt.particles[i];
    differs = differs || e.s_m != p.s_m || e.q_m != p.q_m || e.v_s_m_per_s != p.v_s_m_per_s;
  }
  EXPECT_TRUE(differs) << "a belt at twice the speed threw the same stream";
}

TEST(StreamGeneratorTest, RejectsInconsistentStreams) {
  testing::PassSpec spec;
  plant::CutterPassRequest r = testing::MakePass(spec);
  r.stream.segments[0].flow_kg_per_s.pop_back();
  kernel::RandomEngine rng(1);
  EXPECT_THROW(GenerateStream(r, 0.0, {}, 0, rng), std::invalid_argument);
  r = testing::MakePass(spec);
  r.stream.segments[0].flow_kg_per_s[0] = -1.0;
  EXPECT_THROW(GenerateStream(r, 0.0, {}, 0, rng), std::invalid_argument);
  r = testing::MakePass(spec);
  const std::size_t n = r.material.classes.size();
  EXPECT_THROW(GenerateStream(r, 0.0, plant::PerClass(n - 1, 0.0), 0, rng), std::invalid_argument);
  plant::PerClass carried(n, 0.0);
  carried[0] = -1e-6;  // a negative remainder
  EXPECT_THROW(GenerateStream(r, 0.0, carried, 0, rng), std::invalid_argument);
  carried[0] = plant::ClassParticleMasses(r.material).at(0);  // a whole particle is not a remainder
  EXPECT_THROW(GenerateStream(r, 0.0, carried, 0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::dem
