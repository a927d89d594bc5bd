#include "plant_models/pile/segregation_ode.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sampleline::plant::segregation_detail {

Section MakeSection(double area_m2, double width_m, double tan_repose,
                    SegregationOptions::CrossSection shape) {
  Section s;
  if (area_m2 <= 0.0) return s;
  if (shape == SegregationOptions::CrossSection::kRectangular) {
    s.base_m = width_m;
    s.rect_m = area_m2 / width_m;
    return s;
  }
  // Full triangle at repose: area = h^2 / tan(repose), base = 2 h / tan(repose).
  const double full_area_m2 = width_m * width_m * tan_repose / 4.0;
  if (area_m2 <= full_area_m2) {
    s.tri_m = std::sqrt(area_m2 * tan_repose);
    s.base_m = 2.0 * s.tri_m / tan_repose;
  } else {
    s.base_m = width_m;
    s.tri_m = width_m * tan_repose / 2.0;
    s.rect_m = (area_m2 - full_area_m2) / width_m;
  }
  return s;
}

void Remap(std::span<const double> from_edges, std::span<const double> to_edges,
           std::span<const double> in, std::span<double> out, int stride) {
  const int n_from = static_cast<int>(from_edges.size()) - 1;
  const int n_to = static_cast<int>(to_edges.size()) - 1;
  std::fill(out.begin(), out.end(), 0.0);
  int j = 0;
  for (int i = 0; i < n_from; ++i) {
    const double a = from_edges[i];
    const double b = from_edges[i + 1];
    const double w = b - a;
    if (w <= 0.0) continue;
    while (j < n_to - 1 && to_edges[j + 1] <= a) ++j;
    // Shares of the interval [a, b] in the target cells; the last share takes the rest so
    // that the shares sum to 1 exactly up to one rounding.
    double given = 0.0;
    for (int jj = j; jj < n_to; ++jj) {
      const double lo = std::max(a, to_edges[jj]);
      const double hi = std::min(b, to_edges[jj + 1]);
      const bool last = jj == n_to - 1 || to_edges[jj + 1] >= b;
      const double share = last ? 1.0 - given : std::max(0.0, hi - lo) / w;
      given += share;
      for (int c = 0; c < stride; ++c) out[jj * stride + c] += share * in[i * stride + c];
      if (last) break;
    }
  }
}

namespace {

// The flux terms of one face, shared by both evaluations of the right-hand side below so
// that they are the same expressions (and so the same bits) in both.

// Percolation exchange across a vertical face: class a of the upper cell swaps places
// with class b of the lower cell; `q` is the face's rate (mass scale x area x S0 x shear).
inline double PercolationRate(double q, double log_ratio, double upper_a, double lower_b) {
  return q * log_ratio * upper_a * lower_b;
}

// Diffusive conductance of a face of `scale` (mass scale x area) between cell centres
// `gap_m` apart, at the local mean diameter `dmean_m`.
inline double DiffusionConductance(double scale, double diffusion_scale, double shear,
                                   double dmean_m, double gap_m) {
  return scale * diffusion_scale * shear * dmean_m * dmean_m / gap_m;
}

// Diffusion (conductance g, when `diffuses`), then the circulation's upwind transport
// (volume flux `flux_m3_per_s`, positive from cell a to cell b), across the face between
// cells a and b (lower and upper, or front and back), into their rates.
template <int n>
inline void AddDiffusionAndFlow(const double* phi_a, const double* phi_b, bool diffuses, double g,
                                double flux_m3_per_s, double mass_scale_per_m3, double* rate_a,
                                double* rate_b, int count = n) {
  const int classes = n > 0 ? n : count;
  if (diffuses) {
    for (int c = 0; c < classes; ++c) {
      const double r = g * (phi_a[c] - phi_b[c]);  // from a to b
      rate_a[c] -= r;
      rate_b[c] += r;
    }
  }
  if (flux_m3_per_s != 0.0) {
    const double* src = flux_m3_per_s > 0.0 ? phi_a : phi_b;  // upwind
    const double flow = mass_scale_per_m3 * flux_m3_per_s;
    for (int c = 0; c < classes; ++c) {
      const double r = flow * src[c];
      rate_a[c] -= r;
      rate_b[c] += r;
    }
  }
}

}  // namespace

void PileOdeSystem::SetDiameters(std::vector<double> diameters_m) {
  diameter_m = std::move(diameters_m);
  pairs.clear();
  const int n = static_cast<int>(diameter_m.size());
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      if (diameter_m[b] <= diameter_m[a]) continue;
      const double lr = std::log(diameter_m[b] / diameter_m[a]);
      if (lr > 0.0) pairs.push_back({a, b, lr});
    }
  }
  // Every a < b, in the order a then b, exactly when the diameters strictly increase.
  bool complete = pairs.size() == static_cast<std::size_t>(n * (n - 1) / 2);
  for (std::size_t p = 0; complete && p < pairs.size(); ++p) complete = pairs[p].a < pairs[p].b;
  ascending_pairs_ = complete;
}

kernel::IntegratorSettings PileOdeSystem::settings() const {
  kernel::IntegratorSettings s;
  if (bdf_banded) {
    s.method = kernel::IntegratorSettings::Method::kBdf;
    s.linear_solver = kernel::IntegratorSettings::LinearSolver::kBand;
    // A cell couples to its own classes and to its four neighbours; the x neighbours
    // are nz * nc entries away in this ordering.
    const int band = std::min(state_size() - 1, nz * nc + nc - 1);
    s.band_upper = band;
    s.band_lower = band;
  } else {
    s.method = kernel::IntegratorSettings::Method::kAdams;
    s.linear_solver = kernel::IntegratorSettings::LinearSolver::kNone;
  }
  s.relative_tolerance = relative_tolerance;
  s.absolute_tolerance = absolute_tolerance;
  s.max_steps = 200000;
  return s;
}

void PileOdeSystem::Derivatives(double /*t_s*/, std::span<const double> y,
                                std::span<double> dy) const {
  // The plant's five classes (and a few other counts) have a kernel with the class count
  // fixed at compile time: each cell's sums then stay in registers. Any other count, or
  // diameters not in strictly increasing order, take the reference evaluation.
  if (ascending_pairs_) {
    switch (nc) {
      case 2:
        return FixedClassDerivatives<2>(y, dy);
      case 3:
        return FixedClassDerivatives<3>(y, dy);
      case 4:
        return FixedClassDerivatives<4>(y, dy);
      case 5:
        return FixedClassDerivatives<5>(y, dy);
      case 6:
        return FixedClassDerivatives<6>(y, dy);
      default:
        break;
    }
  }
  ReferenceDerivatives(y, dy);
}

template <int kClasses>
void PileOdeSystem::Concentrations(std::span<const double> y) const {
  const int n = kClasses > 0 ? kClasses : nc;
  const int cells = nx * nz;
  // Concentrations from the cell's current total, so that they sum to 1 for any state:
  // then no mechanism changes a cell's total (a linear invariant, kept to round-off).
  for (int cell = 0; cell < cells; ++cell) {
    double total = 0.0;
    for (int c = 0; c < n; ++c) total += y[cell * n + c];
    const double inv = (occupied[cell] && total > 0.0) ? 1.0 / total : 0.0;
    double dm = 0.0;
    for (int c = 0; c < n; ++c) {
      const double f = y[cell * n + c] * inv;
      phi[cell * n + c] = f;
      dm += f * diameter_m[c];
    }
    d_mean[cell] = dm;
  }
}

// Every face's diffusive conductance, in loops of their own: the expressions of a face at
// a time (the same bits), but the divisions of neighbouring faces go into one vector
// instruction. The lower and upper cells of vertical face j of column i are i nz + j and the
// next one; the cells of x face f are f and f + nz. A face of area 0 gets a value nobody reads.
void PileOdeSystem::Conductances() const {
  const double shear = bulk_shear_rate_1_per_s;
  const int nzf = std::max(nz - 1, 0);
  z_conductance_.resize(static_cast<std::size_t>(nx) * nzf);
  x_conductance_.resize(static_cast<std::size_t>(std::max(nx - 1, 0)) * nz);
  if (!(diffusion && shear > 0.0)) return;
  // Offsets from data(), not &v[k]: with one cell a column (nzf 0) the vertical faces'
  // vectors are empty and indexing them is undefined (UBSan).
  for (int i = 0; i < nx && nzf > 0; ++i) {
    const double* area = z_face_area_m2.data() + static_cast<std::size_t>(i) * nzf;
    const double* gap = z_face_gap_m.data() + static_cast<std::size_t>(i) * nzf;
    const double* dm = d_mean.data() + static_cast<std::size_t>(i) * nz;
    double* g = z_conductance_.data() + static_cast<std::size_t>(i) * nzf;
    for (int j = 0; j < nzf; ++j) {
      const double dmean = 0.5 * (dm[j] + dm[j + 1]);
      g[j] =
          DiffusionConductance(mass_scale_per_m3 * area[j], diffusion_scale, shear, dmean, gap[j]);
    }
  }
  for (std::size_t f = 0; f < x_conductance_.size(); ++f) {
    const double dmean = 0.5 * (d_mean[f] + d_mean[f + static_cast<std::size_t>(nz)]);
    x_conductance_[f] = DiffusionConductance(mass_scale_per_m3 * x_face_area_m2[f], diffusion_scale,
                                             shear, dmean, dx_m);
  }
}

template <int kClasses>
void PileOdeSystem::HorizontalFaces(std::span<double> dy) const {
  const int n = kClasses > 0 ? kClasses : nc;
  const double shear = bulk_shear_rate_1_per_s;
  // x faces: diffusion and circulation (percolation is vertical only).
  for (int ix = 1; ix < nx; ++ix) {
    for (int k = 0; k < nz; ++k) {
      const int f = (ix - 1) * nz + k;
      const double area = x_face_area_m2[f];
      if (area <= 0.0) continue;
      const auto front = static_cast<std::size_t>(f);  // cell in front: same index
      const std::size_t back = front + static_cast<std::size_t>(nz);
      const bool diffuses = diffusion && shear > 0.0;
      double g = 0.0;
      if (diffuses) {
        g = x_conductance_[f];
      }
      // Towards the back.
      AddDiffusionAndFlow<kClasses>(&phi[front * n], &phi[back * n], diffuses, g,
                                    x_face_volume_flux[f], mass_scale_per_m3, &dy[front * n],
                                    &dy[back * n], n);
    }
  }
}

// The reference evaluation: any class count and pair list. Each face adds its terms into
// dy in place, vertical faces first (column by column, bottom up), then the x faces.
void PileOdeSystem::ReferenceDerivatives(std::span<const double> y, std::span<double> dy) const {
  std::fill(dy.begin(), dy.end(), 0.0);
  Concentrations<0>(y);
  Conductances();
  // Vertical faces: percolation, diffusion, circulation.
  for (int i = 0; i < nx; ++i) {
    for (int kf = 1; kf < nz; ++kf) {
      const int f = i * (nz - 1) + kf - 1;
      const double area = z_face_area_m2[f];
      if (area <= 0.0) continue;
      const auto lo = static_cast<std::size_t>(i * nz + kf - 1);  // lower cell
      const std::size_t up = lo + 1;                              // upper cell
      const double* pl = &phi[lo * nc];
      const double* pu = &phi[up * nc];
      double* dl = &dy[lo * nc];
      double* du = &dy[up * nc];
      const double scale = mass_scale_per_m3 * area;
      const double shear = bulk_shear_rate_1_per_s;
      if (percolation && shear > 0.0) {
        // Pairwise exchange: the smaller class a of the upper cell swaps places with the
        // larger class b of the lower cell (equal volumes, so each cell's total stays).
        const double q = scale * percolation_scale_m * shear;
        for (const PercolationPair& p : pairs) {
          const double r = PercolationRate(q, p.log_ratio, pu[p.a], pl[p.b]);
          du[p.a] -= r;
          dl[p.a] += r;
          dl[p.b] -= r;
          du[p.b] += r;
        }
      }
      const bool diffuses = diffusion && shear > 0.0;
      double g = 0.0;
      if (diffuses) {
        g = z_conductance_[f];
      }
      // Upward.
      AddDiffusionAndFlow<0>(pl, pu, diffuses, g, z_face_volume_flux[f], mass_scale_per_m3, dl, du,
                             nc);
    }
  }
  HorizontalFaces<0>(dy);
}

// The same terms added in the same order to every entry of dy as ReferenceDerivatives, so
// the same bits: a cell of a column is touched only by the face below it and then the face
// above it before the x faces, so its sums are carried up the column in locals (no store
// and reload between the two faces, no zero fill). The pairs are every a < b in the order
// a then b (ascending_pairs_), so the loops over a and b are that list.
template <int kClasses>
void PileOdeSystem::FixedClassDerivatives(std::span<const double> y, std::span<double> dy) const {
  constexpr int n = kClasses;
  Concentrations<n>(y);
  Conductances();
  double log_ratio[n][n] = {};
  for (const PercolationPair& p : pairs) log_ratio[p.a][p.b] = p.log_ratio;
  const double shear = bulk_shear_rate_1_per_s;
  const bool percolates = percolation && shear > 0.0;
  const bool diffuses = diffusion && shear > 0.0;
  for (int i = 0; i < nx; ++i) {
    double lower[n] = {};  // the column's bottom cell: nothing below it
    for (int kf = 1; kf < nz; ++kf) {
      double upper[n] = {};  // the face below is the first to touch the upper cell
      const int f = i * (nz - 1) + kf - 1;
      const double area = z_face_area_m2[f];
      const auto lo = static_cast<std::size_t>(i * nz + kf - 1);
      if (area > 0.0) {
        const double* pl = &phi[lo * n];
        const double* pu = &phi[(lo + 1) * n];
        const double scale = mass_scale_per_m3 * area;
        if (percolates) {
          const double q = scale * percolation_scale_m * shear;
          for (int a = 0; a < n; ++a) {
            for (int b = a + 1; b < n; ++b) {
              const double r = PercolationRate(q, log_ratio[a][b], pu[a], pl[b]);
              upper[a] -= r;
              lower[a] += r;
              lower[b] -= r;
              upper[b] += r;
            }
          }
        }
        double g = 0.0;
        if (diffuses) {
          g = z_conductance_[f];
        }
        AddDiffusionAndFlow<n>(pl, pu, diffuses, g, z_face_volume_flux[f], mass_scale_per_m3, lower,
                               upper);
      }
      for (int c = 0; c < n; ++c) {
        dy[lo * n + c] = lower[c];
        lower[c] = upper[c];
      }
    }
    const auto top = static_cast<std::size_t>(i * nz + nz - 1);
    for (int c = 0; c < n; ++c) dy[top * n + c] = lower[c];
  }
  HorizontalFaces<n>(dy);
}

}  // namespace sampleline::plant::segregation_detail
