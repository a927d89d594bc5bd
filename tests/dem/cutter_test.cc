// The cutter as built: the aperture is the narrowest opening the stream meets.

#include "dem/cutter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plant_models/config.h"

namespace sampleline::dem {
namespace {

plant::CutterGeometry Vezin(double aperture_m) {
  plant::CutterGeometry g;
  g.kind = plant::CutterKind::kVezinRotary;
  g.aperture_m = aperture_m;
  g.edge_angle_rad = plant::DegToRad(70.0);
  g.inclination_rad = plant::DegToRad(70.0);  // The study: alpha
  g.blade_height_m = 0.05;
  // config.h: the effective cutting radius r_e = A / (2 sin 18 deg) = 97.08 mm is the plant's
  // 40 mm deep stream's inner edge; its centre is 20 mm further out.
  g.inner_radius_m = 0.06 / (2.0 * std::sin(std::numbers::pi / 10.0));
  g.centre_radius_m = g.inner_radius_m + 0.020;
  g.lip_width_m = 0.008;  // assumed, as VezinConfig::lip_width_m
  return g;
}

// Distance (m) from a point of the plane z = 0 to the line through two lip corners.
double DistanceToEdge(double x, double y, const btVector3& a, const btVector3& b) {
  const double dx = static_cast<double>(b.x() - a.x());
  const double dy = static_cast<double>(b.y() - a.y());
  const double px = x - static_cast<double>(a.x());
  const double py = y - static_cast<double>(a.y());
  return std::fabs(dx * py - dy * px) / std::hypot(dx, dy);
}

TEST(CutterModelTest, RadialEdgesOpenOutwardFromTheNarrowestOpening) {
  // The plant's vezin stream is 40 mm deep: it meets the cutter between r_in = r_e =
  // 97.08 mm and r_out = 137.08 mm. A = 60 mm at r_in: beta = 2 asin(A / (2 r_e)) = 36 deg
  // exactly (r_e is derived so, config.h: the plant's 10 % split).
  const CutterModel c(Vezin(0.060), 0.040);
  const double r_in = Vezin(0.060).inner_radius_m;
  EXPECT_NEAR(c.sector_rad(), 0.1 * 2.0 * std::numbers::pi, 1e-15);
  EXPECT_NEAR(c.OpeningAt(-0.020), 0.060, 1e-15);
  EXPECT_NEAR(c.OpeningAt(0.020), 0.060 * (r_in + 0.040) / r_in, 1e-12);  // 84.7 mm at r_out
  // The knife edges as built: the first two corners of each lip are its knife edge
  // (u = 0, z = 0) at both ends of the slot. A sphere of diameter A centred on the bisector
  // at r_in touches both edges.
  const double half = 0.5 * c.sector_rad();
  const double x = r_in * std::cos(half);
  const double y = -r_in * std::sin(half);
  for (int lip = 0; lip < 2; ++lip) {
    const auto& pts = c.lips()[static_cast<std::size_t>(lip)];
    EXPECT_NEAR(DistanceToEdge(x, y, pts[0], pts[1]), 0.030, 1e-6) << "lip " << lip;
  }
}

TEST(CutterModelTest, ParallelEdgesHaveTheApertureEverywhere) {
  plant::CutterGeometry g = Vezin(0.050);
  g.kind = plant::CutterKind::kPrimaryLinear;
  const CutterModel c(g, 0.17);
  EXPECT_EQ(c.OpeningAt(-0.15), 0.050);
  EXPECT_EQ(c.OpeningAt(0.15), 0.050);
  EXPECT_TRUE(c.InThroat(btVector3(-0.025f, 0.1f, -0.06f)));
  EXPECT_FALSE(c.InThroat(btVector3(-0.051f, 0.0f, -0.06f)));
}

TEST(CutterModelTest, RejectsAnApertureWiderThanTheInnerEdgeAllows) {
  // r_in = 97.08 mm: no sector has a chord-opening of 194.2 mm or more there.
  EXPECT_THROW(CutterModel(Vezin(0.195), 0.040), std::invalid_argument);
}

TEST(CutterModelTest, TheChuteFloorDescendsAtTheInclination) {
  // Linear cutter, lips 2 x 0.17 m long, H = 50 mm. At alpha = 10 deg the floor plate runs
  // the whole slot and drops 0.34 tan(10 deg) = 60.0 mm, more than H: it is cut at one
  // blade height below the lips (exit at -H - H = -100 mm) after 50 / tan(10 deg) = 283.6 mm.
  // At alpha = 5 deg it drops 0.34 tan(5 deg) = 29.7 mm over the whole slot.
  plant::CutterGeometry g = Vezin(0.050);
  g.kind = plant::CutterKind::kPrimaryLinear;
  for (double deg : {5.0, 10.0, 70.0}) {
    g.inclination_rad = plant::DegToRad(deg);
    const CutterModel c(g, 0.17);
    const double drop = std::min(0.05, 0.34 * std::tan(g.inclination_rad));
    EXPECT_NEAR(c.chute_exit_z_m(), -0.05 - drop, 1e-12) << deg;
    // Its top corners: (x, y, z) at the slot's inner end at -H, at its far end -H - drop.
    const auto& pts = c.chute();
    ASSERT_EQ(pts.size(), 8u);
    EXPECT_NEAR(static_cast<double>(pts[0].z()), -0.05, 1e-6);
    EXPECT_NEAR(static_cast<double>(pts[4].z()), -0.05 - drop, 1e-6);
    const double run = static_cast<double>(pts[4].y() - pts[0].y());
    EXPECT_NEAR(drop / run, std::tan(g.inclination_rad), 1e-5) << deg;
  }
  g.inclination_rad = 0.0;
  EXPECT_THROW(CutterModel(g, 0.17), std::invalid_argument);
}

TEST(CutterModelTest, TheLipWidthIsTheGeometrysOnly) {
  // The one source of the lips' width is the request's geometry (the stage has no default
  // of its own since dem.lip_width_m was retired): without one the cutter cannot be built.
  plant::CutterGeometry g = Vezin(0.060);
  g.lip_width_m = 0.0;
  EXPECT_THROW(CutterModel(g, 0.040), std::invalid_argument);
  // The bevelled top of each lip reaches w from its knife edge: at gamma = 70 deg over
  // w = 12 mm it falls w tan 70 deg = 33.0 mm (less than H = 50 mm), the section's corner
  // at (w, -w tan gamma).
  g.lip_width_m = 0.012;
  const CutterModel c(g, 0.040);
  const auto& lead = c.lips()[0];  // corners: (r, u, z), u the distance from the knife edge
  ASSERT_EQ(lead.size(), 8u);
  EXPECT_NEAR(static_cast<double>(lead[4].y()), 0.012, 1e-7);
  EXPECT_NEAR(static_cast<double>(lead[4].z()), -0.012 * std::tan(plant::DegToRad(70.0)), 1e-7);
}

}  // namespace
}  // namespace sampleline::dem
