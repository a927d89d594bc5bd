#include "plant_models/stations/geometric_pass.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("GeometricPassModel: " + what);
}

double Overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

// 4-point Gauss-Legendre on [-1, 1] (Abramowitz and Stegun 25.4.30): exact for cubics in r.
constexpr std::array<double, 4> kGaussNodes = {-0.8611363115940526, -0.3399810435848563,
                                               0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, 4> kGaussWeights = {0.3478548451374538, 0.6521451548625461,
                                                 0.6521451548625461, 0.3478548451374538};

// The cutter's whole opening along the path coordinate: the sector's arc at the stream
// centre (rotary), the aperture (linear).
double FullOpening(const CutterGeometry& g) {
  return g.kind == CutterKind::kVezinRotary ? g.centre_radius_m * g.sector_angle_rad()
                                            : g.aperture_m;
}

void Validate(const CutterPassRequest& request) {
  const std::size_t n = request.material.classes.size();
  Require(n > 0, "material has no size classes");
  Require(request.window_end_s >= request.window_start_s, "window ends before it starts");
  Require(request.geometry.aperture_m > 0.0, "aperture must be > 0");
  if (request.geometry.kind == CutterKind::kVezinRotary) {
    const double depth = request.stream.depth_or_width_m();
    Require(std::isfinite(request.geometry.sector_angle_rad()),
            "the aperture must be narrower than the diameter of the stream's inner edge");
    Require(request.geometry.centre_radius_m - 0.5 * depth > 0.0,
            "the stream must lie outside the rotor axis");
  }
  Require(request.stream.width_m > 0.0, "stream width must be > 0");
  Require(request.motion.size() >= 2, "need at least two motion samples");
  for (std::size_t i = 1; i < request.motion.size(); ++i) {
    Require(request.motion[i].t_s >= request.motion[i - 1].t_s, "motion samples out of order");
  }
  for (const auto& seg : request.stream.segments) {
    Require(seg.flow_kg_per_s.size() == n, "a stream segment has the wrong class count");
    Require(seg.t1_s >= seg.t0_s, "a stream segment ends before it starts");
    for (double q : seg.flow_kg_per_s) Require(q >= 0.0, "negative stream flow");
  }
}

// What fell during the window, per class: the segments' flows over their part of it.
PerClass FedKg(const CutterPassRequest& request) {
  PerClass fed(request.material.classes.size(), 0.0);
  for (const auto& seg : request.stream.segments) {
    const double a = std::max(seg.t0_s, request.window_start_s);
    const double b = std::min(seg.t1_s, request.window_end_s);
    if (b <= a) continue;
    for (std::size_t j = 0; j < fed.size(); ++j) fed[j] += seg.flow_kg_per_s[j] * (b - a);
  }
  return fed;
}

// A class's effective opening on the stream: the opening (path length at the stream
// centre) is centred in the aperture, its leading end `inset` behind the leading edge; the
// stream spans [s0, s1] of the path.
struct OpeningOnStream {
  double inset = 0.0;
  double opening = 0.0;
  double s0 = 0.0;
  double s1 = 0.0;
};

// Adds to `length_seconds` the integral over [a, b] (within the motion samples m0, m1) of
// the overlap length between the opening and the stream (m s).
void AddOverlapSeconds(const MotionSample& m0, const MotionSample& m1, double a, double b,
                       const OpeningOnStream& o, double* length_seconds) {
  // Position is linear in t on [m0, m1]; the overlap is piecewise linear in the
  // position with kinks where an opening end meets a stream edge. Splitting at those
  // instants makes the trapezoid rule exact.
  const double dt = m1.t_s - m0.t_s;
  const double slope = dt > 0.0 ? (m1.position_m - m0.position_m) / dt : 0.0;
  auto position = [&](double t) { return m0.position_m + slope * (t - m0.t_s); };
  double cuts[6] = {a, b, a, a, a, a};
  int count = 2;
  if (slope != 0.0) {
    // Opening spans [p - inset - opening, p - inset]; kinks at p = edge + offsets.
    const double kinks[4] = {o.s0 + o.inset, o.s1 + o.inset, o.s0 + o.inset + o.opening,
                             o.s1 + o.inset + o.opening};
    for (double k : kinks) {
      const double t = m0.t_s + (k - m0.position_m) / slope;
      if (t > a && t < b) cuts[count++] = t;
    }
  }
  // Insertion sort of at most six instants (std::sort trips GCC 12's bounds
  // analysis on a fixed array).
  for (int i2 = 1; i2 < count; ++i2) {
    for (int k2 = i2; k2 > 0 && cuts[k2] < cuts[k2 - 1]; --k2) {
      std::swap(cuts[k2], cuts[k2 - 1]);
    }
  }
  auto overlap_at = [&](double t) {
    const double lead = position(t) - o.inset;
    return Overlap(lead - o.opening, lead, o.s0, o.s1);
  };
  for (int k = 1; k < count; ++k) {
    const double ta = cuts[k - 1];
    const double tb = cuts[k];
    *length_seconds += 0.5 * (overlap_at(ta) + overlap_at(tb)) * (tb - ta);
  }
}

// The sample of class j for an effective opening (path length at the stream centre)
// centred in the cutter's opening: the integral of q_j / w times the overlap length.
double Collected(const CutterPassRequest& request, std::size_t j, double opening) {
  const double t_lo = request.window_start_s;
  const double t_hi = request.window_end_s;
  const double s0 = request.stream.start_m;
  const OpeningOnStream o{0.5 * (FullOpening(request.geometry) - opening), opening, s0,
                          s0 + request.stream.width_m};
  double collected = 0.0;
  for (const auto& seg : request.stream.segments) {
    const double q = seg.flow_kg_per_s[j];
    if (q <= 0.0) continue;
    const double seg_a = std::max(seg.t0_s, t_lo);
    const double seg_b = std::min(seg.t1_s, t_hi);
    if (seg_b <= seg_a) continue;
    double length_seconds = 0.0;  // integral of overlap length over time (m s)
    for (std::size_t i = 1; i < request.motion.size(); ++i) {
      const auto& m0 = request.motion[i - 1];
      const auto& m1 = request.motion[i];
      const double a = std::max(m0.t_s, seg_a);
      const double b = std::min(m1.t_s, seg_b);
      if (b <= a) continue;
      AddOverlapSeconds(m0, m1, a, b, o, &length_seconds);
    }
    collected += q / request.stream.width_m * length_seconds;
  }
  return collected;
}

}  // namespace

GeometricPassModel::GeometricPassModel(GeometricPassOptions options) : options_(options) {
  Require(options_.edge_rebound_fraction >= 0.0 && options_.edge_rebound_fraction <= 1.0,
          "edge_rebound_fraction must be in [0, 1], got " +
              std::to_string(options_.edge_rebound_fraction));
}

double GeometricPassModel::EffectiveOpening(double aperture_m, double d_m) const {
  if (d_m >= aperture_m) return 0.0;
  return std::max(0.0, aperture_m - options_.edge_rebound_fraction * d_m);
}

double GeometricPassModel::ClassSample(const CutterPassRequest& request, std::size_t j) const {
  const CutterGeometry& g = request.geometry;
  const double d = request.material.classes[j].diameter_m;
  // The stream's mass is spread uniformly across its depth: radially [r_lo, r_hi] on the
  // rotor (the cutter's opening there is A r / r_in), along the parallel edges of a linear
  // cutter (the opening is A everywhere).
  if (g.kind != CutterKind::kVezinRotary) {
    const double opening = EffectiveOpening(g.aperture_m, d);
    return opening > 0.0 ? Collected(request, j, opening) : 0.0;
  }
  const double depth = request.stream.depth_or_width_m();
  const double r_lo = g.centre_radius_m - 0.5 * depth;
  const double r_hi = g.centre_radius_m + 0.5 * depth;
  const double full = FullOpening(g);
  // A particle enters only where the opening exceeds its diameter: a(r) > d, i.e. at
  // r > d r_in / A. Across that part of the depth the sector's opening at the stream
  // centre is r_c beta; the edge band f d of the opening a(r) is lost, the share
  // f d / a(r) of the sector (Gauss-Legendre over r, exact without the band).
  double collected = 0.0;
  const double r_enter = std::max(r_lo, d * g.inner_radius_m / g.aperture_m);
  if (r_enter < r_hi) {
    const double half = 0.5 * (r_hi - r_enter);
    const double mid = 0.5 * (r_hi + r_enter);
    for (std::size_t k = 0; k < kGaussNodes.size(); ++k) {
      const double r = mid + half * kGaussNodes[k];
      const double a_r = g.OpeningAt(r);
      const double share = EffectiveOpening(a_r, d) / a_r;
      if (share <= 0.0) continue;
      // Each node's weight over the whole depth: (half / depth) w_k.
      collected += kGaussWeights[k] * half / (r_hi - r_lo) * Collected(request, j, full * share);
    }
  }
  return collected;
}

CutterPassResult GeometricPassModel::Pass(const CutterPassRequest& request) {
  Validate(request);
  const std::size_t n = request.material.classes.size();
  CutterPassResult result;
  result.model = name();
  result.fed_kg = FedKg(request);
  result.sample_kg.assign(n, 0.0);
  result.reject_kg.assign(n, 0.0);
  result.resting_kg.assign(n, 0.0);
  result.in_flight_kg.assign(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    result.sample_kg[j] = std::min(ClassSample(request, j), result.fed_kg[j]);
    result.reject_kg[j] = result.fed_kg[j] - result.sample_kg[j];
  }
  return result;
}

}  // namespace sampleline::plant
