#pragma once

// Requests for the particle stage's tests and benchmark: a cutter crossing a steady,
// well-mixed falling stream at constant speed (leading edge enters the stream at t = 1 s).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "plant_models/config.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::dem::testing {

struct PassSpec {
  plant::CutterKind kind = plant::CutterKind::kVezinRotary;
  double aperture_m = 0.060;
  double edge_angle_deg = 70.0;
  double inclination_deg = 70.0;  // The study: the vezin's alpha
  double lip_width_m = 0.008;     // assumed, as VezinConfig::lip_width_m
  double speed_m_per_s = 0.45;
  double stream_width_m = 0.04;
  double stream_depth_m = 0.04;
  double flow_kg_per_s = 0.21;
  double drop_height_m = 0.3;  // vezin feed: a 2.25 kg primary increment over ~10.8 s
  std::uint64_t seed = 1;
  int increment = 0;
  plant::MaterialConfig material;
};

/// Mass fractions that give every class the same expected particle count (m ~ d^3).
inline plant::MaterialConfig EqualCountMaterial() {
  plant::MaterialConfig m;
  double total = 0.0;
  for (const auto& c : m.classes) total += std::pow(c.diameter_m, 3);
  for (auto& c : m.classes) c.mass_fraction = std::pow(c.diameter_m, 3) / total;
  return m;
}

inline plant::CutterPassRequest MakePass(const PassSpec& spec) {
  plant::CutterPassRequest r;
  r.increment = spec.increment;
  r.seed = spec.seed;
  r.material = spec.material;
  r.geometry.kind = spec.kind;
  r.geometry.aperture_m = spec.aperture_m;
  r.geometry.edge_angle_rad = plant::DegToRad(spec.edge_angle_deg);
  r.geometry.inclination_rad = plant::DegToRad(spec.inclination_deg);
  r.geometry.blade_height_m = 0.05;
  // config.h: the effective cutting radius A / (2 sin 18 deg) is the stream's inner edge.
  r.geometry.inner_radius_m = 0.060 / (2.0 * std::sin(std::numbers::pi / 10.0));
  r.geometry.centre_radius_m = r.geometry.inner_radius_m + 0.5 * spec.stream_depth_m;
  r.geometry.lip_width_m = spec.lip_width_m;
  r.stream.start_m = 0.0;
  r.stream.width_m = spec.stream_width_m;
  r.stream.depth_m = spec.stream_depth_m;
  r.stream.drop_height_m = spec.drop_height_m;
  // As the line times it (vezin.h): the window opens when the leading lip's outer edge
  // meets the stream and closes when the trailing lip's leaves it.
  const bool rotary = spec.kind == plant::CutterKind::kVezinRotary;
  const double r_c = r.geometry.centre_radius_m;  // the path coordinate's radius
  const double lip =
      rotary ? r_c * std::atan2(spec.lip_width_m, r.geometry.inner_radius_m) : spec.lip_width_m;
  const double opening = rotary ? r_c * r.geometry.sector_angle_rad() : spec.aperture_m;
  const double t_in = 1.0;
  r.window_start_s = t_in - lip / spec.speed_m_per_s;
  r.window_end_s = t_in + (opening + spec.stream_width_m + lip) / spec.speed_m_per_s;
  for (double t = t_in - 0.2; t <= r.window_end_s + 0.2; t += 0.01) {
    r.motion.push_back({t, r.stream.start_m + spec.speed_m_per_s * (t - t_in), spec.speed_m_per_s});
  }
  plant::StreamSegment seg;
  seg.t0_s = 0.0;
  seg.t1_s = r.window_end_s + 1.0;
  for (const auto& c : spec.material.classes)
    seg.flow_kg_per_s.push_back(spec.flow_kg_per_s * c.mass_fraction);
  r.stream.segments.push_back(seg);
  return r;
}

}  // namespace sampleline::dem::testing
