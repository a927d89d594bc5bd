#include "dem/stream_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "dem/contact_law.h"
#include "dem/head_pulley_discharge.h"

namespace sampleline::dem {

double SliceDepth(const plant::StreamDescription& stream, double slice_depth_m) {
  const double depth = stream.depth_m > 0.0 ? stream.depth_m : stream.width_m;
  return std::min(slice_depth_m > 0.0 ? slice_depth_m : depth, depth);
}

InjectionState StateAbove(const StreamParticle& p, double height_m) {
  const double g = kGravityMPerS2;
  // Back in time from the crossing: z(-tau) = -v_z tau - g tau^2 / 2 = height.
  const double vz = p.v_z_m_per_s;
  const double apex = vz * vz / (2.0 * g);
  const double h = std::min(height_m, apex);
  const double tau = (-vz - std::sqrt(std::max(0.0, vz * vz - 2.0 * g * h))) / g;
  InjectionState s;
  s.lead_s = tau;
  s.s_m = p.s_m - p.v_s_m_per_s * tau;
  s.q_m = p.q_m - p.v_q_m_per_s * tau;
  s.z_m = h;
  s.v_s_m_per_s = p.v_s_m_per_s;
  s.v_q_m_per_s = p.v_q_m_per_s;
  s.v_z_m_per_s = vz + g * tau;
  return s;
}

namespace {

// The feed chute between the pulley and the cutter: its outlet is the plant's stream
// footprint (width along the cutter path, depth across it). In the belt frame, centred on
// the footprint's centre: a bed wider than the outlet is funnelled into it (the lateral
// position scaled, the funnel's lateral impulses not resolved); along the belt the
// trajectory is kept, and one that would pass the outlet's wall is reflected off it with
// the material's restitution (the wall's position, the particle a radius off it).
void FeedChute(const HeadPulleyDischarge& discharge, double flow, double r,
               const plant::StreamDescription& stream, const StreamOptions& options,
               DischargePoint* d) {
  const double c = std::fabs(std::cos(options.discharge.belt_heading_rad));
  const double sn = std::fabs(std::sin(options.discharge.belt_heading_rad));
  const double depth = stream.depth_m > 0.0 ? stream.depth_m : stream.width_m;
  const double along = std::max(0.0, 0.5 * (c * stream.width_m + sn * depth) - r);
  const double across = std::max(0.0, 0.5 * (sn * stream.width_m + c * depth) - r);
  const double bed_half = discharge.Bed(flow).half_width_m;
  if (bed_half > across) d->y_m *= across / bed_half;
  d->x_m -= discharge.CentreX(flow);
  for (int bounce = 0; bounce < 4 && std::fabs(d->x_m) > along; ++bounce) {
    const double wall = std::copysign(along, d->x_m);
    d->x_m = 2.0 * wall - d->x_m;
    d->vx_m_per_s *= -options.restitution;
  }
  d->x_m = std::clamp(d->x_m, -along, along);
}

// A particle of class j leaving the pulley: from its layer of the bed when the stream
// carries the bed's layering (a layer drawn with the class's flow share in it, then a
// place in that layer's band of the section), else from the mixed bed.
DischargePoint DrawFromBed(const HeadPulleyDischarge& discharge,
                           const std::vector<plant::PerClass>& layers, std::size_t j, double flow,
                           double r, kernel::RandomEngine& rng) {
  double class_flow = 0.0;
  for (const plant::PerClass& layer : layers) class_flow += layer.at(j);
  if (layers.empty() || !(class_flow > 0.0)) return discharge.Draw(flow, r, rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = unit(rng) * class_flow;
  std::size_t k = 0;
  double below = layers[0][j];
  while (k + 1 < layers.size() && (below < u || layers[k][j] <= 0.0)) below += layers[++k][j];
  const double n = static_cast<double>(layers.size());
  return discharge.DrawInBand(flow, r, static_cast<double>(k) / n, static_cast<double>(k + 1) / n,
                              rng);
}

// A segment clipped to the window, with its bed's layering.
struct Piece {
  double t0, t1;
  const plant::StreamSegment* segment;
  const std::vector<plant::PerClass>* bed;  // its layering (empty: mixed)
};

// The stream's segments clipped to [ws, we] (those that end before they start, or carry a
// negative, non-finite or ill-sized flow or bed layer, throw std::invalid_argument).
std::vector<Piece> ClipToWindow(const plant::StreamDescription& stream, std::size_t n_classes,
                                double ws, double we) {
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < stream.segments.size(); ++i) {
    const auto& seg = stream.segments[i];
    if (seg.flow_kg_per_s.size() != n_classes) {
      throw std::invalid_argument("stream segment " + std::to_string(i) + " has " +
                                  std::to_string(seg.flow_kg_per_s.size()) +
                                  " class flows, the material has " + std::to_string(n_classes));
    }
    if (seg.t1_s < seg.t0_s) {
      throw std::invalid_argument("stream segment " + std::to_string(i) + " ends before it starts");
    }
    for (double f : seg.flow_kg_per_s) {
      if (!(f >= 0.0) || !std::isfinite(f)) {
        throw std::invalid_argument("stream segment " + std::to_string(i) +
                                    " has a negative or non-finite flow");
      }
    }
    static const std::vector<plant::PerClass> kMixed;
    const auto& bed =
        i < stream.bed_layers_kg_per_s.size() ? stream.bed_layers_kg_per_s[i] : kMixed;
    for (const plant::PerClass& layer : bed) {
      bool ok = layer.size() == n_classes;
      for (double f : layer) ok = ok && f >= 0.0 && std::isfinite(f);
      if (!ok) {
        throw std::invalid_argument("stream segment " + std::to_string(i) +
                                    ": a bed layer needs one flow >= 0 per class (" +
                                    std::to_string(layer.size()) + " given, " +
                                    std::to_string(n_classes) + " classes)");
      }
    }
    const double t0 = std::max(seg.t0_s, ws);
    const double t1 = std::min(seg.t1_s, we);
    if (t1 > t0) pieces.push_back({t0, t1, &seg, &bed});
  }
  return pieces;
}

// Where and how fast particle `sp` of class j crosses the cutter's plane: from the
// pulley's discharge through the feed chute when there is one, else uniform over the
// footprint (its slice across) falling at v_fall.
void PlaceParticle(const std::optional<HeadPulleyDischarge>& discharge, const Piece& piece,
                   std::size_t j, double diameter_m, const plant::StreamDescription& stream,
                   const StreamOptions& options, double slice, double v_fall,
                   kernel::RandomEngine& rng, std::uniform_real_distribution<double>& unit,
                   StreamParticle& sp) {
  if (discharge) {
    double flow = 0.0;
    for (double f : piece.segment->flow_kg_per_s) flow += f;
    const double r = 0.5 * diameter_m;
    DischargePoint d = DrawFromBed(*discharge, *piece.bed, j, flow, r, rng);
    FeedChute(*discharge, flow, r, stream, options, &d);
    const double c = std::cos(options.discharge.belt_heading_rad);
    const double sn = std::sin(options.discharge.belt_heading_rad);
    sp.s_m = stream.start_m + 0.5 * stream.width_m + d.x_m * c - d.y_m * sn;
    sp.q_m = d.x_m * sn + d.y_m * c;
    sp.v_s_m_per_s = d.vx_m_per_s * c - d.vy_m_per_s * sn;
    sp.v_q_m_per_s = d.vx_m_per_s * sn + d.vy_m_per_s * c;
    sp.v_z_m_per_s = d.vz_m_per_s;
  } else {
    sp.s_m = stream.start_m + unit(rng) * stream.width_m;
    sp.q_m = (unit(rng) - 0.5) * slice;
    sp.v_z_m_per_s = -v_fall;
  }
}

// The whole particles of unit_kg in `available` kg (the remainder in [0, unit_kg)).
std::int64_t WholeParticles(double available, double unit_kg) {
  auto n = static_cast<std::int64_t>(std::floor(available / unit_kg));
  // Rounding may leave the remainder a hair below 0 or at a whole particle.
  while (n > 0 && available - static_cast<double>(n) * unit_kg < 0.0) --n;
  while (available - static_cast<double>(n + 1) * unit_kg >= 0.0) ++n;
  return n;
}

// The belt that throws the stream: as the request gives it (the line's belt 2 at this
// pass), else the engine's configured one (a lab or unit request names none).
DischargeConfig ThrowingBelt(const StreamOptions& options, const plant::StreamDescription& stream) {
  DischargeConfig belt = options.discharge;
  if (stream.belt_speed_m_per_s > 0.0) belt.belt_speed_m_per_s = stream.belt_speed_m_per_s;
  if (stream.belt_width_m > 0.0) belt.belt_width_m = stream.belt_width_m;
  return belt;
}

}  // namespace

GeneratedStream GenerateStream(const plant::CutterPassRequest& request, double slice_depth_m,
                               const plant::PerClass& carried_kg, std::int64_t first_id,
                               kernel::RandomEngine& rng, const StreamOptions& options) {
  const auto& stream = request.stream;
  const std::size_t n_classes = request.material.classes.size();
  const double ws = request.window_start_s;
  const double we = request.window_end_s;
  const double depth = stream.depth_m > 0.0 ? stream.depth_m : stream.width_m;
  const double slice = SliceDepth(stream, slice_depth_m);
  const std::vector<double> masses = plant::ClassParticleMasses(request.material);
  std::vector<double> diameters;
  for (const auto& c : request.material.classes) diameters.push_back(c.diameter_m);
  GeneratedStream out;
  out.fed_kg.assign(n_classes, 0.0);
  out.count.assign(n_classes, 0);
  out.remainder_kg.assign(n_classes, 0.0);
  out.slice_depth_m = slice;
  out.multiplicity = depth / slice;
  const bool pulley = options.model == StreamModel::kHeadPulley &&
                      request.geometry.kind == plant::CutterKind::kVezinRotary;
  std::optional<HeadPulleyDischarge> discharge;
  if (pulley) {
    if (out.multiplicity != 1.0) {
      throw std::invalid_argument(
          "stream: the head-pulley stream is simulated whole (slice depth 0), not a slice of " +
          std::to_string(slice) + " m of " + std::to_string(depth) + " m");
    }
    discharge.emplace(ThrowingBelt(options, stream), request.material, stream.drop_height_m);
  }
  const double v_fall = std::sqrt(2.0 * kGravityMPerS2 * stream.drop_height_m);
  if (!carried_kg.empty() && carried_kg.size() != n_classes) {
    throw std::invalid_argument("stream: " + std::to_string(carried_kg.size()) +
                                " carried remainders for " + std::to_string(n_classes) +
                                " classes");
  }
  // Per class cumulative mass over the pieces, for the time draw.
  const std::vector<Piece> pieces = ClipToWindow(stream, n_classes, ws, we);
  std::int64_t id = first_id;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t j = 0; j < n_classes; ++j) {
    std::vector<double> cumulative;
    double total = 0.0;
    for (const auto& p : pieces) {
      total += p.segment->flow_kg_per_s[j] * (p.t1 - p.t0);
      cumulative.push_back(total);
    }
    out.fed_kg[j] = total;
    const double unit_kg = out.multiplicity * masses[j];
    const double carried = carried_kg.empty() ? 0.0 : carried_kg[j];
    if (!(carried >= 0.0) || carried >= unit_kg) {
      throw std::invalid_argument("stream: class " + std::to_string(j) + " carries " +
                                  std::to_string(carried) + " kg, not in [0, " +
                                  std::to_string(unit_kg) + ") kg");
    }
    const double available = total + carried;
    const std::int64_t n = WholeParticles(available, unit_kg);
    out.count[j] = n;
    out.remainder_kg[j] = available - static_cast<double>(n) * unit_kg;
    for (std::int64_t k = 0; k < n; ++k) {
      StreamParticle sp;
      sp.id = id++;
      sp.class_index = static_cast<int>(j);
      const double u = unit(rng) * total;
      const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), u);
      const std::size_t pi = std::min<std::size_t>(
          static_cast<std::size_t>(it - cumulative.begin()), pieces.size() - 1);
      sp.cross_time_s = pieces[pi].t0 + unit(rng) * (pieces[pi].t1 - pieces[pi].t0);
      PlaceParticle(discharge, pieces[pi], j, diameters[j], stream, options, slice, v_fall, rng,
                    unit, sp);
      out.particles.push_back(sp);
    }
  }
  std::stable_sort(out.particles.begin(), out.particles.end(),
                   [](const StreamParticle& a, const StreamParticle& b) {
                     return a.cross_time_s < b.cross_time_s;
                   });
  return out;
}

}  // namespace sampleline::dem
