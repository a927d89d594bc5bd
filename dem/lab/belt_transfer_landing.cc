#include "dem/lab/belt_transfer_landing.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include "plant_models/config.h"

namespace sampleline::dem {
namespace {

const char* FateName(TransferLanding::Fate fate) {
  switch (fate) {
    case TransferLanding::Fate::kOnBelt2:
      return "on_belt_2";
    case TransferLanding::Fate::kSplashed:
      return "splashed";
    case TransferLanding::Fate::kSpilled:
      return "spilled";
  }
  return "?";
}

}  // namespace

TransferLandingRecorder::TransferLandingRecorder(double v1_m_per_s, double v2_m_per_s,
                                                 double drop_height_m)
    : v1_(v1_m_per_s), v2_(v2_m_per_s) {
  if (!(v1_m_per_s > 0.0 && v2_m_per_s > 0.0 && drop_height_m > 0.0)) {
    throw std::invalid_argument("transfer landing: belt speeds and drop height must be > 0");
  }
  fall_s_ = std::sqrt(2.0 * drop_height_m / plant::kGravityMPerS2);
}

void TransferLandingRecorder::Start(const ParticleWorld& world, double t_s) {
  t0_ = t_s;
  start_.clear();
  for (int s : world.active()) {
    const Particle& p = world.particle(s);
    const btVector3 x = world.Position(s);
    start_[p.id] = {p.class_index, static_cast<double>(x.x()), static_cast<double>(x.z())};
  }
}

double TransferLandingRecorder::RigidLanding(double x1_m, double elapsed_s) const {
  return (v2_ / v1_) * x1_m + v1_ * fall_s_ + v2_ * (elapsed_s - fall_s_);
}

std::vector<TransferLanding> TransferLandingRecorder::Finish(
    const ParticleWorld& world, double t_s, double belt_2_top_z,
    const std::vector<int>& splashed) const {
  std::map<std::int64_t, TransferLanding> found;
  for (int s : world.active()) {
    const Particle& p = world.particle(s);
    const auto it = start_.find(p.id);
    if (it == start_.end()) continue;  // not on belt 1 when the transfer started
    const btVector3 x = world.Position(s);
    TransferLanding l;
    l.id = p.id;
    l.class_index = p.class_index;
    l.x1_m = it->second.x1_m;
    l.z1_m = it->second.z1_m;
    l.x2_m = static_cast<double>(x.x());
    l.z2_m = static_cast<double>(x.z()) - belt_2_top_z;
    l.displacement_m = l.x2_m - RigidLanding(l.x1_m, t_s - t0_);
    l.fate = std::binary_search(splashed.begin(), splashed.end(), s)
                 ? TransferLanding::Fate::kSplashed
                 : TransferLanding::Fate::kOnBelt2;
    found[p.id] = l;
  }
  std::vector<TransferLanding> out;
  out.reserve(start_.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [id, s] : start_) {
    const auto it = found.find(id);
    if (it != found.end()) {
      out.push_back(it->second);
      continue;
    }
    TransferLanding l;
    l.id = id;
    l.class_index = s.class_index;
    l.x1_m = s.x1_m;
    l.z1_m = s.z1_m;
    l.x2_m = l.z2_m = l.displacement_m = nan;
    l.fate = TransferLanding::Fate::kSpilled;
    out.push_back(l);
  }
  return out;
}

void WriteLandingHeader(std::ostream& out) {
  out << "seed,id,class,diameter_m,x1_m,z1_m,x2_m,z2_m,displacement_m,fate\n";
}

void WriteLandingRows(std::ostream& out, std::uint64_t seed,
                      const std::vector<TransferLanding>& landings,
                      const std::vector<double>& diameters_m) {
  out << std::setprecision(9);
  for (const TransferLanding& l : landings) {
    out << seed << "," << l.id << "," << l.class_index << ","
        << diameters_m.at(static_cast<std::size_t>(l.class_index)) << "," << l.x1_m << "," << l.z1_m
        << "," << l.x2_m << "," << l.z2_m << "," << l.displacement_m << "," << FateName(l.fate)
        << "\n";
  }
}

}  // namespace sampleline::dem
