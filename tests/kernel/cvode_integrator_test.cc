#include "kernel/cvode_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/kernel/test_systems.h"

namespace sampleline::kernel {
namespace {

/// x' = -k x: x(t) = x0 exp(-k t). Stiff-capable BDF with a dense solver.
class Decay final : public ContinuousSystem {
 public:
  explicit Decay(double k, bool fail_after = false) : k_(k), fail_(fail_after) {}
  std::string name() const override { return "decay"; }
  int state_size() const override { return 1; }
  IntegratorSettings settings() const override {
    IntegratorSettings s;
    s.relative_tolerance = 1e-10;
    s.absolute_tolerance = 1e-14;
    return s;
  }
  void Derivatives(double t, std::span<const double> x, std::span<double> dx) const override {
    if (fail_ && t > 0.5) throw std::runtime_error("model failed on purpose");
    dx[0] = -k_ * x[0];
  }

 private:
  double k_;
  bool fail_;
};

TEST(CvodeIntegrator, MatchesExponentialDecay) {
  Decay decay(3.0);
  const double x0[] = {2.0};
  CvodeIntegrator integrator(decay, 0.0, x0);
  const AdvanceResult r = integrator.Advance(1.0);
  EXPECT_FALSE(r.root_found);
  EXPECT_EQ(r.t_s, 1.0);  // stop time is hit exactly
  // Analytic: 2 exp(-3); relative tolerance 1e-10 per step, a few steps' worth of error.
  EXPECT_NEAR(integrator.state()[0], 2.0 * std::exp(-3.0), 1e-8);
}

TEST(CvodeIntegrator, ExceptionInRightHandSideReachesTheCaller) {
  // The exception must not unwind through CVODE; it is rethrown from Advance.
  Decay decay(1.0, /*fail_after=*/true);
  const double x0[] = {1.0};
  CvodeIntegrator integrator(decay, 0.0, x0);
  EXPECT_THROW(
      {
        try {
          integrator.Advance(1.0);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "model failed on purpose");
          throw;
        }
      },
      std::runtime_error);
}

TEST(CvodeIntegrator, StopsAtRootsInOrder) {
  testing::Mover mover("m", 2.0, 1.0, 3.0);  // crossings at t = 0.5 and 1.5
  const double x0[] = {0.0};
  CvodeIntegrator integrator(mover, 0.0, x0);
  AdvanceResult r = integrator.Advance(10.0);
  ASSERT_TRUE(r.root_found);
  EXPECT_EQ(r.roots, std::vector<int>{0});
  EXPECT_NEAR(r.t_s, 0.5, 1e-12);
  r = integrator.Advance(10.0);
  ASSERT_TRUE(r.root_found);
  EXPECT_EQ(r.roots, std::vector<int>{1});
  EXPECT_NEAR(r.t_s, 1.5, 1e-12);
  r = integrator.Advance(10.0);
  EXPECT_FALSE(r.root_found);
  EXPECT_NEAR(integrator.state()[0], 20.0, 1e-10);  // x = v t
}

TEST(CvodeIntegrator, RejectsMismatchedInitialState) {
  Decay decay(1.0);
  const double x0[] = {1.0, 2.0};
  EXPECT_THROW(CvodeIntegrator(decay, 0.0, x0), std::invalid_argument);
}

TEST(CvodeIntegrator, ResetRestartsFromAJump) {
  Decay decay(1.0);
  const double x0[] = {1.0};
  CvodeIntegrator integrator(decay, 0.0, x0);
  integrator.Advance(1.0);
  const double jump[] = {5.0};
  integrator.Reset(1.0, jump);
  integrator.Advance(2.0);
  EXPECT_NEAR(integrator.state()[0], 5.0 * std::exp(-1.0), 1e-8);  // restarted from 5 at t=1
}

}  // namespace
}  // namespace sampleline::kernel

namespace sampleline::kernel {
namespace {

TEST(CvodeIntegrator, StopTimeJustAfterARootIsAccepted) {
  // After a root return CVODE's own step has gone past the root; a stop time between
  // the root and that step's end (an event scheduled just after the crossing) must still
  // work. Mover crossing at t = 0.5 s; then stop 1 us later, then further.
  testing::Mover mover("m", 2.0, 1.0, 3.0);
  const double x0[] = {0.0};
  CvodeIntegrator integrator(mover, 0.0, x0);
  AdvanceResult r = integrator.Advance(10.0);
  ASSERT_TRUE(r.root_found);
  r = integrator.Advance(0.5 + 1e-6);
  EXPECT_FALSE(r.root_found);
  EXPECT_NEAR(integrator.state()[0], 1.0 + 2e-6, 1e-10);  // x = v t
  r = integrator.Advance(10.0);
  ASSERT_TRUE(r.root_found);
  EXPECT_NEAR(r.t_s, 1.5, 1e-12);
}

}  // namespace
}  // namespace sampleline::kernel
