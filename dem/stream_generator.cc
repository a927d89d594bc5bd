#include "dem/stream_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace sampleline::dem {

std::vector<double> ParticleMasses(const plant::MaterialConfig& material) {
  std::vector<double> out;
  for (const auto& c : material.classes) {
    const double r = 0.5 * c.diameter_m;
    out.push_back(material.particle_density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
  }
  return out;
}

double SliceDepth(const plant::StreamDescription& stream, double slice_depth_m) {
  const double depth = stream.depth_m > 0.0 ? stream.depth_m : stream.width_m;
  return std::min(slice_depth_m > 0.0 ? slice_depth_m : depth, depth);
}

GeneratedStream GenerateStream(const plant::CutterPassRequest& request, double slice_depth_m,
                               const plant::PerClass& carried_kg, std::int64_t first_id,
                               kernel::RandomEngine& rng) {
  const auto& stream = request.stream;
  const std::size_t n_classes = request.material.classes.size();
  const double ws = request.window_start_s;
  const double we = request.window_end_s;
  const double depth = stream.depth_m > 0.0 ? stream.depth_m : stream.width_m;
  const double slice = SliceDepth(stream, slice_depth_m);
  const std::vector<double> masses = ParticleMasses(request.material);
  GeneratedStream out;
  out.fed_kg.assign(n_classes, 0.0);
  out.count.assign(n_classes, 0);
  out.remainder_kg.assign(n_classes, 0.0);
  out.slice_depth_m = slice;
  out.multiplicity = depth / slice;
  if (!carried_kg.empty() && carried_kg.size() != n_classes) {
    throw std::invalid_argument("stream: " + std::to_string(carried_kg.size()) +
                                " carried remainders for " + std::to_string(n_classes) +
                                " classes");
  }
  // Clip the segments to the window; per class cumulative mass for the time draw.
  struct Piece {
    double t0, t1;
    const plant::StreamSegment* segment;
  };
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
    const double t0 = std::max(seg.t0_s, ws);
    const double t1 = std::min(seg.t1_s, we);
    if (t1 > t0) pieces.push_back({t0, t1, &seg});
  }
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
    auto n = static_cast<std::int64_t>(std::floor(available / unit_kg));
    // Rounding may leave the remainder a hair below 0 or at a whole particle.
    while (n > 0 && available - static_cast<double>(n) * unit_kg < 0.0) --n;
    while (available - static_cast<double>(n + 1) * unit_kg >= 0.0) ++n;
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
      sp.s_m = stream.start_m + unit(rng) * stream.width_m;
      sp.q_m = (unit(rng) - 0.5) * slice;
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
