#include "dem/cutter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sampleline::dem {

MotionPath::MotionPath(const std::vector<plant::MotionSample>& samples) : samples_(samples) {
  if (samples_.empty()) throw std::invalid_argument("cutter motion: no samples");
  for (std::size_t i = 1; i < samples_.size(); ++i) {
    if (!(samples_[i].t_s > samples_[i - 1].t_s)) {
      throw std::invalid_argument("cutter motion: sample times must increase (sample " +
                                  std::to_string(i) + ")");
    }
  }
}

double MotionPath::Position(double t) const {
  if (t <= samples_.front().t_s) {
    return samples_.front().position_m +
           samples_.front().speed_m_per_s * (t - samples_.front().t_s);
  }
  if (t >= samples_.back().t_s) {
    return samples_.back().position_m + samples_.back().speed_m_per_s * (t - samples_.back().t_s);
  }
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                             [](double x, const plant::MotionSample& m) { return x < m.t_s; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double f = (t - a.t_s) / (b.t_s - a.t_s);
  return a.position_m + f * (b.position_m - a.position_m);
}

double MotionPath::Speed(double t) const {
  if (t <= samples_.front().t_s) return samples_.front().speed_m_per_s;
  if (t >= samples_.back().t_s) return samples_.back().speed_m_per_s;
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                             [](double x, const plant::MotionSample& m) { return x < m.t_s; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double f = (t - a.t_s) / (b.t_s - a.t_s);
  return a.speed_m_per_s + f * (b.speed_m_per_s - a.speed_m_per_s);
}

CutterModel::CutterModel(const plant::CutterGeometry& geometry, double slot_half_length_m)
    : geometry_(geometry), half_length_m_(slot_half_length_m) {
  const double a = geometry.aperture_m;
  const double h = geometry.blade_height_m;
  const double gamma = geometry.edge_angle_rad;
  const double alpha = geometry.inclination_rad;
  const double lip_width_m = geometry.lip_width_m;
  if (!(a > 0.0) || !(h > 0.0) || !(lip_width_m > 0.0) || !(slot_half_length_m > 0.0)) {
    throw std::invalid_argument(
        "cutter geometry: aperture, blade height, lip width and slot length must be > 0 (got "
        "aperture " +
        std::to_string(a) + " m, blade height " + std::to_string(h) + " m, lip width " +
        std::to_string(lip_width_m) + " m)");
  }
  if (!(gamma > 0.0) || !(gamma < 0.5 * std::numbers::pi)) {
    throw std::invalid_argument("cutter geometry: edge angle must be in (0, 90) deg, got " +
                                std::to_string(gamma * 180.0 / std::numbers::pi) + " deg");
  }
  if (!(alpha > 0.0) || !(alpha <= 0.5 * std::numbers::pi)) {
    throw std::invalid_argument("cutter geometry: chute inclination must be in (0, 90] deg, got " +
                                std::to_string(alpha * 180.0 / std::numbers::pi) + " deg");
  }
  if (geometry.kind == plant::CutterKind::kVezinRotary) {
    if (!(geometry.centre_radius_m > slot_half_length_m)) {
      throw std::invalid_argument(
          "cutter geometry: the stream centre's radius must exceed the half length of the lips (" +
          std::to_string(geometry.centre_radius_m) + " m vs " + std::to_string(slot_half_length_m) +
          " m)");
    }
    // The one sector formula (cutter_pass.h): A is the opening at the stream's inner edge.
    beta_rad_ = geometry.sector_angle_rad();
    if (!(geometry.inner_radius_m > 0.0) || !std::isfinite(beta_rad_)) {
      throw std::invalid_argument(
          "cutter geometry: the aperture must be narrower than the diameter of the stream's "
          "inner edge (aperture " +
          std::to_string(a) + " m, inner radius " + std::to_string(geometry.inner_radius_m) +
          " m)");
    }
  }
  const double w = lip_width_m;
  const double drop = w * std::tan(gamma);
  // Cross-section (u ahead of the knife edge, away from the aperture; z) of one lip.
  std::vector<std::array<double, 2>> section = {{0.0, 0.0}, {0.0, -h}};
  if (drop < h * (1.0 - 1e-6)) {
    section.push_back({w, -drop});
    section.push_back({w, -h});
  } else {
    section.push_back({h / std::tan(gamma), -h});  // the bevel reaches the lip bottom
  }
  const double lo = -slot_half_length_m;
  const double hi = slot_half_length_m;
  for (int lip = 0; lip < 2; ++lip) {
    auto& pts = lips_[static_cast<std::size_t>(lip)];
    for (const auto& [u, z] : section) {
      for (double along : {lo, hi}) {
        if (geometry.kind == plant::CutterKind::kVezinRotary) {
          const double r = geometry.centre_radius_m + along;
          if (lip == 0) {
            pts.emplace_back(static_cast<btScalar>(r), static_cast<btScalar>(u),
                             static_cast<btScalar>(z));
          } else {
            // Ray at -beta, bevel behind it (-u along the tangential direction).
            const double c = std::cos(beta_rad_);
            const double s = std::sin(beta_rad_);
            pts.emplace_back(static_cast<btScalar>(r * c - u * s),
                             static_cast<btScalar>(-r * s - u * c), static_cast<btScalar>(z));
          }
        } else {
          const double x = lip == 0 ? u : -a - u;
          pts.emplace_back(static_cast<btScalar>(x), static_cast<btScalar>(along),
                           static_cast<btScalar>(z));
        }
      }
    }
  }
  BuildChute(lip_width_m);
}

btTransform CutterModel::Pose(double s) const {
  btTransform t;
  t.setIdentity();
  if (geometry_.kind == plant::CutterKind::kVezinRotary) {
    t.setRotation(
        btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(s / geometry_.centre_radius_m)));
  } else {
    t.setOrigin(btVector3(static_cast<btScalar>(s), 0, 0));
  }
  return t;
}

void CutterModel::FrameVelocity(double v, btVector3* linear, btVector3* angular) const {
  if (geometry_.kind == plant::CutterKind::kVezinRotary) {
    *linear = btVector3(0, 0, 0);
    *angular = btVector3(0, 0, static_cast<btScalar>(v / geometry_.centre_radius_m));
  } else {
    *linear = btVector3(static_cast<btScalar>(v), 0, 0);
    *angular = btVector3(0, 0, 0);
  }
}

btVector3 CutterModel::VelocityAt(const btVector3& p, double /*s*/, double v) const {
  if (geometry_.kind == plant::CutterKind::kVezinRotary) {
    const auto omega = static_cast<btScalar>(v / geometry_.centre_radius_m);
    return btVector3(0, 0, omega).cross(btVector3(p.x(), p.y(), 0));
  }
  return btVector3(static_cast<btScalar>(v), 0, 0);
}

void CutterModel::BuildChute(double lip_width_m) {
  // The sample chute under the throat: a floor plate whose top starts at the lip bottom at
  // the slot's inner end and descends along the slot at alpha (rotary: radially outward).
  // It is resolved down to one blade height below the lips: a particle below that has left
  // the cutter (after a rebound at e = 0.3 it rises at most 0.09 of its fall, so it cannot
  // climb back through the throat). A steep chute is cut there, beyond it the particle
  // falls freely to the sample.
  const double h = geometry_.blade_height_m;
  const double slope = std::tan(geometry_.inclination_rad);
  const double length = 2.0 * half_length_m_;
  const double drop = std::min(h, length * slope);
  const double run = slope > 0.0 ? std::min(length, drop / slope) : length;
  const double thickness = 0.005;
  chute_exit_z_m_ = -h - drop;
  const double lo = -half_length_m_;
  const double ends[2] = {lo, lo + run};
  const double tops[2] = {-h, -h - drop};
  // Across the slot the plate reaches under both lips (their bevelled tops included).
  for (int e = 0; e < 2; ++e) {
    for (double z : {tops[e], tops[e] - thickness}) {
      if (geometry_.kind == plant::CutterKind::kVezinRotary) {
        const double r = geometry_.centre_radius_m + ends[e];
        for (double angle : {std::atan2(lip_width_m, r), -beta_rad_ - std::atan2(lip_width_m, r)}) {
          chute_.emplace_back(static_cast<btScalar>(r * std::cos(angle)),
                              static_cast<btScalar>(r * std::sin(angle)), static_cast<btScalar>(z));
        }
      } else {
        for (double x : {lip_width_m, -geometry_.aperture_m - lip_width_m}) {
          chute_.emplace_back(static_cast<btScalar>(x), static_cast<btScalar>(ends[e]),
                              static_cast<btScalar>(z));
        }
      }
    }
  }
}

bool CutterModel::InThroat(const btVector3& local) const {
  if (geometry_.kind == plant::CutterKind::kVezinRotary) {
    const double r = std::hypot(static_cast<double>(local.x()), static_cast<double>(local.y()));
    const double c = geometry_.centre_radius_m;
    if (r < c - half_length_m_ || r > c + half_length_m_) return false;
    const double angle = std::atan2(static_cast<double>(local.y()), static_cast<double>(local.x()));
    return angle < 0.0 && angle > -beta_rad_;
  }
  const auto x = static_cast<double>(local.x());
  const auto y = static_cast<double>(local.y());
  return x < 0.0 && x > -geometry_.aperture_m && std::fabs(y) <= half_length_m_;
}

double CutterModel::OpeningAt(double offset_m) const {
  return geometry_.OpeningAt(geometry_.centre_radius_m + offset_m);
}

btVector3 CutterModel::StreamPoint(double s, double q, double z) const {
  if (geometry_.kind == plant::CutterKind::kVezinRotary) {
    const double c = geometry_.centre_radius_m;
    const double angle = s / c;
    return btVector3(static_cast<btScalar>((c + q) * std::cos(angle)),
                     static_cast<btScalar>((c + q) * std::sin(angle)), static_cast<btScalar>(z));
  }
  return btVector3(static_cast<btScalar>(s), static_cast<btScalar>(q), static_cast<btScalar>(z));
}

}  // namespace sampleline::dem
