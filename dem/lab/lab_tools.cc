#include "dem/lab/lab_tools.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace sampleline::dem {

std::vector<btVector3> Box(double x0, double x1, double y0, double y1, double z0, double z1) {
  std::vector<btVector3> pts;
  for (double x : {x0, x1}) {
    for (double y : {y0, y1}) {
      for (double z : {z0, z1}) {
        pts.emplace_back(static_cast<btScalar>(x), static_cast<btScalar>(y),
                         static_cast<btScalar>(z));
      }
    }
  }
  return pts;
}

btTransform IdentityPose() {
  btTransform t;
  t.setIdentity();
  return t;
}

namespace {

std::vector<int> ClassCounts(const plant::MaterialConfig& material, int count) {
  const std::size_t n = material.classes.size();
  std::vector<double> share(n, 0.0);
  double total = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double d = material.classes[j].diameter_m;
    share[j] = material.classes[j].mass_fraction / (d * d * d);
    total += share[j];
  }
  std::vector<int> counts(n, 0);
  std::vector<std::pair<double, std::size_t>> rest;
  int given = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double exact = count * share[j] / total;
    counts[j] = static_cast<int>(std::floor(exact));
    given += counts[j];
    rest.emplace_back(exact - counts[j], j);
  }
  std::stable_sort(rest.begin(), rest.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; given < count && i < rest.size(); ++i, ++given) {
    ++counts[rest[i].second];
  }
  return counts;
}

}  // namespace

std::vector<int> PouredClassSequence(const plant::MaterialConfig& material, int count,
                                     std::uint64_t seed) {
  const std::vector<int> counts = ClassCounts(material, count);
  std::vector<int> seq;
  for (std::size_t j = 0; j < counts.size(); ++j) {
    seq.insert(seq.end(), static_cast<std::size_t>(counts[j]), static_cast<int>(j));
  }
  std::mt19937_64 rng(seed);
  std::shuffle(seq.begin(), seq.end(), rng);
  return seq;
}

std::vector<double> ClassDiameters(const plant::MaterialConfig& material) {
  std::vector<double> out;
  for (const auto& c : material.classes) out.push_back(c.diameter_m);
  return out;
}

double CountMedianDiameter(const plant::MaterialConfig& material, int count) {
  const std::vector<int> counts = ClassCounts(material, count);
  std::vector<std::size_t> order(counts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return material.classes[a].diameter_m < material.classes[b].diameter_m;
  });
  int seen = 0;
  for (std::size_t j : order) {
    seen += counts[j];
    if (2 * seen >= count) return material.classes[j].diameter_m;
  }
  return material.classes.back().diameter_m;
}

void PourParticle(ParticleWorld& world, int class_index, std::int64_t id, double x, double y,
                  double z) {
  world.AddParticle(
      class_index, id,
      btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z)),
      btVector3(0, 0, -0.3f));
}

double RestingTop(const ParticleWorld& world) {
  double top = 0.0;
  for (int s : world.active()) {
    if (world.Velocity(s).length() < 0.05f) {
      top = std::max(top, static_cast<double>(world.Position(s).z()));
    }
  }
  return top;
}

double MaxSpeed(const ParticleWorld& world) {
  double v = 0.0;
  for (int s : world.active()) v = std::max(v, static_cast<double>(world.Velocity(s).length()));
  return v;
}

double FitSlope(const std::vector<std::array<double, 2>>& points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const auto m = static_cast<double>(points.size());
  for (const auto& p : points) {
    sx += p[0];
    sy += p[1];
    sxx += p[0] * p[0];
    sxy += p[0] * p[1];
  }
  const double den = m * sxx - sx * sx;
  if (points.size() < 2 || den == 0.0) return 0.0;
  return (m * sxy - sx * sy) / den;
}

}  // namespace sampleline::dem
