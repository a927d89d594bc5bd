#pragma once

// A geometric cutter-pass model: the fast answer to a CutterPassRequest without particles.
//
// Rule (Gy's centre-of-gravity rule for a correct cutter): a particle belongs to the
// sample when its centre falls inside the cutter opening as the opening crosses it. The
// stream's mass is spread uniformly over its width, so the sample mass of class j is
//
//     m_j = integral over the window of  q_j(t) / w * L_j(t) dt
//
// with q_j the class's mass flow, w the stream width and L_j(t) the length of the overlap
// between the stream [s0, s0 + w] and the class's effective opening at time t. The
// opening follows the cutter's recorded motion (linear between the samples), so a cutter
// that slows down inside the stream takes more, one that accelerates takes less.
//
// The opening (cutter_pass.h): A is the narrowest opening the stream meets. A linear
// cutter's parallel edges are A apart everywhere; a rotary cutter's radial edges open
// outward from A at the stream's inner edge r_in to a(r) = A r / r_in. The stream's mass is
// spread uniformly across its depth (radially on the rotor), and a particle of diameter d
// enters only where a(r) > d: the part of the depth with r > d r_in / A. So a class's
// extraction follows from the stream's radial extent and the opening, the same geometry as
// the particle stage's cutter (dem/cutter.h); on the rotor the sector's path length at the
// cutting radius is r_c beta.
//
// Edge rebound (optional, off by default): a particle whose centre falls within d/2 of a
// blade edge strikes the edge; a fraction `edge_rebound_fraction` of those bounce away
// from the opening. Equivalently the effective opening of class j is a - f * d_j (the
// band of width f * d / 2 at each edge of the local opening a is lost), which biases against coarse
// classes as the aperture approaches the top size, the trend the study saw below 3 D.
//
// The split is exact: for every class fed = sample + reject (the reject is computed as
// fed - sample); nothing is retained on the cutter.

#include "plant_models/cutter_pass.h"

namespace sampleline::plant {

/// The edge rebound fraction measured on the particle stage (`sampleline calibrate
/// edge-rebound --scenario scenarios/cds_original.yaml --draws 600 --blocks 3 --seed 1`,
/// 2026-12-22: f = 0.436, profile interval 0.389-0.481, batch means 0.438 +- 0.041 over three
/// blocks of 200 draws; docs/plant_model.md, "Edge rebound"). The scenario's default
/// (`geometric.edge_rebound_fraction`); the model's own default stays the pure rule.
inline constexpr double kMeasuredEdgeReboundFraction = 0.44;

struct GeometricPassOptions {
  double edge_rebound_fraction = 0.0;  // 0: pure centre-of-gravity rule
};

class GeometricPassModel final : public CutterPassModel {
 public:
  /// @throws std::invalid_argument unless 0 <= edge_rebound_fraction <= 1.
  explicit GeometricPassModel(GeometricPassOptions options = {});
  std::string name() const override { return "geometric"; }
  /// @throws std::invalid_argument on an inconsistent request (the message says which).
  CutterPassResult Pass(const CutterPassRequest& request) override;

  /// The effective opening of a particle of diameter `d_m` in a cutter of `aperture_m`
  /// (0 when it cannot enter).
  double EffectiveOpening(double aperture_m, double d_m) const;

 private:
  /// The sample of class j the geometry admits (before it is capped at what fell).
  double ClassSample(const CutterPassRequest& request, std::size_t j) const;

  GeometricPassOptions options_;
};

}  // namespace sampleline::plant
