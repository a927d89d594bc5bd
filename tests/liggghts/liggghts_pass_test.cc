#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "dem/liggghts/liggghts_pass_model.h"
#include "dem/liggghts/pass_script.h"
#include "tests/dem/pass_fixtures.h"
#include "tests/liggghts/test_dir.h"

namespace sampleline::dem::liggghts {
namespace {

std::filesystem::path FreshDir(const std::string& name) {
  return testing::FreshTestDir("test_" + name);
}

double Sum(const plant::PerClass& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

LiggghtsConfig TestConfig(const std::string& name) {
  LiggghtsConfig c;
  c.work_dir = FreshDir(name).string();
  c.keep_files = true;
  // A safety stop, not a timing check: a pass takes seconds on a free core, minutes on a
  // machine loaded many times over.
  c.max_wall_s = 900.0;
  return c;
}

// A stand-in for LIGGGHTS (a shell script of `body`) in c's folder, and the error message of
// the vezin pass it runs (it must fail).
std::string ErrorOfFakeEngine(LiggghtsConfig c, const std::string& body) {
  const auto fake = std::filesystem::path(c.work_dir) / "fake_liggghts.sh";
  {
    std::ofstream f(fake);
    f << "#!/bin/sh\n" << body;
  }
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  c.liggghts_program = fake.string();
  LiggghtsPassModel model(c);
  try {
    model.Pass(testing::MakePass({}));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return {};
}

// A vezin pass at 45 cm/s across a 40 mm stream with a 60 mm aperture (pass_fixtures.h):
// about 550 particles, mostly 2.5 mm fines.
TEST(LiggghtsPassTest, ConservesParticlesAndTakesTheApertureShare) {
  LiggghtsPassModel model(TestConfig("pass"));
  const plant::CutterPassRequest request = testing::MakePass({});
  const plant::CutterPassResult r = model.Pass(request);
  EXPECT_EQ(r.model, "liggghts");
  const LiggghtsPassCost& cost = model.last_cost();
  EXPECT_GT(cost.particles, 300);
  EXPECT_GT(cost.particle_steps, cost.particles);
  // Mass: everything fed is in the sample, the reject, on the lips or in flight (the
  // model throws otherwise; here the totals, as the plant's balance sees them).
  const double fed = Sum(r.fed_kg);
  const double out = Sum(r.sample_kg) + Sum(r.reject_kg) + Sum(r.resting_kg) + Sum(r.in_flight_kg);
  EXPECT_NEAR(out, fed, 1e-12);
  // An ideal cutter crossing the stream at constant speed takes the aperture's share of
  // what falls during the window: A / (A + W) = 60 / (60 + 40) = 0.6. Bounces off the knife
  // edges and material held on the blade tops move it by some per cent, not tens.
  // The fines (about 500 particles) show it; the total mass, dominated by a few coarse
  // particles, is too noisy for one pass. Binomial spread of 500 around 0.6: 0.022.
  const double share = r.sample_kg[0] / r.fed_kg[0];
  EXPECT_NEAR(share, 0.6, 0.1) << "fines: sample " << r.sample_kg[0] << " kg of " << r.fed_kg[0]
                               << " kg";
  // What is left at the end (pass_leftovers.h): the resting ones are those the model keeps.
  std::size_t rests = 0;
  for (const LeftParticle& p : cost.left) rests += p.resting ? 1 : 0;
  EXPECT_EQ(rests, model.resting(plant::CutterKind::kVezinRotary).size());
  // Its log and files are kept on request, beside each other.
  EXPECT_TRUE(std::filesystem::exists(cost.dir / "liggghts.log"));
  EXPECT_TRUE(std::filesystem::exists(cost.dir / "lip0.stl"));
  // The cycle's end (pass_ledger.h) drains what flies and carries the rest: what the model
  // held after the pass, to round-off (1e-15 kg: sums of grams).
  const plant::CycleEndResult end =
      model.EndCycle(plant::CutterKind::kVezinRotary, r.fed_kg.size());
  EXPECT_NEAR(Sum(end.reject_kg) + Sum(end.carried_kg), Sum(r.resting_kg) + Sum(r.in_flight_kg),
              1e-15);
  EXPECT_EQ(Sum(end.sample_kg), 0.0);
}

TEST(LiggghtsPassTest, AFailingEngineIsAnErrorNamingThePassAndItsLog) {
  // Fails the way LIGGGHTS does: an ERROR line, then exit 1.
  const std::string what = ErrorOfFakeEngine(
      TestConfig("fail"), "echo 'ERROR: Illegal something (./src/input.cpp:1)'\nexit 1\n");
  EXPECT_NE(what.find("vezin cycle 1 pass 1"), std::string::npos) << what;
  EXPECT_NE(what.find("exit code 1"), std::string::npos) << what;
  EXPECT_NE(what.find("ERROR: Illegal something"), std::string::npos) << what;
  EXPECT_NE(what.find("liggghts.log"), std::string::npos) << what;
}

}  // namespace
}  // namespace sampleline::dem::liggghts

namespace sampleline::dem::liggghts {
namespace {

// The end of the script is known from the marker file LIGGGHTS' rank 0 writes itself
// (pass_script.h), not from the log: on several ranks the log is mpirun's forwarding of the
// ranks' output, which may miss its last lines. An engine that exits 0 with the marker in
// its output but no marker file has not finished the script.
TEST(LiggghtsPassTest, TheEndOfTheScriptIsItsMarkerFile) {
  const std::string what = ErrorOfFakeEngine(TestConfig("no_end_file"),
                                             "echo " + std::string(kEndMarker) + "\nexit 0\n");
  EXPECT_NE(what.find("stopped before the end of its script (no pass.end)"), std::string::npos)
      << what;
  EXPECT_NE(what.find("liggghts.log"), std::string::npos) << what;
}

// The same pass on two MPI ranks (mpirun, started by the launcher with the variables Open
// MPI wants as root): a domain split in two must still conserve every particle and take the
// aperture's share (a decomposition changes round-off, so not the same bits).
TEST(LiggghtsPassTest, RunsOnTwoRanks) {
  LiggghtsConfig c = TestConfig("ranks");
  c.ranks = 2;
  c.dem.settle_max_s = 0.05;  // the split is what is tested, not the settling
  // Every `run` command costs two ranks many collective calls; on a loaded machine with more
  // ranks than free cores each waits for the other's time slice (measured: ~2 s per `run`
  // at a load average of 10). Fewer, longer slices (the entry stays exact, liggghts_config.h).
  c.slice_s = 5e-3;
  c.max_wall_s = 600.0;
  LiggghtsPassModel model(c);
  // A thinner stream (about 130 particles): two ranks on a loaded 2-core machine wait on
  // each other at every step.
  testing::PassSpec spec;
  spec.flow_kg_per_s = 0.05;
  const plant::CutterPassResult r = model.Pass(testing::MakePass(spec));
  const double fed = Sum(r.fed_kg);
  EXPECT_NEAR(Sum(r.sample_kg) + Sum(r.reject_kg) + Sum(r.resting_kg) + Sum(r.in_flight_kg), fed,
              1e-12);
  // A / (A + W) of the fines, as on one rank; fewer particles, a wider margin (binomial
  // spread of 120 particles around 0.6: 0.045).
  EXPECT_NEAR(r.sample_kg[0] / r.fed_kg[0], 0.6, 0.15);
  // LIGGGHTS says how it split the domain: two ranks, not one.
  std::ifstream log(model.last_cost().dir / "liggghts.log");
  std::stringstream buffer;
  buffer << log.rdbuf();
  const std::string text = buffer.str();
  EXPECT_NE(text.find("MPI processor grid"), std::string::npos);
  EXPECT_EQ(text.find("1 by 1 by 1 MPI processor grid"), std::string::npos);
}

}  // namespace
}  // namespace sampleline::dem::liggghts
