#include "dem/lab/belt_transfer_discharge.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>

namespace sampleline::dem {

DischargeCounter::DischargeCounter(int classes, double plane_x_m, double bin_s)
    : classes_(classes), plane_x_m_(plane_x_m), bin_s_(bin_s) {
  if (classes <= 0 || !(bin_s > 0.0)) {
    throw std::invalid_argument("DischargeCounter: need classes > 0 and bin_s > 0");
  }
}

void DischargeCounter::Observe(const ParticleWorld& world, double t_s) {
  for (int slot : world.active()) {
    const Particle& p = world.particle(slot);
    if (static_cast<double>(world.Position(slot).x()) > plane_x_m_ && !counted_.count(p.id)) {
      Count(p.id, p.class_index, p.mass_kg, t_s);
    }
  }
}

void DischargeCounter::Count(std::int64_t id, int class_index, double mass_kg, double t_s) {
  if (class_index < 0 || class_index >= classes_) {
    throw std::invalid_argument("DischargeCounter: class index out of range");
  }
  if (!counted_.insert(id).second) return;
  crossings_.push_back({class_index, mass_kg, t_s});
}

std::vector<std::vector<double>> DischargeCounter::BinnedMass() const {
  if (crossings_.empty()) return {};
  double first = crossings_.front().t_s;
  for (const Crossing& c : crossings_) first = std::min(first, c.t_s);
  std::vector<std::vector<double>> bins;
  for (const Crossing& c : crossings_) {
    const auto b = static_cast<std::size_t>(std::floor((c.t_s - first) / bin_s_));
    if (bins.size() <= b)
      bins.resize(b + 1, std::vector<double>(static_cast<std::size_t>(classes_), 0.0));
    bins[b][static_cast<std::size_t>(c.class_index)] += c.mass_kg;
  }
  return bins;
}

std::vector<double> DischargeCounter::Total() const {
  std::vector<double> total(static_cast<std::size_t>(classes_), 0.0);
  for (const Crossing& c : crossings_) total[static_cast<std::size_t>(c.class_index)] += c.mass_kg;
  return total;
}

void DischargeCounter::WriteRows(std::ostream& out, std::int64_t seed,
                                 const std::vector<double>& diameters_m) const {
  if (diameters_m.size() != static_cast<std::size_t>(classes_)) {
    throw std::invalid_argument("DischargeCounter::WriteRows: one diameter per class");
  }
  const auto bins = BinnedMass();
  out << std::setprecision(12);
  for (std::size_t b = 0; b < bins.size(); ++b) {
    for (std::size_t c = 0; c < bins[b].size(); ++c) {
      out << seed << "," << static_cast<double>(b) * bin_s_ << ","
          << static_cast<double>(b + 1) * bin_s_ << "," << c << "," << diameters_m[c] << ","
          << bins[b][c] << "\n";
    }
  }
}

void WriteDischargeHeader(std::ostream& out) {
  out << "seed,bin_start_s,bin_end_s,class,diameter_m,mass_kg\n";
}

}  // namespace sampleline::dem
