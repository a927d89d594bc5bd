#include "plant_models/pile/segregation_circulation.h"

#include <cmath>
#include <cstddef>
#include <numbers>

namespace sampleline::plant::segregation_detail {

void BuildCirculation(PileOdeSystem& s, const std::vector<double>& layer_z_m, int nx, int nz,
                      int first_flowing, double shear_speed_1_per_s) {
  std::vector<double> psi(static_cast<std::size_t>(nx + 1) * (nz + 1), 0.0);
  auto at = [&](int ix, int kb) -> double& { return psi[ix * (nz + 1) + kb]; };
  std::vector<double> q(nz, 0.0);
  for (int ix = 1; ix < nx; ++ix) {
    const double* z0 = &layer_z_m[static_cast<std::size_t>(ix - 1) * (nz + 1)];
    const double* z1 = &layer_z_m[static_cast<std::size_t>(ix) * (nz + 1)];
    auto z = [&](int kb) { return 0.5 * (z0[kb] + z1[kb]); };  // face's boundary heights
    const double base_m = z(first_flowing);
    const double depth_m = z(nz) - base_m;
    if (depth_m <= 0.0) continue;
    const double surface_m_per_s =
        shear_speed_1_per_s * depth_m * std::sin(std::numbers::pi * static_cast<double>(ix) / nx);
    double forward_m3_per_s = 0.0;
    double return_area_m2 = 0.0;
    for (int k = 0; k < nz; ++k) {
      const double area = s.x_face_area_m2[(ix - 1) * nz + k];
      if (k >= first_flowing) {
        const double mid_m = 0.5 * (z(k) + z(k + 1));
        q[k] = -surface_m_per_s * (mid_m - base_m) / depth_m * area;
        forward_m3_per_s -= q[k];
      } else {
        return_area_m2 += area;
      }
    }
    if (return_area_m2 <= 0.0) continue;
    double cumulative = 0.0;
    for (int k = 0; k < nz - 1; ++k) {
      if (k < first_flowing)
        q[k] = forward_m3_per_s * s.x_face_area_m2[(ix - 1) * nz + k] / return_area_m2;
      cumulative += q[k];
      at(ix, k + 1) = cumulative;
    }
    // at(ix, nz) stays 0: no net flux through the face (the top layer closes it).
  }
  for (int ix = 1; ix < nx; ++ix) {
    for (int k = 0; k < nz; ++k) {
      s.x_face_volume_flux[(ix - 1) * nz + k] = at(ix, k + 1) - at(ix, k);
    }
  }
  for (int i = 0; i < nx; ++i) {
    for (int kf = 1; kf < nz; ++kf) {
      // Upward flux through the face under layer kf of column i: what enters the lower
      // cells through x face i minus what leaves through x face i + 1.
      s.z_face_volume_flux[i * (nz - 1) + kf - 1] = at(i, kf) - at(i + 1, kf);
    }
  }
}

}  // namespace sampleline::plant::segregation_detail
