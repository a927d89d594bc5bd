#include "dem/head_pulley_discharge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "dem/contact_law.h"
#include "dem/stream_generator.h"
#include "tests/dem/pass_fixtures.h"

namespace sampleline::dem {
namespace {

constexpr double kG = kGravityMPerS2;

HeadPulleyDischarge Make(double speed, double radius, double drop = 0.3) {
  DischargeConfig c;
  c.belt_speed_m_per_s = speed;
  c.pulley_radius_m = radius;
  return HeadPulleyDischarge(c, plant::MaterialConfig{}, drop);
}

TEST(HeadPulleyDischargeTest, ParticlesLeaveWhereTheNormalForceVanishes) {
  // N = m (g cos theta - omega^2 rho): zero at cos theta = omega^2 rho / g.
  for (double v : {0.10, 0.5, 0.8, 0.99}) {
    const auto d = Make(v, 0.1);
    for (double zeta : {0.0, 0.005, 0.02}) {
      const double omega = v / 0.1;
      const double th = d.ReleaseAngle(zeta);
      if (omega * omega * (0.1 + zeta) < kG) {
        EXPECT_NEAR(kG * std::cos(th), omega * omega * (0.1 + zeta), 1e-12) << v << " " << zeta;
      } else {
        EXPECT_EQ(th, 0.0) << v << " " << zeta;  // 0.99 m/s at 5 and 20 mm: 1.05 g, 1.19 g
      }
    }
  }
  // The plant's belt 2 (0.1 m/s, assumed 0.1 m pulley): v^2 / (g R) = 0.0102, so the bed
  // wraps the pulley to 89.4 deg, nearly its front, before it leaves.
  EXPECT_NEAR(Make(0.10, 0.1).ReleaseAngle(0.0) * 180.0 / std::numbers::pi,
              std::acos(0.01 / (kG * 0.1)) * 180.0 / std::numbers::pi, 1e-12);
  // v^2 >= g R (1.5 m/s on 0.1 m: 2.29 g R): centripetal demand above gravity at the top.
  EXPECT_EQ(Make(1.5, 0.1).ReleaseAngle(0.0), 0.0);
}

TEST(HeadPulleyDischargeTest, FlightIsTheParabolaFromTheReleasePoint) {
  // Leaving at the top (theta = 0) horizontally at omega rho from height rho above the
  // axis: it falls rho + H in t = sqrt(2 (rho + H) / g) and travels omega rho t.
  const auto fast = Make(1.5, 0.1, 0.3);
  const double rho = 0.1 + 0.01;
  const DischargePoint p = fast.Trajectory(0.01, 0.02);
  const double t = std::sqrt(2.0 * (rho + 0.3) / kG);
  EXPECT_NEAR(p.flight_s, t, 1e-12);
  EXPECT_NEAR(p.x_m, 1.5 / 0.1 * rho * t, 1e-12);
  EXPECT_NEAR(p.vz_m_per_s, -kG * t, 1e-12);
  EXPECT_EQ(p.y_m, 0.02);  // nothing acts across the belt
  // Any release angle: the horizontal speed is kept and the energy is conserved,
  // |v|^2 = (omega rho)^2 + 2 g (rho cos theta + H).
  for (double v : {0.1, 0.6, 0.9}) {
    const auto d = Make(v, 0.1, 0.3);
    const DischargePoint q = d.Trajectory(0.005, 0.0);
    const double r = 0.105;
    const double speed = v / 0.1 * r;
    EXPECT_NEAR(q.vx_m_per_s, speed * std::cos(q.release_angle_rad), 1e-12);
    EXPECT_NEAR(q.vx_m_per_s * q.vx_m_per_s + q.vz_m_per_s * q.vz_m_per_s,
                speed * speed + 2.0 * kG * (r * std::cos(q.release_angle_rad) + 0.3), 1e-12);
    // At the knife plane: x = rho sin theta + vx t.
    EXPECT_NEAR(q.x_m, r * std::sin(q.release_angle_rad) + q.vx_m_per_s * q.flight_s, 1e-12);
  }
}

TEST(HeadPulleyDischargeTest, WhatIsOnTopLeavesFirstAndFliesFarther) {
  // A larger radius from the axis needs more centripetal force: it leaves at a smaller
  // angle, faster, and lands farther out.
  for (double v : {0.3, 0.8, 1.5}) {
    const auto d = Make(v, 0.1);
    EXPECT_LE(d.ReleaseAngle(0.02), d.ReleaseAngle(0.0)) << v;
    EXPECT_GT(d.Trajectory(0.02, 0.0).x_m, d.Trajectory(0.0, 0.0).x_m) << v;
  }
}

TEST(HeadPulleyDischargeTest, SlowBeltLimitIsFreeFallFromThePulleysFront) {
  // v -> 0: the bed wraps to 90 deg, leaves at the pulley's front (x = rho, z = 0) with no
  // speed and falls H: vz -> -sqrt(2 g H).
  const auto d = Make(1e-4, 0.1, 0.3);
  const DischargePoint p = d.Trajectory(0.01, 0.0);
  EXPECT_NEAR(p.release_angle_rad, 0.5 * std::numbers::pi, 1e-6);
  EXPECT_NEAR(p.x_m, 0.11, 1e-6);
  EXPECT_NEAR(p.vz_m_per_s, -std::sqrt(2.0 * kG * 0.3), 1e-6);
}

TEST(HeadPulleyDischargeTest, BedSectionHoldsTheFlow) {
  const plant::MaterialConfig m;
  const auto d = Make(0.10, 0.1);
  const double tan_phi = std::tan(m.repose_angle_rad);
  // 0.21 kg/s at 0.1 m/s and 1700 kg/m3: A = 1.235e-3 m2, a triangle at 29 deg of
  // half-width sqrt(A / tan 29) = 47.2 mm and peak 26.2 mm (inside the 0.3 m belt).
  const BedSection b = d.Bed(0.21);
  EXPECT_NEAR(b.area_m2, 0.21 / (1700.0 * 0.10), 1e-15);
  EXPECT_NEAR(b.half_width_m, std::sqrt(b.area_m2 / tan_phi), 1e-15);
  EXPECT_NEAR(b.peak_height_m, b.half_width_m * tan_phi, 1e-15);
  EXPECT_EQ(b.edge_height_m, 0.0);
  EXPECT_NEAR(b.CentroidHeight(), b.peak_height_m / 3.0, 1e-15);
  // A flow that would be wider than the belt fills it as a trapezoid of the same area.
  const BedSection full = d.Bed(20.0);
  EXPECT_EQ(full.half_width_m, 0.15);
  EXPECT_GT(full.edge_height_m, 0.0);
  double integral = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    integral += full.HeightAt(-0.15 + (i + 0.5) * 0.3 / n) * 0.3 / n;
  }
  EXPECT_NEAR(integral, full.area_m2, 1e-9 * full.area_m2);
}

TEST(HeadPulleyDischargeTest, FootprintIsSymmetricAcrossTheBeltAndInsideTheBed) {
  const auto d = Make(0.10, 0.1);
  const BedSection b = d.Bed(0.21);
  std::mt19937_64 rng(3);
  const int n = 20000;
  int left = 0;
  double x_min = 1e9;
  double x_max = -1e9;
  for (int i = 0; i < n; ++i) {
    const DischargePoint p = d.Draw(0.21, 0.00125, rng);
    EXPECT_LE(std::fabs(p.y_m), b.half_width_m);
    left += p.y_m < 0.0 ? 1 : 0;
    x_min = std::min(x_min, p.x_m);
    x_max = std::max(x_max, p.x_m);
  }
  // Binomial(20000, 1/2): sd 70.7; 4 sd.
  EXPECT_NEAR(left, n / 2, 283);
  // Along the belt the footprint is the bed's thickness thrown off the pulley's front: from
  // the lowest centre (a radius up) to the highest (a radius under the peak).
  EXPECT_GE(x_min, d.Trajectory(0.00125, 0.0).x_m - 1e-12);
  EXPECT_LE(x_max, d.Trajectory(b.peak_height_m - 0.00125, 0.0).x_m + 1e-12);
  EXPECT_GT(x_max - x_min, 0.8 * (b.peak_height_m - 0.0025));
}

TEST(HeadPulleyDischargeTest, StreamGeneratorThrowsTheVezinStreamOffThePulley) {
  testing::PassSpec spec;
  const plant::CutterPassRequest r = testing::MakePass(spec);
  StreamOptions o;
  o.model = StreamModel::kHeadPulley;
  kernel::RandomEngine rng(11);
  const GeneratedStream g = GenerateStream(r, 0.0, {}, 0, rng, o);
  const HeadPulleyDischarge d(o.discharge, r.material, r.stream.drop_height_m);
  const BedSection b = d.Bed(spec.flow_kg_per_s);
  const std::vector<double> m = plant::ClassParticleMasses(r.material);
  for (std::size_t j = 0; j < m.size(); ++j) {
    // Still whole particles of their own mass plus the remainder (issue 12 item 2).
    EXPECT_NEAR(static_cast<double>(g.count[j]) * m[j] + g.remainder_kg[j], g.fed_kg[j], 1e-15);
  }
  double s_min = 1e9;
  double s_max = -1e9;
  double q_max = 0.0;
  for (const auto& p : g.particles) {
    const double r_p = 0.5 * r.material.classes[static_cast<std::size_t>(p.class_index)].diameter_m;
    // Inside the feed chute's outlet (the plant's 40 x 40 mm footprint), a radius off its
    // walls: the 94 mm wide bed is funnelled across the path into its 40 mm.
    EXPECT_LE(std::fabs(p.q_m), 0.5 * r.stream.depth_m - r_p + 1e-12);
    EXPECT_LE(std::fabs(p.s_m - 0.5 * r.stream.width_m), 0.5 * r.stream.width_m - r_p + 1e-12);
    s_min = std::min(s_min, p.s_m);
    s_max = std::max(s_max, p.s_m);
    q_max = std::max(q_max, std::fabs(p.q_m));
    // Energy: the fall from the release point (at most rho above the axis) plus H.
    EXPECT_LT(p.v_z_m_per_s, -std::sqrt(2.0 * kG * r.stream.drop_height_m) + 1e-9);
    // StateAbove goes back along the same parabola.
    const InjectionState in = StateAbove(p, 0.035);
    EXPECT_NEAR(in.z_m, 0.035, 1e-12);
    EXPECT_NEAR(in.v_z_m_per_s * in.v_z_m_per_s, p.v_z_m_per_s * p.v_z_m_per_s - 2.0 * kG * 0.035,
                1e-9);
  }
  EXPECT_GT(q_max, 0.15 * r.stream.depth_m);
  // Along the path: the bed's thickness (26 mm peak less a fine's diameter) thrown off the
  // pulley's front; the belt at 0.1 m/s adds under 1 mm of throw, so the stream is a curtain
  // narrower than the outlet's 40 mm.
  EXPECT_LT(s_max - s_min, b.peak_height_m + 1e-3);
  EXPECT_GT(s_max - s_min, 0.5 * b.peak_height_m);
}

}  // namespace
}  // namespace sampleline::dem
