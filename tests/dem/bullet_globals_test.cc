// Bullet's process-wide globals belong to one particle stage at a time and are given back.

#include "dem/bullet_globals.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>

#include "BulletCollision/BroadphaseCollision/btDbvtBroadphase.h"
#include "dem/bullet_pass_model.h"
#include "tests/dem/pass_fixtures.h"

namespace sampleline::dem {
namespace {

bool ForeignAdded(btManifoldPoint&, const btCollisionObjectWrapper*, int, int,
                  const btCollisionObjectWrapper*, int, int) {
  return false;
}

// Values no stage would set, so a leak or a missed restore shows.
BulletGlobalSettings Foreign() {
  BulletGlobalSettings s = BulletGlobalSettings::Current();
  s.contact_breaking_threshold = 0.0123f;
  s.dbvt_margin = 0.0456f;
  s.contact_added = &ForeignAdded;
  return s;
}

class BulletGlobalsTest : public ::testing::Test {
 protected:
  void SetUp() override { original_ = BulletGlobalSettings::Current(); }
  void TearDown() override {
    // Put back what the process had (the globals are not owned here).
    gContactBreakingThreshold = original_.contact_breaking_threshold;
    gDbvtMargin = original_.dbvt_margin;
    gContactAddedCallback = original_.contact_added;
  }
  void InstallForeign() {
    const BulletGlobalSettings f = Foreign();
    gContactBreakingThreshold = f.contact_breaking_threshold;
    gDbvtMargin = f.dbvt_margin;
    gContactAddedCallback = f.contact_added;
  }
  BulletGlobalSettings original_;
};

TEST_F(BulletGlobalsTest, SequentialPassModelsLeaveTheGlobalsAsTheyFoundThem) {
  InstallForeign();
  const BulletGlobalSettings before = BulletGlobalSettings::Current();
  testing::PassSpec spec;
  spec.flow_kg_per_s = 0.05;  // a light stream: a short pass
  for (int model_index = 0; model_index < 2; ++model_index) {
    {
      BulletPassModel model;
      EXPECT_TRUE(BulletGlobals::owned());
      // The stage's values while it lives (particle_world.h): the 1.25 mm adhesive distance
      // and the 0.5 mm leaf margin in Bullet's mm units, its own contact callback.
      EXPECT_FLOAT_EQ(gContactBreakingThreshold, 1.25f);
      EXPECT_FLOAT_EQ(gDbvtMargin, 0.5f);
      EXPECT_NE(gContactAddedCallback, &ForeignAdded);
      EXPECT_NE(gContactAddedCallback, nullptr);
      EXPECT_NE(btGetTaskScheduler(), before.task_scheduler);
      spec.seed = static_cast<std::uint64_t>(model_index) + 1;
      const plant::CutterPassResult r = model.Pass(testing::MakePass(spec));
      EXPECT_GT(model.last_diagnostics().particles_generated, 0);
      EXPECT_EQ(r.model, "dem");
    }
    EXPECT_FALSE(BulletGlobals::owned());
    EXPECT_TRUE(BulletGlobalSettings::Current() == before) << "model " << model_index;
  }
}

TEST_F(BulletGlobalsTest, ASecondConcurrentOwnerIsRefused) {
  BulletPassModel first;
  const BulletGlobalSettings held = BulletGlobalSettings::Current();
  try {
    BulletPassModel second;
    FAIL() << "a second pass model took Bullet's globals";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("already owned by another particle stage"),
              std::string::npos)
        << e.what();
  }
  // From another thread too, and the refused attempt changed nothing.
  bool refused = false;
  std::thread other([&refused] {
    try {
      const BulletGlobals g(Foreign());
    } catch (const std::logic_error&) {
      refused = true;
    }
  });
  other.join();
  EXPECT_TRUE(refused);
  EXPECT_TRUE(BulletGlobalSettings::Current() == held);
  EXPECT_TRUE(BulletGlobals::owned());
}

TEST_F(BulletGlobalsTest, RestoresOnDestructionAndAllowsTheNextOwner) {
  InstallForeign();
  const BulletGlobalSettings before = BulletGlobalSettings::Current();
  BulletGlobalSettings mine = before;
  mine.contact_breaking_threshold = 7.0f;
  {
    const BulletGlobals g(mine);
    EXPECT_TRUE(BulletGlobalSettings::Current() == mine);
  }
  EXPECT_TRUE(BulletGlobalSettings::Current() == before);
  const BulletGlobals next(mine);  // free again
  EXPECT_TRUE(BulletGlobals::owned());
}

}  // namespace
}  // namespace sampleline::dem
