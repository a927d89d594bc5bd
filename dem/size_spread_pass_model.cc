#include "dem/size_spread_pass_model.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace sampleline::dem {

std::vector<SubClass> SplitClasses(const plant::MaterialConfig& material,
                                   const SizeSpreadConfig& spread) {
  if (!(spread.fraction >= 0.0 && spread.fraction < 1.0) || spread.subclasses < 1) {
    throw std::invalid_argument("size spread: fraction " + std::to_string(spread.fraction) +
                                " must be in [0, 1) and sub-classes " +
                                std::to_string(spread.subclasses) + " >= 1");
  }
  std::vector<SubClass> out;
  const auto pow4 = [](double x) { return x * x * x * x; };
  for (std::size_t j = 0; j < material.classes.size(); ++j) {
    const double d = material.classes[j].diameter_m;
    const double lo = d * (1.0 - spread.fraction);
    const double hi = d * (1.0 + spread.fraction);
    const int k_count = spread.fraction > 0.0 ? spread.subclasses : 1;
    if (k_count == 1) {
      out.push_back({static_cast<int>(j), d, 1.0});
      continue;
    }
    const double width = (hi - lo) / k_count;
    const double total = pow4(hi) - pow4(lo);
    for (int k = 0; k < k_count; ++k) {
      const double a = lo + k * width;
      const double b = a + width;
      const double moment = pow4(b) - pow4(a);
      out.push_back({static_cast<int>(j), std::cbrt(moment / (4.0 * width)), moment / total});
    }
  }
  return out;
}

SizeSpreadPassModel::SizeSpreadPassModel(std::unique_ptr<plant::CutterPassModel> inner,
                                         SizeSpreadConfig spread)
    : inner_(std::move(inner)), spread_(spread) {
  if (!inner_) throw std::invalid_argument("SizeSpreadPassModel: no inner model");
  SplitClasses(plant::MaterialConfig{}, spread_);  // validates the spread
}

plant::CutterPassResult SizeSpreadPassModel::Pass(const plant::CutterPassRequest& request) {
  const std::size_t n = request.material.classes.size();
  const std::vector<SubClass> subs = SplitClasses(request.material, spread_);
  plant::CutterPassRequest inner = request;
  inner.material.classes.clear();
  for (const auto& s : subs) {
    const double parent_fraction =
        request.material.classes[static_cast<std::size_t>(s.parent)].mass_fraction;
    inner.material.classes.push_back({s.diameter_m, parent_fraction * s.mass_share});
  }
  const auto split = [&](const plant::PerClass& flow) {
    if (flow.size() != n) {
      throw std::invalid_argument("stream segment has " + std::to_string(flow.size()) +
                                  " class flows, the material has " + std::to_string(n));
    }
    plant::PerClass out;
    for (const auto& s : subs) {
      out.push_back(flow[static_cast<std::size_t>(s.parent)] * s.mass_share);
    }
    return out;
  };
  for (auto& seg : inner.stream.segments) seg.flow_kg_per_s = split(seg.flow_kg_per_s);
  // A sub-class rides where its class rides in the bed.
  for (auto& bed : inner.stream.bed_layers_kg_per_s) {
    for (auto& layer : bed) layer = split(layer);
  }
  const plant::CutterPassResult r = inner_->Pass(inner);
  plant::CutterPassResult out;
  out.model = r.model;
  out.wall_seconds = r.wall_seconds;
  const auto fold = [&](const plant::PerClass& v) {
    plant::PerClass f(n, 0.0);
    for (std::size_t i = 0; i < v.size(); ++i) f[static_cast<std::size_t>(subs[i].parent)] += v[i];
    return f;
  };
  const auto fold_count = [&](const std::vector<std::int64_t>& v) {
    std::vector<std::int64_t> f(v.empty() ? 0 : n, 0);
    for (std::size_t i = 0; i < v.size(); ++i) f[static_cast<std::size_t>(subs[i].parent)] += v[i];
    return f;
  };
  out.fed_kg = fold(r.fed_kg);
  out.sample_kg = fold(r.sample_kg);
  out.reject_kg = fold(r.reject_kg);
  out.resting_kg = fold(r.resting_kg);
  out.in_flight_kg = fold(r.in_flight_kg);
  out.sample_count = fold_count(r.sample_count);
  out.reject_count = fold_count(r.reject_count);
  return out;
}

}  // namespace sampleline::dem
