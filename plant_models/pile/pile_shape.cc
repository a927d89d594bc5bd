#include "plant_models/pile/pile_shape.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ShapeBurden: " + what);
}

// Largest root of a monotone increasing f on [0, hi] with f(0) < 0 < f(hi), by bisection
// (robust, and the pile is laid once per cycle).
template <typename F>
double Bisect(F f, double hi) {
  double lo = 0.0;
  while (f(hi) < 0.0) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Cross-section (per tan phi) of a cone of base radius r at distance u from its axis.
double ConeSection(double r, double u) {
  if (u <= 0.0) return r * r;
  if (u >= r) return 0.0;
  const double y = std::sqrt(r * r - u * u);
  return r * y - 0.5 * u * u * std::log((r + y) / (r - y));
}

}  // namespace

BurdenShape ShapeBurden(double volume_m3, double repose_angle_rad, double belt_speed_m_per_s,
                        double discharge_duration_s, double belt_width_m, int columns) {
  Require(volume_m3 > 0.0, "volume must be > 0, got " + std::to_string(volume_m3));
  Require(repose_angle_rad > 0.0 && repose_angle_rad < std::numbers::pi / 2,
          "angle of repose must be in (0, 90) deg");
  Require(belt_speed_m_per_s >= 0.0 && discharge_duration_s >= 0.0,
          "belt speed and discharge duration must be >= 0");
  Require(belt_width_m > 0.0, "belt width must be > 0");
  Require(columns > 0, "columns must be > 0");
  const double tan_phi = std::tan(repose_angle_rad);
  BurdenShape s;
  s.ridge_m = belt_speed_m_per_s * discharge_duration_s;
  const double l = s.ridge_m;
  const double r = Bisect(
      [&](double x) {
        return std::numbers::pi / 3.0 * tan_phi * x * x * x + tan_phi * x * x * l - volume_m3;
      },
      1.0);
  // Section per unit length, as a function of x from the front.
  std::function<double(double)> section;
  if (2.0 * r <= belt_width_m) {
    s.radius_m = r;
    s.height_m = r * tan_phi;
    s.length_m = 2.0 * r + l;
    s.front_offset_m = r + l;
    section = [r, l](double x) {
      if (x < r) return ConeSection(r, r - x);
      if (x <= r + l) return r * r;
      return ConeSection(r, x - r - l);
    };
  } else {
    s.full_width = true;
    const double area = volume_m3 / belt_width_m;
    const double h = Bisect([&](double x) { return x * (l + x / tan_phi) - area; }, 1.0);
    const double foot = h / tan_phi;
    s.height_m = h;
    s.length_m = l + 2.0 * foot;
    s.front_offset_m = l + foot;
    section = [foot, l, h](double x) {
      if (x < foot) return h * x / foot;
      if (x <= foot + l) return h;
      return std::max(0.0, h * (2.0 * foot + l - x) / foot);
    };
  }
  // Composite Simpson per column; the kinks at r and r + l fall inside columns, where the
  // section is continuous, so the error is small and the normalisation makes it sum to 1.
  constexpr int kPanels = 32;  // even
  const double dx = s.length_m / columns;
  s.column_fraction.assign(columns, 0.0);
  double total = 0.0;
  for (int i = 0; i < columns; ++i) {
    const double x0 = i * dx;
    const double h = dx / kPanels;
    double acc = section(x0) + section(x0 + dx);
    for (int k = 1; k < kPanels; ++k) acc += (k % 2 ? 4.0 : 2.0) * section(x0 + k * h);
    s.column_fraction[i] = acc * h / 3.0;
    total += s.column_fraction[i];
  }
  for (double& f : s.column_fraction) f /= total;
  return s;
}

std::vector<PerClass> DistributeColumns(const BurdenShape& shape, const PerClass& mass_kg) {
  const std::size_t n = shape.column_fraction.size();
  std::vector<PerClass> columns(n, PerClass(mass_kg.size(), 0.0));
  for (std::size_t j = 0; j < mass_kg.size(); ++j) {
    double placed = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      columns[i][j] = mass_kg[j] * shape.column_fraction[i];
      placed += columns[i][j];
    }
    columns[n - 1][j] = std::max(0.0, mass_kg[j] - placed);
  }
  return columns;
}

}  // namespace sampleline::plant
