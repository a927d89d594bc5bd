#include "plant_models/stations/geometric_pass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {
namespace {

// A pass of a cutter of aperture A at constant speed V across a stream of width w, with
// the per-class flow `q` for the whole window: the leading edge meets the stream at t = 0
// and the trailing edge leaves it at (A + w) / V. A linear cutter: parallel edges, the
// opening is A everywhere.
CutterPassRequest ConstantSpeedPass(double aperture, double width, double speed, const PerClass& q,
                                    const std::vector<double>& diameters) {
  CutterPassRequest r;
  r.geometry.kind = CutterKind::kPrimaryLinear;
  r.geometry.aperture_m = aperture;
  r.window_start_s = 0.0;
  r.window_end_s = (aperture + width) / speed;
  r.motion = {{0.0, 0.0, speed}, {r.window_end_s, aperture + width, speed}};
  r.stream.start_m = 0.0;
  r.stream.width_m = width;
  r.stream.segments = {{0.0, r.window_end_s, q}};
  r.material.classes.clear();
  for (double d : diameters)
    r.material.classes.push_back({d, 1.0 / static_cast<double>(diameters.size())});
  return r;
}

TEST(GeometricPass, ConstantSpeedTakesQTimesAOverV) {
  // Centre-of-gravity rule, uniform stream: the aperture sweeps every point of the width
  // for A / V seconds, so a class of flow q gives q A / V (the textbook increment).
  GeometricPassModel model;
  const PerClass q = {2.0, 1.0, 0.5};
  const auto r = ConstantSpeedPass(0.06, 0.04, 0.45, q, {0.0025, 0.010, 0.015});
  const CutterPassResult out = model.Pass(r);
  for (std::size_t j = 0; j < q.size(); ++j) {
    EXPECT_NEAR(out.sample_kg[j], q[j] * 0.06 / 0.45, 1e-14);
    // Fed: the flow over the whole window (A + w) / V.
    EXPECT_NEAR(out.fed_kg[j], q[j] * 0.10 / 0.45, 1e-14);
    EXPECT_NEAR(out.fed_kg[j], out.sample_kg[j] + out.reject_kg[j], 1e-15);
  }
  EXPECT_EQ(out.model, "geometric");
}

TEST(GeometricPass, ParticlesAsLargeAsTheApertureAreNeverSampled) {
  // Exclusion: d >= A cannot enter. The 15 mm class passes a 15 mm aperture (1 D, the
  // study's smallest level) entirely to the reject; 10 mm still gets q A / V.
  GeometricPassModel model;
  const auto r = ConstantSpeedPass(0.015, 0.04, 0.45, {1.0, 1.0}, {0.010, 0.015});
  const CutterPassResult out = model.Pass(r);
  EXPECT_NEAR(out.sample_kg[0], 0.015 / 0.45, 1e-14);
  EXPECT_EQ(out.sample_kg[1], 0.0);
  EXPECT_EQ(out.reject_kg[1], out.fed_kg[1]);
}

TEST(GeometricPass, EdgeReboundNarrowsTheOpeningByFractionTimesDiameter) {
  // With rebound fraction f the effective opening is A - f d: f = 0.5, d = 15 mm, A = 30 mm
  // gives 22.5 mm, i.e. q * 0.0225 / V; the 2.5 mm class loses only 1.25 mm.
  GeometricPassModel model({.edge_rebound_fraction = 0.5});
  const auto r = ConstantSpeedPass(0.030, 0.04, 0.45, {1.0, 1.0}, {0.0025, 0.015});
  const CutterPassResult out = model.Pass(r);
  EXPECT_NEAR(out.sample_kg[0], (0.030 - 0.00125) / 0.45, 1e-14);
  EXPECT_NEAR(out.sample_kg[1], 0.0225 / 0.45, 1e-14);
  EXPECT_THROW(GeometricPassModel({.edge_rebound_fraction = 1.5}), std::invalid_argument);
}

TEST(GeometricPass, HalfSpeedTakesTwiceAsMuch) {
  // Sample = q A / v: at V / 2 the increment doubles (why the plant slowed its primary).
  GeometricPassModel model;
  const auto fast = ConstantSpeedPass(0.06, 0.04, 0.45, {1.0}, {0.01});
  const auto slow = ConstantSpeedPass(0.06, 0.04, 0.225, {1.0}, {0.01});
  EXPECT_NEAR(model.Pass(slow).sample_kg[0], 2.0 * model.Pass(fast).sample_kg[0], 1e-14);
}

TEST(GeometricPass, CutterStoppedInTheStreamCollectsItsShare) {
  // A 30 mm aperture standing fully inside a 40 mm stream for 1 s intercepts 30 / 40 of
  // the flow: 0.75 q kg. The motion has a zero-speed interval, which the model must take.
  GeometricPassModel model;
  CutterPassRequest r = ConstantSpeedPass(0.03, 0.04, 0.45, {2.0}, {0.01});
  r.window_start_s = 0.0;
  r.window_end_s = 1.0;
  r.motion = {{0.0, 0.035, 0.0}, {1.0, 0.035, 0.0}};
  r.stream.segments = {{0.0, 1.0, {2.0}}};
  const CutterPassResult out = model.Pass(r);
  EXPECT_NEAR(out.sample_kg[0], 0.75 * 2.0, 1e-14);
  EXPECT_NEAR(out.reject_kg[0], 0.25 * 2.0, 1e-14);
}

TEST(GeometricPass, SegmentsAddLinearly) {
  // The split is linear in the flow: a window cut into two segments equals the sum of
  // the two single-segment passes (flows 1 and 3 kg/s, the change mid-crossing).
  GeometricPassModel model;
  auto both = ConstantSpeedPass(0.06, 0.04, 0.45, {1.0}, {0.01});
  const double mid = 0.1;
  both.stream.segments = {{0.0, mid, {1.0}}, {mid, both.window_end_s, {3.0}}};
  auto first = both;
  first.stream.segments = {{0.0, mid, {1.0}}};
  auto second = both;
  second.stream.segments = {{mid, both.window_end_s, {3.0}}};
  EXPECT_NEAR(model.Pass(both).sample_kg[0],
              model.Pass(first).sample_kg[0] + model.Pass(second).sample_kg[0], 1e-15);
  // And it lies between the all-1 and all-3 passes.
  EXPECT_GT(model.Pass(both).sample_kg[0], 1.0 * 0.06 / 0.45);
  EXPECT_LT(model.Pass(both).sample_kg[0], 3.0 * 0.06 / 0.45);
}

TEST(GeometricPass, RejectsInconsistentRequests) {
  GeometricPassModel model;
  auto r = ConstantSpeedPass(0.06, 0.04, 0.45, {1.0}, {0.01});
  r.stream.segments[0].flow_kg_per_s = {1.0, 2.0};  // two flows for one class
  EXPECT_THROW(model.Pass(r), std::invalid_argument);
  r = ConstantSpeedPass(0.06, 0.04, 0.45, {1.0}, {0.01});
  r.motion.resize(1);
  EXPECT_THROW(model.Pass(r), std::invalid_argument);
  r = ConstantSpeedPass(0.06, 0.04, 0.45, {1.0}, {0.01});
  r.window_end_s = -1.0;
  EXPECT_THROW(model.Pass(r), std::invalid_argument);
}

// A rotor footprint (a test geometry: the stream centre r_c = 95.5 mm, the pre-issue-12
// default), stream 40 mm wide along the path and 40 mm deep radially, so r_in = 75.5 mm and
// r_out = 115.5 mm; constant speed V at the centre (the path coordinate's radius). The
// sector beta = 2 asin(A / (2 r_in)) sweeps the path length r_c beta.
CutterPassRequest RotorPass(double aperture, double speed, const std::vector<double>& diameters) {
  const double r_c = 0.0955;
  const double beta = 2.0 * std::asin(aperture / (2.0 * 0.0755));
  CutterPassRequest r =
      ConstantSpeedPass(r_c * beta, 0.04, speed, PerClass(diameters.size(), 1.0), diameters);
  r.geometry.kind = CutterKind::kVezinRotary;
  r.geometry.aperture_m = aperture;
  r.geometry.centre_radius_m = r_c;
  r.geometry.inner_radius_m = 0.0755;
  r.stream.depth_m = 0.04;
  return r;
}

TEST(GeometricPass, RotorAdmitsAClassWhereTheOpeningExceedsItsDiameter) {
  // A = 12 mm at r_in: the opening a(r) = 12 r / 75.5 mm. The 2.5 and 10 mm classes fit
  // everywhere (a(r_in) = 12 mm > d) and get the sector's q r_c beta / V. The 15 mm class
  // fits only at r > 15 x 75.5 / 12 = 94.375 mm: (115.5 - 94.375) / 40 = 0.528125 of the
  // depth. With flow q = 1 kg/s per class.
  GeometricPassModel model;
  const CutterPassRequest r = RotorPass(0.012, 0.45, {0.0025, 0.010, 0.015});
  const CutterPassResult out = model.Pass(r);
  const double sector = 0.0955 * 2.0 * std::asin(0.012 / 0.151) / 0.45;  // q r_c beta / V
  EXPECT_NEAR(out.sample_kg[0], sector, 1e-14);
  EXPECT_NEAR(out.sample_kg[1], sector, 1e-14);
  EXPECT_NEAR(out.sample_kg[2], 0.528125 * sector, 1e-13);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_NEAR(out.fed_kg[j], out.sample_kg[j] + out.reject_kg[j], 1e-15);
  }
}

TEST(GeometricPass, NoSphereEntersWhereTheRotorsOpeningIsNarrowerThanIt) {
  // At A = D = 15 mm the opening is D only at the stream's inner edge and wider outward, so
  // the D class enters over the whole depth (as between the particle stage's radial edges,
  // tests/dem/pass_test.cc). With A = 9.8 mm the widest opening in the stream is
  // 9.8 x 115.5 / 75.5 = 14.99 mm < D: no 15 mm sphere enters anywhere, and 10 mm enters
  // beyond r = 10 x 75.5 / 9.8 = 77.04 mm.
  GeometricPassModel model;
  const CutterPassResult at_d = model.Pass(RotorPass(0.015, 0.45, {0.015}));
  EXPECT_NEAR(at_d.sample_kg[0], 0.0955 * 2.0 * std::asin(0.015 / 0.151) / 0.45, 1e-14);
  const double a = 0.0098;
  const CutterPassResult narrow = model.Pass(RotorPass(a, 0.45, {0.015, 0.010}));
  EXPECT_EQ(narrow.sample_kg[0], 0.0);
  EXPECT_EQ(narrow.reject_kg[0], narrow.fed_kg[0]);
  const double sector = 0.0955 * 2.0 * std::asin(a / 0.151) / 0.45;
  EXPECT_NEAR(narrow.sample_kg[1], (0.1155 - 0.010 * 0.0755 / a) / 0.04 * sector, 1e-13);
  // A linear cutter at A = D: parallel edges, D nowhere enters.
  const auto linear = ConstantSpeedPass(0.015, 0.04, 0.45, {1.0}, {0.015});
  EXPECT_EQ(model.Pass(linear).sample_kg[0], 0.0);
}

// The plant's vezin (config.h: the stream at r_i = 97.08 .. r_o = 137.08 mm, centre
// 117.08 mm) as VezinCutterGeometry builds it from where the aperture is stated (issue 30),
// crossing at 0.45 m/s at its centre a stream of 1 kg/s per class.
CutterPassRequest PlantRotorPass(const VezinConfig& v, const std::vector<double>& diameters) {
  const CutterGeometry g = VezinCutterGeometry(v);
  CutterPassRequest r =
      ConstantSpeedPass(g.centre_radius_m * g.sector_angle_rad(), v.stream_width_m, 0.45,
                        PerClass(diameters.size(), 1.0), diameters);
  r.geometry = g;
  r.stream.depth_m = v.stream_depth_m;
  return r;
}

TEST(GeometricPass, ApertureOfOneTopSizeAtTheOuterEdgeAdmitsNoTopSizeSphere) {
  // Issue 30 item 4 (the geometric model's half): A = D = 15 mm stated at the stream's outer
  // edge is the widest opening the stream meets, 15 x 97.08 / 137.08 = 10.6 mm at the inner
  // edge: no 15 mm sphere enters anywhere, and a 13.3 mm one only beyond
  // 13.3 x 137.08 / 15 = 121.6 mm.
  VezinConfig v;
  v.aperture_m = 0.015;
  v.aperture_at = StreamRadius::kOuter;
  GeometricPassModel model({.edge_rebound_fraction = 0.44});
  const CutterPassResult outer = model.Pass(PlantRotorPass(v, {0.015, 0.0133}));
  EXPECT_EQ(outer.sample_kg[0], 0.0);
  EXPECT_EQ(outer.reject_kg[0], outer.fed_kg[0]);
  EXPECT_GT(outer.sample_kg[1], 0.0);
  // Stated at the inner edge (the default), D enters over the whole depth less the edge
  // band f d of the local opening a(r) = D r / r_i (the band rule, f = 0.44 the measured
  // default of docs/plant_model.md): the share 1 - f r_i ln(r_o / r_i) / depth = 0.6316 of
  // the sector's q r_c beta / V (beta 36 deg), to the 4-point Gauss rule's ~1e-5.
  v.aperture_at = StreamRadius::kInner;
  const CutterPassResult inner = model.Pass(PlantRotorPass(v, {0.015}));
  const double r_i = v.cutting_radius_m, r_o = r_i + 0.04;
  const double sector = (r_i + 0.02) * 2.0 * std::asin(0.015 / (2.0 * r_i)) / 0.45;
  const double share = 1.0 - 0.44 * r_i * std::log(r_o / r_i) / 0.04;
  EXPECT_NEAR(share, 0.6316, 1e-4);
  EXPECT_NEAR(inner.sample_kg[0] / sector, share, 2e-5);
}

TEST(GeometricPass, RotorEdgeReboundLosesTheBandOfTheLocalOpening) {
  // Rebound fraction f: at radius r the class keeps (a(r) - f d) / a(r) of the sector. For
  // f = 0.5, d = 15 mm, A = 30 mm: the mean over r in [75.5, 115.5] mm of
  // 1 - 7.5 / (30 r / 75.5) = 1 - (18.875 / 40) ln(115.5 / 75.5) = 0.799378, integrated by
  // the model's 4-point Gauss rule (error ~1e-6 for this smooth 1 / r).
  GeometricPassModel model({.edge_rebound_fraction = 0.5});
  const CutterPassResult out = model.Pass(RotorPass(0.030, 0.45, {0.015}));
  const double sector = 0.0955 * 2.0 * std::asin(0.030 / 0.151) / 0.45;
  const double mean_share = 1.0 - 18.875 / 40.0 * std::log(115.5 / 75.5);
  EXPECT_NEAR(out.sample_kg[0] / sector, mean_share, 1e-5);
}

TEST(GeometricPass, RotorRefusesAnApertureWiderThanTheInnerEdge) {
  GeometricPassModel model;
  CutterPassRequest r = RotorPass(0.012, 0.45, {0.01});
  r.geometry.aperture_m = 0.152;  // > 2 r_in = 151 mm: no sector has that opening there
  EXPECT_THROW(model.Pass(r), std::invalid_argument);
}

}  // namespace
}  // namespace sampleline::plant
