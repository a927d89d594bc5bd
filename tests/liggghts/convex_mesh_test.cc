#include "dem/liggghts/convex_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/cutter.h"
#include "dem/liggghts/entry_plan.h"
#include "plant_models/config.h"

namespace sampleline::dem::liggghts {
namespace {

Point3 Centroid(const Triangle& t) {
  Point3 c{};
  for (const auto& p : t.v) {
    for (int a = 0; a < 3; ++a) c[a] += p[a] / 3.0;
  }
  return c;
}

// Every triangle's winding gives its normal, and the normal points away from an inside point.
void ExpectOutward(const std::vector<Triangle>& s, const Point3& inside) {
  for (const auto& t : s) {
    const Point3 e1{t.v[1][0] - t.v[0][0], t.v[1][1] - t.v[0][1], t.v[1][2] - t.v[0][2]};
    const Point3 e2{t.v[2][0] - t.v[0][0], t.v[2][1] - t.v[0][1], t.v[2][2] - t.v[0][2]};
    const Point3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                   e1[0] * e2[1] - e1[1] * e2[0]};
    EXPECT_GT(n[0] * t.normal[0] + n[1] * t.normal[1] + n[2] * t.normal[2], 0.0);
    const Point3 c = Centroid(t);
    EXPECT_GT((c[0] - inside[0]) * t.normal[0] + (c[1] - inside[1]) * t.normal[1] +
                  (c[2] - inside[2]) * t.normal[2],
              0.0);
  }
}

TEST(ConvexMeshTest, UnitCubeHasSixSquareFaces) {
  std::vector<Point3> pts;
  for (double x : {0.0, 1.0}) {
    for (double y : {0.0, 1.0}) {
      for (double z : {0.0, 1.0}) pts.push_back({x, y, z});
    }
  }
  pts.push_back({1.0, 1.0, 1.0});  // a duplicate
  pts.push_back({0.5, 0.5, 1.0});  // on a face: not a corner
  const auto s = ConvexHullSurface(pts);
  // A unit cube: area 6, volume 1 (exact); a square face with its centre point is a fan of
  // 3 or 4 triangles, never overlapping ones (the area would exceed 6).
  EXPECT_NEAR(SurfaceArea(s), 6.0, 1e-12);
  EXPECT_NEAR(EnclosedVolume(s), 1.0, 1e-12);
  ExpectOutward(s, {0.5, 0.5, 0.5});
}

TEST(ConvexMeshTest, RefusesFlatOrTooFewPoints) {
  EXPECT_THROW(ConvexHullSurface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), std::invalid_argument);
  EXPECT_THROW(ConvexHullSurface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}),
               std::invalid_argument);
}

// The lips LIGGGHTS gets are the Bullet stage's: prisms of length 2 L whose section is the
// knife edge, the inner wall down to -H and the bevel at gamma over the lip width w, a
// quadrilateral of area w H - w (w tan gamma) / 2 (dem/cutter.h).
TEST(ConvexMeshTest, LipMeshesEncloseTheCutterModelsPrisms) {
  for (const double gamma_deg : {20.0, 45.0, 70.0}) {
    plant::CutterGeometry g;
    g.kind = plant::CutterKind::kPrimaryLinear;
    g.aperture_m = 0.06;
    g.edge_angle_rad = plant::DegToRad(gamma_deg);
    g.blade_height_m = 0.05;
    g.inclination_rad = plant::DegToRad(70.0);  // the plant's chute (the study: alpha 70 deg)
    const double half_length = 0.04, w = 0.008;
    g.lip_width_m = w;
    const CutterModel cutter(g, half_length);
    const double drop = w * std::tan(g.edge_angle_rad);
    const double section = w * g.blade_height_m - 0.5 * w * drop;
    for (const auto& lip : cutter.lips()) {
      std::vector<Point3> corners;
      for (const auto& p : lip) corners.push_back(ToPoint(p));
      const auto s = ConvexHullSurface(corners);
      // Float corners (btScalar): coordinates up to 0.07 m carry ~4e-9 m of rounding, 5e-7
      // of the 8 mm width; 1e-5 of the volume is ample and still far below any geometry
      // mistake (a missing face or a flipped triangle changes it by tens of per cent).
      const double volume = section * 2.0 * half_length;
      EXPECT_NEAR(EnclosedVolume(s), volume, 1e-5 * volume) << gamma_deg << " deg";
      Point3 mid{};
      for (const auto& c : corners) {
        for (int a = 0; a < 3; ++a) mid[a] += c[a] / static_cast<double>(corners.size());
      }
      ExpectOutward(s, mid);
    }
  }
}

}  // namespace
}  // namespace sampleline::dem::liggghts

namespace sampleline::dem::liggghts {
namespace {

// The rotor's lips at any angle (world corners in float, so a face is only nearly flat):
// the same faces, none twice (LIGGGHTS refuses duplicate elements), the same volume.
TEST(ConvexMeshTest, RotatedRotorLipsKeepTheirFaces) {
  plant::CutterGeometry g;
  g.kind = plant::CutterKind::kVezinRotary;
  g.aperture_m = 0.06;
  g.edge_angle_rad = plant::DegToRad(70.0);
  g.blade_height_m = 0.05;
  g.inclination_rad = plant::DegToRad(70.0);  // the plant's chute (the study: alpha 70 deg)
  g.centre_radius_m = 0.3;  // a stream 40 mm deep (the cutter's 0.04 below) centred at 0.3 m
  g.inner_radius_m = 0.28;  // its inner edge, where the opening is the aperture
  g.lip_width_m = 0.008;
  const CutterModel cutter(g, 0.04);
  for (std::size_t lip = 0; lip < 2; ++lip) {
    std::vector<Point3> local;
    for (const auto& p : cutter.lips()[lip]) local.push_back(ToPoint(p));
    const auto reference = ConvexHullSurface(local);
    for (const double s : {0.0, 0.21, 0.9, 2.7, 5.5}) {
      std::vector<Point3> world;
      for (const auto& p : cutter.lips()[lip]) world.push_back(ToPoint(cutter.Pose(s) * p));
      const auto mesh = ConvexHullSurface(world);
      EXPECT_EQ(mesh.size(), reference.size()) << "s = " << s;
      EXPECT_NEAR(EnclosedVolume(mesh), EnclosedVolume(reference),
                  1e-5 * EnclosedVolume(reference));
      for (std::size_t a = 0; a < mesh.size(); ++a) {
        for (std::size_t b = a + 1; b < mesh.size(); ++b) {
          // Overlapping triangles (duplicates in any vertex order) share their centroid.
          const Point3 ca = Centroid(mesh[a]), cb = Centroid(mesh[b]);
          EXPECT_GT(std::hypot(ca[0] - cb[0], ca[1] - cb[1], ca[2] - cb[2]), 1e-6)
              << "triangles " << a << " and " << b << " overlap at s = " << s;
        }
      }
    }
  }
}

}  // namespace
}  // namespace sampleline::dem::liggghts
