// The virtual lab's poured heap in LIGGGHTS (dem/lab/liggghts_heap.h, issue 31 item 3): the
// script pours the Bullet lab's particles from its inlet, and the heap's end state is read
// back and measured by the Bullet lab's estimator. The full 2000-particle heap is a run by
// hand (liggghts_lab_run, journaled in docs/calibration/liggghts_lab/); here a small one.

#include "dem/lab/liggghts_heap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <regex>
#include <string>

#include "dem/lab/lab_tools.h"

namespace sampleline::dem {
namespace {

// The script creates each particle of the seed's class sequence once, with our id, at the
// inlet 3 top sizes (45 mm) above the resting top that LIGGGHTS reads (${zin}, the highest
// such plane so far), and runs one pour interval (0.5 ms, whole steps) per attempt.
TEST(LiggghtsHeapTest, ScriptPoursTheBulletLabsSequence) {
  const DemConfig config;
  const plant::MaterialConfig material;
  const LiggghtsHeapScriptResult s =
      LiggghtsHeapScript(config, material, 40, 7, {}, "heap.dump", "heap.end");
  const std::vector<int> sequence = PouredClassSequence(material, 40, 7);
  EXPECT_EQ(s.pours, 40);
  const std::regex create(R"(create_atoms (\d+) single \S+ \S+ (\S+) units box)");
  int k = 0;
  for (auto it = std::sregex_iterator(s.text.begin(), s.text.end(), create);
       it != std::sregex_iterator(); ++it, ++k) {
    ASSERT_LT(k, 40);
    EXPECT_EQ(std::stoi((*it)[1]), sequence[static_cast<std::size_t>(k)] + 2) << k;
    EXPECT_EQ((*it)[2], k == 0 ? "0.045" : "${zin}") << k;
  }
  EXPECT_EQ(k, 40);
  EXPECT_NE(s.text.find("variable zc equal \"c_top+0.045\""), std::string::npos);
  const long interval = std::lround(5e-4 / s.time_step_s);
  EXPECT_NE(s.text.find("run " + std::to_string(interval) + "\n"), std::string::npos);
  // The floor is the belt (the wall type's friction 0.7 with every class).
  EXPECT_NE(s.text.find("zplane 0.0"), std::string::npos);
  EXPECT_NE(s.text.find("coefficientFriction peratomtypepair 6 0 0.7"), std::string::npos);
}

// A small heap (120 particles) in LIGGGHTS: every particle enters and stays (the floor is
// 1 m across), the mass is the classes' counts times their sphere masses, and it settles
// into a heap with a flank the estimator reads.
TEST(LiggghtsHeapTest, SmallHeapKeepsEveryParticle) {
  const DemConfig config;
  const plant::MaterialConfig material;
  const int count = 120;
  const LiggghtsHeapResult r = RunLiggghtsHeapTest(config, material, count, 11);
  EXPECT_EQ(r.heap.particles, count);
  double mass = 0.0;
  for (int c : PouredClassSequence(material, count, 11)) {
    const double rad = 0.5 * material.classes[static_cast<std::size_t>(c)].diameter_m;
    mass += material.particle_density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * rad * rad * rad;
  }
  EXPECT_NEAR(r.heap.poured_mass_kg, mass, 1e-12 * mass);
  for (const SettledGrain& g : r.heap.grains) {
    EXPECT_GE(g.z, g.radius - 1e-4);  // on or above the floor (Hertz overlaps are microns)
  }
  EXPECT_GT(r.heap.height_m, 0.0);
}

}  // namespace
}  // namespace sampleline::dem
