// The virtual lab's single-particle incline test (dem/lab/incline.h) against its closed
// forms (dem/rest_angle.h).

#include "dem/lab/incline.h"

#include <gtest/gtest.h>

#include <numbers>

namespace sampleline::dem {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The study's parameters on the sampler's steel: sliding governs (mu 0.5 < mu_r 0.69),
// sin a = 0.5 (cos a + 0.58), a = 41.6 deg (physics.md).
TEST(InclineTest, StudysClosedFormOnSteelIs41Point6Degrees) {
  EXPECT_NEAR(StudyRestAngleRad(DemMaterial{}, SurfaceKind::kSampler) / kDeg, 41.6, 0.05);
}

// The impulse law at the study's values (every scale 1) rests the sphere where the closed form
// says, and at the shipped rolling arm (0.14) where that arm lets it roll (8.7 deg,
// docs/dem.md). Tolerance: the bisection's bracket (0.25 deg) plus the 0.16 deg a sphere just
// above the critical tilt needs to reach the moving speed in the hold (incline.h).
TEST(InclineTest, ImpulseLawRestsWhereItsMappedClosedFormSays) {
  DemConfig study;
  study.knobs.rolling_scale = 1.0;
  study.knobs.friction_scale = 1.0;
  study.time_step_s = 4e-4;  // the lab's step (calibration.h)
  const InclineTestResult at_study = RunInclineTest(study);
  EXPECT_NEAR(at_study.mapped_rad, at_study.study_rad, 1e-12);
  EXPECT_NEAR(at_study.rest_angle_rad / kDeg, at_study.mapped_rad / kDeg, 0.5);
  DemConfig shipped;
  shipped.time_step_s = 4e-4;
  const InclineTestResult at_shipped = RunInclineTest(shipped);
  EXPECT_NEAR(at_shipped.mapped_rad / kDeg, 8.7, 0.1);
  EXPECT_NEAR(at_shipped.rest_angle_rad / kDeg, at_shipped.mapped_rad / kDeg, 0.5);
}

}  // namespace
}  // namespace sampleline::dem
