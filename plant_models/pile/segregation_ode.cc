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

// The right-hand side of the method-of-lines system, cell by cell: one numerical kernel
// whose flux terms read together (a listed exception to the size rule,
// docs/architecture.md).
// NOLINTNEXTLINE(readability-function-size)
void PileOdeSystem::Derivatives(double /*t_s*/, std::span<const double> y,
                                std::span<double> dy) const {
  const int cells = nx * nz;
  std::fill(dy.begin(), dy.end(), 0.0);
  // Concentrations from the cell's current total, so that they sum to 1 for any state:
  // then no mechanism changes a cell's total (a linear invariant, kept to round-off).
  for (int cell = 0; cell < cells; ++cell) {
    double total = 0.0;
    for (int c = 0; c < nc; ++c) total += y[cell * nc + c];
    const double inv = (occupied[cell] && total > 0.0) ? 1.0 / total : 0.0;
    double dm = 0.0;
    for (int c = 0; c < nc; ++c) {
      const double f = y[cell * nc + c] * inv;
      phi[cell * nc + c] = f;
      dm += f * diameter_m[c];
    }
    d_mean[cell] = dm;
  }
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
          const double r = q * p.log_ratio * pu[p.a] * pl[p.b];
          du[p.a] -= r;
          dl[p.a] += r;
          dl[p.b] -= r;
          du[p.b] += r;
        }
      }
      if (diffusion && shear > 0.0) {
        const double dmean = 0.5 * (d_mean[lo] + d_mean[up]);
        const double g = scale * diffusion_scale * shear * dmean * dmean / z_face_gap_m[f];
        for (int c = 0; c < nc; ++c) {
          const double r = g * (pl[c] - pu[c]);  // upward
          dl[c] -= r;
          du[c] += r;
        }
      }
      const double qz = z_face_volume_flux[f];
      if (qz != 0.0) {
        const double* src = qz > 0.0 ? pl : pu;  // upwind
        const double flow = mass_scale_per_m3 * qz;
        for (int c = 0; c < nc; ++c) {
          const double r = flow * src[c];
          dl[c] -= r;
          du[c] += r;
        }
      }
    }
  }
  // x faces: diffusion and circulation (percolation is vertical only).
  for (int ix = 1; ix < nx; ++ix) {
    for (int k = 0; k < nz; ++k) {
      const int f = (ix - 1) * nz + k;
      const double area = x_face_area_m2[f];
      if (area <= 0.0) continue;
      const auto front = static_cast<std::size_t>(f);  // cell in front: same index
      const std::size_t back = front + static_cast<std::size_t>(nz);
      const double* pf = &phi[front * nc];
      const double* pb = &phi[back * nc];
      double* df = &dy[front * nc];
      double* db = &dy[back * nc];
      const double shear = bulk_shear_rate_1_per_s;
      if (diffusion && shear > 0.0) {
        const double dmean = 0.5 * (d_mean[front] + d_mean[back]);
        const double g = mass_scale_per_m3 * area * diffusion_scale * shear * dmean * dmean / dx_m;
        for (int c = 0; c < nc; ++c) {
          const double r = g * (pf[c] - pb[c]);  // towards the back
          df[c] -= r;
          db[c] += r;
        }
      }
      const double qx = x_face_volume_flux[f];
      if (qx != 0.0) {
        const double* src = qx > 0.0 ? pf : pb;
        const double flow = mass_scale_per_m3 * qx;
        for (int c = 0; c < nc; ++c) {
          const double r = flow * src[c];
          df[c] -= r;
          db[c] += r;
        }
      }
    }
  }
}

}  // namespace sampleline::plant::segregation_detail
