#pragma once

// Internals of the pile segregation field (segregation.h): the column cross-section,
// the conservative remap between partitions, and the method-of-lines system CVODE
// integrates. Only segregation.cc uses them.

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "kernel/continuous.h"
#include "plant_models/pile/segregation_options.h"

namespace sampleline::plant::segregation_detail {

// The cross-section of one column across the belt: a rectangle of width `base_m` and
// height `rect_m` under an isosceles triangle of base `base_m` and height `tri_m`.
struct Section {
  double base_m = 0.0;
  double rect_m = 0.0;
  double tri_m = 0.0;

  double Height() const { return rect_m + tri_m; }
  double WidthAt(double z_m) const {
    if (z_m <= rect_m) return base_m;
    if (tri_m <= 0.0) return 0.0;
    return std::max(0.0, base_m * (1.0 - (z_m - rect_m) / tri_m));
  }
  // Area of the section below height z (m^2).
  double AreaBelow(double z_m) const {
    const double in_rect = std::min(std::max(z_m, 0.0), rect_m);
    double area = base_m * in_rect;
    if (z_m > rect_m && tri_m > 0.0) {
      const double zt = std::min(z_m - rect_m, tri_m);
      area += base_m * (zt - zt * zt / (2.0 * tri_m));
    }
    return area;
  }
  // Inverse of AreaBelow: the height under which the section holds `area_m2`.
  double HeightBelowArea(double area_m2) const {
    const double rect_area = base_m * rect_m;
    if (area_m2 <= rect_area) return base_m > 0.0 ? area_m2 / base_m : 0.0;
    if (tri_m <= 0.0) return rect_m;
    const double u = std::max(0.0, 1.0 - 2.0 * (area_m2 - rect_area) / (base_m * tri_m));
    return rect_m + tri_m * (1.0 - std::sqrt(u));
  }
};

Section MakeSection(double area_m2, double width_m, double tan_repose,
                    SegregationOptions::CrossSection shape);

// Conservative remap of piecewise-constant content between two partitions of [0, 1]
// given by their edges (size n + 1, first 0, last 1): out[j] = sum_i in[i] * overlap / w_i.
void Remap(std::span<const double> from_edges, std::span<const double> to_edges,
           std::span<const double> in, std::span<double> out, int stride);

// The method-of-lines right-hand side. State y[(i * nz + k) * nc + c]: mass of class c in
// column i, layer k, divided by the mean cell mass. Geometry and rates are set before an
// integration and held fixed during it; Derivatives is a pure function of y.
class PileOdeSystem final : public kernel::ContinuousSystem {
 public:
  int nx = 0, nz = 0, nc = 0;
  std::vector<double> diameter_m;
  // The percolating pairs: class a smaller than class b, ln(d_b / d_a) > 0, in the order
  // a, then b (the order the fluxes are summed in; SetDiameters builds it).
  struct PercolationPair {
    int a = 0, b = 0;
    double log_ratio = 0.0;
  };
  std::vector<PercolationPair> pairs;
  // Per cell: whether it holds material (an empty cell has no concentrations).
  std::vector<char> occupied;
  // Vertical faces (column i, between layers K-1 and K, K = 1..nz-1): index i*(nz-1)+K-1.
  std::vector<double> z_face_area_m2;      // horizontal area of the face (times the thin-column
                                           // factor: it only scales percolation and diffusion)
  std::vector<double> z_face_gap_m;        // distance between the two cell centres
  std::vector<double> z_face_volume_flux;  // upward volume flux of the circulation (m^3/s)
  // x faces (between column I-1 and I, I = 1..nx-1, layer k): index (I-1)*nz+k.
  std::vector<double> x_face_area_m2;
  std::vector<double> x_face_volume_flux;  // towards the back (m^3/s)
  double dx_m = 0.0;
  double mass_scale_per_m3 = 0.0;  // bulk density / mean cell mass (1/m^3)
  // Rates of this integration.
  double percolation_scale_m = 0.0;  // S0: percolation velocity per unit shear rate
  double diffusion_scale = 0.0;      // k: D = k * shear rate * d_mean^2
  double bulk_shear_rate_1_per_s = 0.0;
  bool percolation = true;
  bool diffusion = true;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-9;
  bool bdf_banded = false;
  mutable std::vector<double> phi;     // scratch: concentrations
  mutable std::vector<double> d_mean;  // scratch: local mean diameter per cell

  /// Sets diameter_m (one per class, nc of them) and the percolating pairs.
  void SetDiameters(std::vector<double> diameters_m);

  std::string name() const override { return "pile_segregation"; }
  int state_size() const override { return nx * nz * nc; }
  kernel::IntegratorSettings settings() const override;
  void Derivatives(double t_s, std::span<const double> y, std::span<double> dy) const override;
  /// The evaluation for any class count and pair list, term by term into dy; Derivatives
  /// gives the same bits (tests compare them).
  void ReferenceDerivatives(std::span<const double> y, std::span<double> dy) const;

 private:
  // Fills phi and d_mean from y; kClasses is nc, or 0 when only known at run time.
  template <int kClasses>
  void Concentrations(std::span<const double> y) const;
  // Fills z_conductance_ and x_conductance_ (when diffusing) from d_mean.
  void Conductances() const;
  template <int kClasses>
  void HorizontalFaces(std::span<double> dy) const;
  // Derivatives for nc == kClasses when the pairs are every a < b (ascending_pairs_).
  template <int kClasses>
  void FixedClassDerivatives(std::span<const double> y, std::span<double> dy) const;

  bool ascending_pairs_ = false;               // pairs is every a < b in the order a, then b
  mutable std::vector<double> z_conductance_;  // scratch: per vertical face (its index)
  mutable std::vector<double> x_conductance_;  // scratch: per x face
};

}  // namespace sampleline::plant::segregation_detail
