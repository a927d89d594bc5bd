// The single-particle tests in LIGGGHTS (issue 31 item 2; docs/dem.md, "LIGGGHTS: the
// contact model"): a lone sphere on an incline of each of the study's pairs (the sampler's
// steel, the belt, a particle bed stood for by a fixed sphere of its own size), against the
// study's closed forms (rest_angle.h, dem/lab/incline.h StudyRestAngleRad): 41.6 deg on
// steel (sliding: 0.5 (cos a + 0.58) = sin a), 53.8 deg on the belt (rolling, mu_r 0.69) and
// 29.9 deg on the bed (rolling, mu_r R* / R = 0.345), with the study's values and no knobs.
// They chose the contact options (contact_mapping.h): the cohesion model, its
// tangential_reduce, the rolling model.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "dem/contact_law.h"
#include "dem/lab/incline.h"
#include "dem/liggghts/contact_mapping.h"
#include "dem/rest_angle.h"
#include "tests/liggghts/plate_script.h"

namespace sampleline::dem::liggghts {
namespace {

using testing::Support;

constexpr double kDiameter = 0.0025, kDensity = 2830.0;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string Name(CohesionModel c) {
  switch (c) {
    case CohesionModel::kSjkr:
      return "sjkr";
    case CohesionModel::kSjkr2:
      return "sjkr2";
    case CohesionModel::kEasoCapillary:
      return "easo";
  }
  return "?";
}

std::string Name(RollingModel r) {
  switch (r) {
    case RollingModel::kCdt:
      return "cdt";
    case RollingModel::kEpsd:
      return "epsd";
    case RollingModel::kEpsd2:
      return "epsd2";
    case RollingModel::kEpsd3:
      return "epsd3";
  }
  return "?";
}

struct Pair {
  const char* name;
  SurfaceKind wall;  // the plate's surface (kSampler for the bed: its plate is not touched)
  Support support;
  SurfaceKind study;  // StudyRestAngleRad's pair
};
constexpr Pair kPairs[] = {
    {"steel", SurfaceKind::kSampler, Support::kPlate, SurfaceKind::kSampler},
    {"belt", SurfaceKind::kBelt, Support::kPlate, SurfaceKind::kBelt},
    {"bed", SurfaceKind::kSampler, Support::kSphere, SurfaceKind::kParticle},
};

// The figures of docs/dem.md's table of options: every candidate on every pair, for the
// fines (2.5 mm) alone and for the 10 mm class in a table that also holds the fines (Easo's
// one surface tension is set by the smallest class). Run by hand (about 10 min of CPU):
//   liggghts_test --gtest_also_run_disabled_tests --gtest_filter='*MeasureEveryOption*'
struct Candidate {
  CohesionOptions particles;
  CohesionOptions walls;
  RollingModel rolling;
};

std::string Name(const Candidate& c) {
  const auto one = [](const CohesionOptions& o) {
    return Name(o.model) + (o.tangential_reduce ? " reduce on" : " reduce off");
  };
  return "pairs " + one(c.particles) + ", walls " + one(c.walls) + ", " + Name(c.rolling);
}

// Every candidate on every pair, for the fines (2.5 mm) alone and for the 10 mm class in a
// table that also holds the fines (Easo's one surface tension is set by the smallest class),
// and the drop test of each on steel (50 mm, both sizes).
void Measure(const std::vector<Candidate>& candidates) {
  const DemMaterial m;
  for (const auto& c : candidates) {
    ContactOptions o;
    o.particles = c.particles;
    o.walls = c.walls;
    o.rolling = c.rolling;
    for (const std::vector<double>& classes :
         {std::vector<double>{kDiameter}, std::vector<double>{kDiameter, 0.010}}) {
      const int cls = static_cast<int>(classes.size()) - 1;
      for (const Pair& p : kPairs) {
        const PairTable t = MakePairTable(m, classes, kDensity, o, p.wall);
        try {
          const testing::RestAngle r =
              testing::BisectRestAngle(t, classes, cls, kDensity, p.support, "measure");
          std::printf("MEASURED %s | %s d %.1f mm: rest %.2f moves %.2f study %.2f\n",
                      Name(c).c_str(), p.name, 1e3 * classes.back(), r.rest_rad / kDeg,
                      r.moves_at_rad / kDeg, StudyRestAngleRad(m, p.study) / kDeg);
        } catch (const std::exception& e) {
          std::printf("MEASURED %s | %s d %.1f mm: FAILED %s\n", Name(c).c_str(), p.name,
                      1e3 * classes.back(), e.what());
        }
        std::fflush(stdout);
      }
      const PairTable t = MakePairTable(m, classes, kDensity, o);
      try {
        const testing::DropResult drop =
            testing::DropSphere(t, classes, cls, kDensity, 0.05, "measure");
        std::printf("MEASURED %s | drop d %.1f mm: impact %.4f rebound %.4f e %.4f\n",
                    Name(c).c_str(), 1e3 * classes.back(), drop.impact_speed_m_per_s,
                    drop.rebound_speed_m_per_s, drop.restitution);
      } catch (const std::exception& e) {
        std::printf("MEASURED %s | drop d %.1f mm: FAILED %s\n", Name(c).c_str(),
                    1e3 * classes.back(), e.what());
      }
      std::fflush(stdout);
    }
  }
}

constexpr CohesionOptions kSjkrOff{CohesionModel::kSjkr, false};
constexpr CohesionOptions kSjkrOn{CohesionModel::kSjkr, true};
constexpr CohesionOptions kSjkr2Off{CohesionModel::kSjkr2, false};
constexpr CohesionOptions kSjkr2On{CohesionModel::kSjkr2, true};
constexpr CohesionOptions kEasoOff{CohesionModel::kEasoCapillary, false};
constexpr CohesionOptions kEasoOn{CohesionModel::kEasoCapillary, true};

// The figures of docs/dem.md's table of options. Run by hand (about 15 min of CPU):
//   liggghts_test --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_Measure*'
TEST(LiggghtsInclineTest, DISABLED_MeasureCohesionOptions) {
  const RollingModel r = RollingModel::kEpsd2;
  Measure({{kSjkrOff, kSjkrOff, r},
           {kSjkrOn, kSjkrOn, r},
           {kSjkr2Off, kSjkr2Off, r},
           {kSjkr2On, kSjkr2On, r},
           {kEasoOff, kEasoOff, r},
           {kEasoOn, kEasoOn, r},
           {kEasoOff, kSjkrOn, r},
           {kEasoOff, kSjkrOff, r}});
}

TEST(LiggghtsInclineTest, DISABLED_MeasureRollingOptions) {
  Measure({{kEasoOff, kSjkrOn, RollingModel::kEpsd},
           {kEasoOff, kSjkrOn, RollingModel::kEpsd3},
           {kEasoOff, kSjkrOn, RollingModel::kCdt}});
}

// The tolerance of a bisected rest angle: the bracket (90 deg / 2^9 = 0.18 deg) plus the
// 0.16 deg a sphere just above the critical tilt needs to be seen moving in the hold
// (plate_script.h), rounded up.
constexpr double kRestTolDeg = 0.5;

// The chosen mapping (contact_mapping.h's defaults) on the particle bed: the fines rest on a
// sphere of their size where the study's closed form says, 29.9 deg (rolling, 0.345, with
// the adhesion 0.58 m g added to the normal force: Easo's constant bridge in contact, which
// the caps see with tangential_reduce off). With SJKR in the caps (off) they stay up to 90
// deg, with SJKR out of them (on) only to the rolling angle without adhesion, 19.0 deg
// (docs/dem.md's table).
TEST(LiggghtsInclineTest, OnTheParticleBedTheFinesRestAtTheStudysRollingAngle) {
  const DemMaterial m;
  const PairTable t = MakePairTable(m, {kDiameter}, kDensity);
  const testing::RestAngle r =
      testing::BisectRestAngle(t, {kDiameter}, 0, kDensity, Support::kSphere, "bed_fines");
  EXPECT_NEAR(r.rest_rad / kDeg, StudyRestAngleRad(m, SurfaceKind::kParticle) / kDeg, kRestTolDeg);
}

// The mapping's limit in a mixture: one surface tension for every pair, set by the fines, and
// a bridge that scales with sqrt(R_i R_j) where the study's adhesion scales with the lighter
// weight (R^3). A 10 mm sphere on one of its size gets the bridge's force, not 0.58 of its
// weight: its boost b = F / m g (0.036: 4 x the fines' force for 64 x their weight), and it
// rests where the closed form with that b says (19.7 deg, against the study's 29.9).
TEST(LiggghtsInclineTest, ACoarseSphereRestsWhereItsBridgeSays) {
  const DemMaterial m;
  const std::vector<double> classes = {kDiameter, 0.010};
  const PairTable t = MakePairTable(m, classes, kDensity);
  const double r = 0.005;
  const double weight = kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r * kGravityMPerS2;
  const double boost =
      EasoBridgeForce(t.surface_tension_n_per_m, r, r, t.liquid_content, 0.0) / weight;
  EXPECT_LT(boost, 0.1 * m.adhesion_fraction);
  const double closed = RestAngleRad(0.5 * m.rolling_friction, boost);  // rolling, R* / R = 1/2
  const testing::RestAngle rest =
      testing::BisectRestAngle(t, classes, 1, kDensity, Support::kSphere, "bed_coarse");
  EXPECT_NEAR(rest.rest_rad / kDeg, closed / kDeg, kRestTolDeg);
  EXPECT_LT(rest.moves_at_rad, StudyRestAngleRad(m, SurfaceKind::kParticle) - 5.0 * kDeg);
}

// On the walls (SJKR, its cohesion out of the caps) a sphere rests at the friction angle the
// caps give without the adhesion (rest_angle.h with b = 0): on steel sliding, atan 0.5 =
// 26.6 deg; on the belt rolling, atan 0.69 = 34.6 deg (sliding's atan 0.7 is 35.0). The
// study's 41.6 and 53.8 deg need the adhesion in the caps, which SJKR cannot give as a
// constant (off: 27/4 of it and more, so the sphere stays up to 90 deg, the next test).
TEST(LiggghtsInclineTest, OnTheWallsItRestsAtTheFrictionAngle) {
  const DemMaterial m;
  for (SurfaceKind wall : {SurfaceKind::kSampler, SurfaceKind::kBelt}) {
    const PairTable t = MakePairTable(m, {kDiameter}, kDensity, ContactOptions{}, wall);
    const double mu = PairFriction(m, SurfaceKind::kParticle, wall);
    const double closed = std::min(RestAngleRad(mu, 0.0), RestAngleRad(m.rolling_friction, 0.0));
    const testing::RestAngle r =
        testing::BisectRestAngle(t, {kDiameter}, 0, kDensity, Support::kPlate,
                                 wall == SurfaceKind::kBelt ? "wall_belt" : "wall_steel");
    EXPECT_NEAR(r.rest_rad / kDeg, closed / kDeg, kRestTolDeg) << static_cast<int>(wall);
    EXPECT_LT(r.moves_at_rad, StudyRestAngleRad(m, wall) - 10.0 * kDeg);
  }
}

// Why the walls' SJKR keeps its cohesion out of the caps (docs/dem_blade_tops.md): in them
// (tangential_reduce off, the mapping before issue 31) a 2.5 mm sphere on the sampler at the
// chute's and blade tops' 70 deg stays, where the study's adhesion lets it slide above 41.6:
// SJKR mapped to the study's pull-off force leaves the contact at rest carrying 27/4 of it and
// more (contact_mapping.h). Held: the Hertz overlap settles within microns; sliding moves it
// centimetres.
TEST(LiggghtsInclineTest, SjkrCohesionInTheCapsHoldsASphereOnTheChutesSlope) {
  const DemMaterial m;
  ContactOptions o;
  o.walls.tangential_reduce = false;
  const PairTable t = MakePairTable(m, {kDiameter}, kDensity, o);
  ASSERT_LT(StudyRestAngleRad(m, SurfaceKind::kSampler), 70.0 * kDeg);
  const testing::SphereEnd e = testing::HoldSphere(t, {kDiameter}, 0, kDensity, Support::kPlate,
                                                   70.0 * kDeg, 0.1, "held_70");
  EXPECT_TRUE(e.in_box);
  EXPECT_LT(e.travel_m, 1e-4);
}

// The drop test on steel (50 mm, both sizes): LIGGGHTS' Hertz dashpot for the study's e,
// which may pull at the end of the contact, rebounds at the study's 0.30 as the contact ends
// (the textbook Hertz-Mindlin result; tests/dem/hertz_mindlin_test.cc integrates it: 0.300)
// when nothing else acts: with the adhesion off, to 0.01 (the step: 1/20 of the 2.5 mm class's
// contact time at 2.4 m/s). The top speed in the contact comes before the dashpot's pull: the
// unilateral value, 0.39-0.40 (0.397 in that test's ODE), what a contact that cannot pull
// (Bullet's) would give. With the study's adhesion the walls' SJKR pulls k A in the contact,
// which grows with the overlap (27/4 of the pull-off force at rest, more in an impact): the
// rebound falls below 0.30 (measured 0.25 for 2.5 mm, 0.20 for 10 mm, docs/dem.md), where the
// study's constant 0.58 m g over a 0.2 ms contact takes 1e-3 m/s of a 0.3 m/s rebound.
TEST(LiggghtsDropTest, TheDashpotRestoresTheStudysRestitutionAndSjkrsPullLowersIt) {
  DemMaterial dry;
  dry.adhesion_fraction = 0.0;
  const std::vector<double> classes = {kDiameter, 0.010};  // both at the fines' step
  for (int c : {0, 1}) {
    const std::string name = c == 0 ? "fines" : "coarse";
    const PairTable t_dry = MakePairTable(dry, classes, kDensity);
    const testing::DropResult r =
        testing::DropSphere(t_dry, classes, c, kDensity, 0.05, "dry_" + name);
    EXPECT_NEAR(r.impact_speed_m_per_s, std::sqrt(2 * kGravityMPerS2 * 0.05), 0.01) << name;
    EXPECT_NEAR(r.restitution, 0.30, 0.01) << name;
    EXPECT_NEAR(r.top_speed_m_per_s / r.impact_speed_m_per_s, 0.397, 0.01) << name;
    const PairTable t = MakePairTable(DemMaterial{}, classes, kDensity);
    const testing::DropResult wet =
        testing::DropSphere(t, classes, c, kDensity, 0.05, "adh_" + name);
    std::printf("drop %s: dry e %.4f (top %.4f), with the adhesion e %.4f\n", name.c_str(),
                r.restitution, r.top_speed_m_per_s / r.impact_speed_m_per_s, wet.restitution);
    EXPECT_LT(wet.restitution, r.restitution - 0.03) << name;
    EXPECT_GT(wet.restitution, 0.1) << name;
  }
}

}  // namespace
}  // namespace sampleline::dem::liggghts
