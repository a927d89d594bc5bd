#include "plant_models/stations/vezin_feed.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sampleline::plant {
namespace {

double Seconds(kernel::SimTime a, kernel::SimTime b) {
  return static_cast<double>((b - a).micros()) * 1e-6;
}

void Invariant(bool ok, const char* what) {
  if (!ok) throw std::logic_error(std::string("VezinFeed: ") + what);
}

}  // namespace

void VezinFeed::Open(int source, kernel::SimTime t, int cycle, const PerClass& flow_kg_per_s,
                     std::vector<PerClass> layer_flow_kg_per_s) {
  Invariant(!IsOpen(source), "source opened twice");
  Invariant(static_cast<int>(flow_kg_per_s.size()) == classes_, "flow has the wrong class count");
  Invariant(t >= cursor_, "flow opened before the resolved time");
  for (const PerClass& layer : layer_flow_kg_per_s) {
    Invariant(static_cast<int>(layer.size()) == classes_, "a layer has the wrong class count");
  }
  open_[source] = segments_.size();
  segments_.push_back(
      {t, kernel::SimTime::Max(), cycle, flow_kg_per_s, std::move(layer_flow_kg_per_s)});
}

void VezinFeed::AddLayers(const Segment& s, std::vector<PerClass>& layers) const {
  if (s.layer_flow.empty()) {
    const double share = 1.0 / static_cast<double>(layers.size());
    for (PerClass& layer : layers) {
      for (int j = 0; j < classes_; ++j) layer[j] += s.flow[j] * share;
    }
    return;
  }
  Invariant(s.layer_flow.size() == layers.size(),
            "concurrent sources with different numbers of layers");
  for (std::size_t k = 0; k < layers.size(); ++k) {
    for (int j = 0; j < classes_; ++j) layers[k][j] += s.layer_flow[k][j];
  }
}

void VezinFeed::Close(int source, kernel::SimTime t) {
  auto it = open_.find(source);
  Invariant(it != open_.end(), "closing a source that is not open");
  Segment& s = segments_[it->second];
  Invariant(t >= s.t0, "closing before opening");
  s.t1 = t;
  if (closed_delivered_.empty()) closed_delivered_.assign(classes_, 0.0);
  const double dt = Seconds(s.t0, s.t1);
  for (int j = 0; j < classes_; ++j) closed_delivered_[j] += s.flow[j] * dt;
  open_.erase(it);
}

VezinFeed::Taken VezinFeed::TakeUntil(kernel::SimTime t1) {
  Invariant(t1 >= cursor_, "resolving backwards in time");
  Taken out;
  out.t0 = cursor_;
  out.t1 = t1;
  out.total_kg.assign(classes_, 0.0);
  if (resolved_.empty()) resolved_.assign(classes_, 0.0);
  std::vector<kernel::SimTime> cuts = {cursor_, t1};
  for (const Segment& s : segments_) {
    const kernel::SimTime a = std::max(s.t0, cursor_);
    const kernel::SimTime b = std::min(s.t1, t1);
    if (b <= a) continue;
    cuts.push_back(a);
    cuts.push_back(b);
    const double dt = Seconds(a, b);
    PerClass& c = out.by_cycle_kg[s.cycle];
    if (c.empty()) c.assign(classes_, 0.0);
    for (int j = 0; j < classes_; ++j) {
      const double m = s.flow[j] * dt;
      c[j] += m;
      out.total_kg[j] += m;
      resolved_[j] += m;
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    StreamSegment seg;
    seg.t0_s = cuts[k - 1].seconds();
    seg.t1_s = cuts[k].seconds();
    seg.flow_kg_per_s.assign(classes_, 0.0);
    // Layered when any source is (the segregation grid's layers; a mixed source spread
    // evenly over them).
    std::size_t layers = 0;
    for (const Segment& s : segments_) {
      if (s.t0 <= cuts[k - 1] && s.t1 >= cuts[k]) layers = std::max(layers, s.layer_flow.size());
    }
    std::vector<PerClass> bed(layers, PerClass(classes_, 0.0));
    for (const Segment& s : segments_) {
      if (s.t0 <= cuts[k - 1] && s.t1 >= cuts[k]) {
        for (int j = 0; j < classes_; ++j) seg.flow_kg_per_s[j] += s.flow[j];
        if (layers > 0) AddLayers(s, bed);
      }
    }
    out.segments.push_back(std::move(seg));
    out.bed_layers.push_back(std::move(bed));
  }
  cursor_ = t1;
  // Forget closed flows entirely behind the cursor (open ones stay; indices re-mapped).
  std::vector<Segment> kept;
  std::map<int, std::size_t> reopened;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const bool open = segments_[i].t1 == kernel::SimTime::Max();
    if (!open && segments_[i].t1 <= cursor_) continue;
    if (open) {
      for (const auto& [source, index] : open_) {
        if (index == i) reopened[source] = kept.size();
      }
    }
    kept.push_back(std::move(segments_[i]));
  }
  segments_ = std::move(kept);
  open_ = std::move(reopened);
  return out;
}

PerClass VezinFeed::Delivered(kernel::SimTime now) const {
  PerClass d = closed_delivered_.empty() ? PerClass(classes_, 0.0) : closed_delivered_;
  for (const auto& [source, index] : open_) {
    const Segment& s = segments_[index];
    if (now <= s.t0) continue;
    const double dt = Seconds(s.t0, now);
    for (int j = 0; j < classes_; ++j) d[j] += s.flow[j] * dt;
  }
  return d;
}

PerClass VezinFeed::Unresolved(kernel::SimTime now) const {
  PerClass d = Delivered(now);
  if (!resolved_.empty()) {
    for (int j = 0; j < classes_; ++j) d[j] -= resolved_[j];
  }
  return d;
}

}  // namespace sampleline::plant
