#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dem/liggghts/liggghts_pass_model.h"
#include "tests/dem/pass_fixtures.h"
#include "tests/liggghts/test_dir.h"

// The LIGGGHTS model's books are the pass ledger's (dem/pass_ledger.h), as the Bullet
// stage's are. Passes over an empty stream never start LIGGGHTS: no engine needed here.

namespace sampleline::dem::liggghts {
namespace {

// Before the ledger this model had no EndCycle of its own (the default returned zeros for
// any class count) and refused a changed class count only as a changed sphere mass.
TEST(LiggghtsLedgerTest, AChangeOfTheClassCountIsRefused) {
  LiggghtsConfig c;
  c.work_dir = testing::FreshTestDir("ledger").string();
  LiggghtsPassModel model(c);
  testing::PassSpec spec;
  spec.flow_kg_per_s = 0.0;  // nothing falls: LIGGGHTS is not run
  const plant::CutterPassResult r = model.Pass(testing::MakePass(spec));
  EXPECT_EQ(r.model, "liggghts");
  const std::size_t n = spec.material.classes.size();
  EXPECT_THROW(model.EndCycle(plant::CutterKind::kVezinRotary, n + 1), std::invalid_argument);
  EXPECT_NO_THROW(model.EndCycle(plant::CutterKind::kVezinRotary, n));
  spec.increment = 1;
  spec.material.classes.pop_back();
  try {
    model.Pass(testing::MakePass(spec));
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    // 5 classes (MaterialConfig's default), then 4.
    EXPECT_NE(std::string(e.what()).find(
                  "liggghts pass (vezin cycle 1 pass 2): the number of size classes changed "
                  "between passes (5, now 4)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sampleline::dem::liggghts
