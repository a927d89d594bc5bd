// The hand-over of the stream to LIGGGHTS (entry_plan.h): a few particles of the head-pulley
// stream, created by the pass script at slice starts, must be where the Bullet stage's
// injection state (StateAbove, StreamEntry) puts them on their ballistic trajectories, at
// every frame LIGGGHTS writes, horizontal velocity included. Far from any wall, so nothing
// but gravity acts: LIGGGHTS' velocity Verlet is exact for constant acceleration, and the
// dump keeps 10 significant digits, so the difference is round-off (< 1e-9 m, < 1e-8 m/s).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "dem/contact_law.h"
#include "dem/liggghts/convex_mesh.h"
#include "dem/liggghts/dump_reader.h"
#include "dem/liggghts/entry_plan.h"
#include "dem/liggghts/launcher.h"
#include "dem/stream_generator.h"
#include "tests/dem/pass_fixtures.h"
#include "tests/liggghts/test_dir.h"

namespace sampleline::dem::liggghts {
namespace {

TEST(LiggghtsEntryTest, HeadPulleyParticlesFollowTheBulletStagesTrajectories) {
  const DemConfig dem;
  ASSERT_EQ(dem.stream_model, StreamModel::kHeadPulley);
  const plant::CutterPassRequest request = testing::MakePass({});
  const kernel::RandomStreams streams(request.seed);
  kernel::RandomEngine rng = streams.Stream("dem.stream");
  kernel::RandomEngine redraw_rng = streams.Stream("dem.stream.redraw");
  GeneratedStream gen = GenerateStream(request, dem.vezin_slice_depth_m, {}, 0, rng,
                                       {dem.stream_model, dem.discharge, dem.material.restitution});
  std::vector<double> diameters;
  for (const auto& c : request.material.classes) diameters.push_back(c.diameter_m);
  const CutterModel cutter(request.geometry, 0.5 * gen.slice_depth_m + dem.lip_margin_m);
  const MotionPath path(request.motion);
  const EntryKinematics entry =
      EntryFor(request.stream.drop_height_m, dem.injection_height_m, 0.5 * diameters.back());
  // Six particles 50 apart in the stream (~20 ms, centimetres apart in flight), starting
  // from the one the pulley throws fastest across, so that there is a horizontal speed to
  // hand over.
  ASSERT_GT(gen.particles.size(), 300u);
  std::size_t fastest = 0;
  double fastest_v = -1.0;
  for (std::size_t i = 0; i + 250 < gen.particles.size(); ++i) {
    const EntryState e = StreamEntry(cutter, gen.particles[i], entry.z_entry_m);
    if (std::hypot(e.v[0], e.v[1]) > fastest_v) {
      fastest_v = std::hypot(e.v[0], e.v[1]);
      fastest = i;
    }
  }
  std::vector<StreamParticle> few;
  for (std::size_t i = 0; i < 6; ++i) few.push_back(gen.particles[fastest + i * 50]);
  gen.particles = few;

  const double time_step =
      DefaultTimeStep(dem, diameters, request.material.particle_density_kg_per_m3);
  const int steps_per_slice = static_cast<int>(std::lround(1e-3 / time_step));
  const double slice_s = steps_per_slice * time_step;
  const double t0 = StreamEntry(cutter, few.front(), entry.z_entry_m).t_s - 0.3 * slice_s;
  const int slices = static_cast<int>(std::ceil(
                         (StreamEntry(cutter, few.back(), entry.z_entry_m).t_s - t0) / slice_s)) +
                     8;
  const std::vector<HeldParticle> held;
  const EntryPlan plan = PlanEntries(
      {&gen, &held, &cutter, &path, &request.stream, diameters, entry, t0, slice_s, slices},
      redraw_rng);
  ASSERT_EQ(plan.redraws, 0);  // spread out in time: no entry point overlaps another

  // The head pulley throws the stream forward, and the feed chute's walls (rebounds at
  // e = 0.3, stream_generator.cc) take most of it: what is left across the path is of the
  // order of mm/s (measured: at most 1.6 mm/s in this stream), but it is not zero, and it
  // must be handed over exactly.
  std::map<std::int64_t, EntryState> expected;  // by pid
  double max_horizontal = 0.0;
  for (std::size_t i = 0; i < few.size(); ++i) {
    expected[static_cast<std::int64_t>(i + 1)] = StreamEntry(cutter, few[i], entry.z_entry_m);
    const EntryState& e = expected[static_cast<std::int64_t>(i + 1)];
    max_horizontal = std::max(max_horizontal, std::hypot(e.v[0], e.v[1]));
  }
  EXPECT_GT(max_horizontal, 5e-4) << "the fastest of the stream: " << fastest_v << " m/s";

  PassScript script;
  script.rotary = true;
  script.density_kg_per_m3 = request.material.particle_density_kg_per_m3;
  script.table = MakePairTable(dem.material, diameters, script.density_kg_per_m3);
  script.time_step_s = time_step;
  script.steps_per_slice = steps_per_slice;
  script.slices.resize(static_cast<std::size_t>(slices));
  std::array<double, 6> box{1e30, -1e30, 1e30, -1e30, 1e30, -1e30};
  for (int k = 0; k < slices; ++k) {
    script.slices[static_cast<std::size_t>(k)].enter = plan.per_slice[static_cast<std::size_t>(k)];
  }
  for (const auto& [pid, e] : expected) {
    for (int d = 0; d < 3; ++d) {
      box[2 * d] = std::min(box[2 * d], e.x[d] - 0.1);
      box[2 * d + 1] = std::max(box[2 * d + 1], e.x[d] + 0.1);
    }
  }
  box[4] -= 0.2;  // room for the fall over the run (< 8 slices at ~2.4 m/s)
  script.first_settle = slices;
  script.rest_speed_m_per_s = 0.0;
  script.rest_floor_z_m = box[4];
  // A small plate in a corner of the box, far from every trajectory: the script needs a mesh.
  const auto dir = testing::FreshTestDir("entry_test");
  std::vector<Point3> plate;
  for (double x : {box[0] + 0.001, box[0] + 0.005}) {
    for (double y : {box[2] + 0.001, box[2] + 0.005}) {
      for (double z : {box[4] + 0.001, box[4] + 0.002}) plate.push_back({x, y, z});
    }
  }
  WriteAsciiStl(ConvexHullSurface(plate), "plate", dir / "plate.stl");
  script.mesh_files = {"plate.stl"};
  script.box = box;
  {
    std::ofstream out(dir / "pass.in");
    out << PassScriptText(script);
  }
  LiggghtsConfig config;
  config.max_wall_s = 120.0;
  RunLiggghts(config, dir / "pass.in", dir, "entry test");

  DumpLimits limits{static_cast<std::int64_t>(few.size()), static_cast<std::int64_t>(few.size()),
                    ClassType(static_cast<int>(diameters.size()) - 1)};
  int checked = 0;
  std::map<std::int64_t, int> seen;
  ReadDump(dir / script.dump_file, limits, [&](const DumpFrame& frame) {
    const double t = t0 + static_cast<double>(frame.timestep) * script.time_step_s;
    for (const DumpAtom& a : frame.atoms) {
      const EntryState at = Ballistic(expected.at(a.pid), t - expected.at(a.pid).t_s);
      for (int d = 0; d < 3; ++d) {
        EXPECT_NEAR(a.x[d], at.x[d], 1e-9) << "pid " << a.pid << " t " << t << " axis " << d;
        EXPECT_NEAR(a.v[d], at.v[d], 1e-8) << "pid " << a.pid << " t " << t << " axis " << d;
      }
      ++seen[a.pid];
      ++checked;
    }
  });
  // Every particle written at least at the frame after its creation, most several times.
  EXPECT_EQ(seen.size(), few.size());
  EXPECT_GE(checked, static_cast<int>(few.size()) * 8);
}

}  // namespace
}  // namespace sampleline::dem::liggghts
