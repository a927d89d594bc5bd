// The pile's right-hand side (plant_models/pile/segregation_ode.h): the kernels with the
// class count fixed at compile time give the reference evaluation's bits, so a run's results
// do not depend on which one ran.

#include "plant_models/pile/segregation_ode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

namespace sampleline::plant::segregation_detail {
namespace {

// A system of nx x nz cells with random geometry and rates: face areas with some zero
// (skipped faces), circulation fluxes of both signs and some zero, some empty cells.
PileOdeSystem RandomSystem(int nx, int nz, std::vector<double> diameters_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PileOdeSystem s;
  s.nx = nx;
  s.nz = nz;
  s.nc = static_cast<int>(diameters_m.size());
  s.SetDiameters(std::move(diameters_m));
  const int cells = nx * nz;
  s.occupied.assign(static_cast<std::size_t>(cells), 1);
  for (int cell = 0; cell < cells; ++cell) s.occupied[cell] = unit(rng) < 0.1 ? 0 : 1;
  auto face_area = [&] { return unit(rng) < 0.1 ? 0.0 : 1e-4 * unit(rng); };
  auto flux = [&] {
    const double u = unit(rng);
    return u < 0.2 ? 0.0 : 1e-6 * (u - 0.6);
  };
  for (int f = 0; f < nx * (nz - 1); ++f) {
    s.z_face_area_m2.push_back(face_area());
    s.z_face_gap_m.push_back(0.005 + 0.01 * unit(rng));
    s.z_face_volume_flux.push_back(flux());
  }
  for (int f = 0; f < (nx - 1) * nz; ++f) {
    s.x_face_area_m2.push_back(face_area());
    s.x_face_volume_flux.push_back(flux());
  }
  s.dx_m = 0.02;
  s.mass_scale_per_m3 = 1.7e6;
  s.percolation_scale_m = 3e-3;
  s.diffusion_scale = 0.04;
  s.bulk_shear_rate_1_per_s = 2.5;
  s.phi.assign(static_cast<std::size_t>(cells * s.nc), 0.0);
  s.d_mean.assign(static_cast<std::size_t>(cells), 0.0);
  return s;
}

std::vector<double> RandomState(const PileOdeSystem& s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> y(static_cast<std::size_t>(s.state_size()));
  for (double& v : y) v = unit(rng) < 0.05 ? 0.0 : 2.0 * unit(rng);
  return y;
}

// Bit for bit: memcmp, so that -0 and +0 differ too.
void ExpectSameBits(const PileOdeSystem& s, const std::vector<double>& y) {
  std::vector<double> fast(y.size(), 7.0);  // garbage: every entry must be written
  std::vector<double> reference(y.size(), -3.0);
  s.Derivatives(0.0, y, fast);
  s.ReferenceDerivatives(y, reference);
  EXPECT_EQ(std::memcmp(fast.data(), reference.data(), fast.size() * sizeof(double)), 0);
  std::size_t differing = 0;
  for (std::size_t j = 0; j < y.size(); ++j) differing += fast[j] != reference[j] ? 1 : 0;
  EXPECT_EQ(differing, 0u) << "of " << y.size();
}

TEST(PileOdeKernel, FiveClassesGiveTheReferenceBits) {
  std::mt19937_64 rng(11);
  // The plant's five classes (docs/plant.md), the default 40 x 10 grid and smaller ones.
  for (const auto& [nx, nz] :
       {std::pair{40, 10}, std::pair{3, 2}, std::pair{1, 4}, std::pair{5, 1}}) {
    const PileOdeSystem s = RandomSystem(nx, nz, {2.5e-3, 6.3e-3, 10e-3, 13.3e-3, 15e-3}, rng);
    for (int draw = 0; draw < 5; ++draw) ExpectSameBits(s, RandomState(s, rng));
  }
}

TEST(PileOdeKernel, EveryFixedClassCountGivesTheReferenceBits) {
  std::mt19937_64 rng(12);
  for (int classes = 2; classes <= 6; ++classes) {
    std::vector<double> d;
    for (int c = 0; c < classes; ++c) d.push_back(1e-3 * (1.0 + 2.0 * c));
    const PileOdeSystem s = RandomSystem(7, 6, d, rng);
    ASSERT_EQ(s.pairs.size(), static_cast<std::size_t>(classes * (classes - 1) / 2));
    for (int draw = 0; draw < 3; ++draw) ExpectSameBits(s, RandomState(s, rng));
  }
}

TEST(PileOdeKernel, MechanismsSwitchedOffGiveTheReferenceBits) {
  std::mt19937_64 rng(13);
  PileOdeSystem s = RandomSystem(6, 5, {1e-3, 2e-3, 4e-3}, rng);
  for (int mask = 0; mask < 4; ++mask) {
    s.percolation = (mask & 1) != 0;
    s.diffusion = (mask & 2) != 0;
    ExpectSameBits(s, RandomState(s, rng));
  }
  s.bulk_shear_rate_1_per_s = 0.0;  // circulation only
  ExpectSameBits(s, RandomState(s, rng));
}

TEST(PileOdeKernel, UnorderedOrEqualDiametersTakeTheReferencePath) {
  std::mt19937_64 rng(14);
  // Descending and repeated diameters: the pair list is not every a < b, and still exact.
  for (const std::vector<double>& d :
       {std::vector<double>{4e-3, 2e-3, 1e-3}, std::vector<double>{1e-3, 1e-3, 3e-3, 5e-3},
        std::vector<double>{1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3, 7e-3}}) {
    const PileOdeSystem s = RandomSystem(4, 3, d, rng);
    ExpectSameBits(s, RandomState(s, rng));
  }
}

// Between occupied cells, percolation and diffusion keep each cell's total: percolation
// swaps equal volumes, and diffusion's class fluxes sum to g (1 - 1) = 0 (the concentrations
// of each cell sum to 1). So each cell's rates sum to 0 up to rounding.
TEST(PileOdeKernel, CellTotalsDoNotChange) {
  std::mt19937_64 rng(15);
  PileOdeSystem s = RandomSystem(8, 6, {2.5e-3, 6.3e-3, 10e-3, 13.3e-3, 15e-3}, rng);
  std::fill(s.occupied.begin(), s.occupied.end(), 1);
  std::fill(s.z_face_volume_flux.begin(), s.z_face_volume_flux.end(), 0.0);
  std::fill(s.x_face_volume_flux.begin(), s.x_face_volume_flux.end(), 0.0);
  std::vector<double> y = RandomState(s, rng);
  for (double& v : y) v += 0.1;  // every cell holds every class
  std::vector<double> dy(y.size());
  s.Derivatives(0.0, y, dy);
  double largest = 0.0;
  for (double v : dy) largest = std::max(largest, std::abs(v));
  ASSERT_GT(largest, 0.0);
  for (int cell = 0; cell < s.nx * s.nz; ++cell) {
    double sum = 0.0;
    for (int c = 0; c < s.nc; ++c) sum += dy[cell * s.nc + c];
    EXPECT_NEAR(sum, 0.0, 1e-12 * largest) << "cell " << cell;
  }
}

}  // namespace
}  // namespace sampleline::plant::segregation_detail
