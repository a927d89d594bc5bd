// The virtual lab's single-particle tests in Bullet (issue 31 item 2): the incline test
// (dem/lab/incline.h) on each of the study's material pairs against its closed forms
// (dem/rest_angle.h), in both contact laws, at the study's values and at the shipped knobs;
// and the drop test on steel (dem/lab/calibration.h) in the soft law at its shipped dashpot
// scale (the impulse law's drop test is CalibrationTest.DropTestGivesTheStudysRestitution).

#include "dem/lab/incline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "dem/lab/calibration.h"
#include "plant_models/config.h"

namespace sampleline::dem {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string Name(SurfaceKind s) {
  switch (s) {
    case SurfaceKind::kSampler:
      return "steel";
    case SurfaceKind::kBelt:
      return "belt";
    case SurfaceKind::kParticle:
      return "particle bed";
  }
  return "?";
}

constexpr SurfaceKind kPairs[] = {SurfaceKind::kSampler, SurfaceKind::kBelt,
                                  SurfaceKind::kParticle};

// The study's values: every scale knob 1 (the restitution's too; the soft law's dashpot
// keeps its calibrated scale, which sizes the dashpot for the study's e, docs/dem.md).
DemConfig AtTheStudysValues(ContactLawKind law) {
  DemConfig c;
  c.contact_law = law;
  c.knobs.rolling_scale = 1.0;
  c.knobs.friction_scale = 1.0;
  c.knobs.adhesion_scale = 1.0;
  c.knobs.soft_rolling_scale = 1.0;
  c.knobs.soft_friction_scale = 1.0;
  return c;
}

DemConfig AtTheShippedKnobs(ContactLawKind law) {
  DemConfig c;
  c.contact_law = law;
  return c;
}

// The study's closed forms (physics.md's parameters, rest_angle.h: a = atan c +
// asin(c f / sqrt(1 + c^2)), f = 0.58, the smaller of sliding and rolling):
// - steel: sliding, mu 0.5: 41.6 deg (physics.md's own figure; rolling, 0.69, 53.8);
// - belt: rolling, 0.69: 53.8 deg, just under sliding's mu 0.7: 54.4 deg;
// - particle bed (a sphere on one of its size): rolling, mu_r R* / R = 0.69 / 2 = 0.345:
//   29.9 deg (sliding, mu 0.9: 64.8 deg).
TEST(InclineTest, StudysClosedFormsOnEachPair) {
  const DemMaterial m;
  EXPECT_NEAR(StudyRestAngleRad(m, SurfaceKind::kSampler) / kDeg, 41.6, 0.05);
  EXPECT_NEAR(StudyRestAngleRad(m, SurfaceKind::kBelt) / kDeg, 53.84, 0.05);
  EXPECT_NEAR(StudyRestAngleRad(m, SurfaceKind::kParticle) / kDeg, 29.94, 0.05);
}

// Each law, on each pair, at the study's values (the mapped closed form is then the study's)
// and at the shipped knobs (rolling arm 0.14 x mu_r R*: 8.7 deg on a plate, 4.4 deg on the
// sphere, docs/dem.md), rests the sphere where its mapped closed form says. Tolerance: the
// bisection's bracket (0.25 deg) plus the 0.16 deg a sphere just above the critical tilt
// needs to reach the moving speed in the hold (incline.h). The impulse law runs at 0.1 ms:
// at the lab's 0.4 ms (kLabTimeStepS) it rests the sphere 0.8 deg above the closed form on
// the belt and 0.9 deg below it on the bed (measured, docs/dem.md), at 0.1 and 0.025 ms within
// the bracket; the soft law runs at its resolving step (SingleParticleTimeStep).
void ExpectRestsWhereTheClosedFormSays(ContactLawKind law) {
  const auto step = [law](const DemConfig& c, const InclineOptions& o) {
    return law == ContactLawKind::kImpulse
               ? 1e-4
               : SingleParticleTimeStep(c, o.diameter_m, o.density_kg_per_m3);
  };
  for (SurfaceKind pair : kPairs) {
    InclineOptions o;
    o.surface = pair;
    DemConfig study = AtTheStudysValues(law);
    study.time_step_s = step(study, o);
    const InclineTestResult at_study = RunInclineTest(study, o);
    EXPECT_NEAR(at_study.mapped_rad, at_study.study_rad, 1e-12) << Name(pair);
    EXPECT_NEAR(at_study.rest_angle_rad / kDeg, at_study.study_rad / kDeg, 0.5) << Name(pair);
    DemConfig shipped = AtTheShippedKnobs(law);
    shipped.time_step_s = step(shipped, o);
    const InclineTestResult at_shipped = RunInclineTest(shipped, o);
    // The shipped rolling arm: c = 0.69 x 0.14 = 0.0966 on a plate (8.7 deg), half that on
    // the sphere (4.4 deg); rolling governs on every pair.
    EXPECT_NEAR(at_shipped.mapped_rad / kDeg, pair == SurfaceKind::kParticle ? 4.37 : 8.71, 0.05)
        << Name(pair);
    EXPECT_NEAR(at_shipped.rest_angle_rad / kDeg, at_shipped.mapped_rad / kDeg, 0.5) << Name(pair);
  }
}

TEST(InclineTest, ImpulseLawRestsWhereItsMappedClosedFormSays) {
  ExpectRestsWhereTheClosedFormSays(ContactLawKind::kImpulse);
}

TEST(InclineTest, SoftLawRestsWhereItsMappedClosedFormSays) {
  ExpectRestsWhereTheClosedFormSays(ContactLawKind::kHertzMindlin);
}

// The soft law's dashpot at its shipped scale (0.574, bisected on the 10 mm drop test at the
// lab's step for the plant's classes, 9.9 us, docs/calibration.md) rebounds a sphere dropped
// 50 mm onto steel at the study's 0.30: to the bisection's 0.002 at 10 mm; the 2.5 mm fines
// see other contact times per step, within 0.03 (the spread docs/calibration.md measured over
// the classes). At the 10 mm sphere's own resolving step (1/20 of its contact time, 4x
// longer) it rebounds at 0.28: the scale holds at the step it was bisected at. The impact
// speed is free fall's sqrt(2 g h) = 0.990 m/s to a step of gravity.
TEST(InclineTest, SoftLawDropOnSteelReboundsAtTheStudysRestitution) {
  for (double d : {0.0025, 0.010}) {
    DemConfig c = AtTheShippedKnobs(ContactLawKind::kHertzMindlin);
    c.time_step_s = LabTimeStep(c, plant::MaterialConfig{});
    const DropTestResult r = RunDropTest(c, d, 2830.0, 0.05);
    EXPECT_NEAR(r.impact_speed_m_per_s, std::sqrt(2 * 9.81 * 0.05), 0.01) << d;
    EXPECT_NEAR(r.restitution, 0.30, d == 0.010 ? 0.002 : 0.03) << d;
  }
}

}  // namespace
}  // namespace sampleline::dem
