#pragma once

// A set of a replicate's cycles as runs of consecutive 0-based indices, [first, last]:
// which cycles completed, or which were missed, of a run that stopped early
// (run_partial.h). A long run that completes keeps one range however many cycles it has.

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace sampleline::twin {

class CycleRanges {
 public:
  /// Adds `cycle` (in any order; an index already in the set changes nothing).
  void Add(int cycle) {
    if (!ranges_.empty() && ranges_.back().second + 1 == cycle) {
      ++ranges_.back().second;
      return;
    }
    if (Contains(cycle)) return;
    ranges_.emplace_back(cycle, cycle);
    Normalise();
  }
  bool Contains(int cycle) const {
    for (const auto& [first, last] : ranges_)
      if (cycle >= first && cycle <= last) return true;
    return false;
  }
  int count() const {
    int n = 0;
    for (const auto& [first, last] : ranges_) n += last - first + 1;
    return n;
  }
  bool empty() const { return ranges_.empty(); }
  const std::vector<std::pair<int, int>>& ranges() const { return ranges_; }

  /// The indices of [0, cycles) that are not in the set.
  CycleRanges MissingOf(int cycles) const {
    CycleRanges missing;
    int next = 0;
    for (const auto& [first, last] : ranges_) {
      if (first > next) missing.ranges_.emplace_back(next, std::min(first, cycles) - 1);
      next = std::max(next, last + 1);
    }
    if (next < cycles) missing.ranges_.emplace_back(next, cycles - 1);
    return missing;
  }

  /// As people read them, counted from 1: "3-5, 8".
  std::string Text() const {
    std::string text;
    for (const auto& [first, last] : ranges_) {
      text += (text.empty() ? "" : ", ") + std::to_string(first + 1);
      if (last > first) {
        text += '-';
        text += std::to_string(last + 1);
      }
    }
    return text;
  }

 private:
  // Sorted, and touching or overlapping ranges merged.
  void Normalise() {
    std::sort(ranges_.begin(), ranges_.end());
    std::vector<std::pair<int, int>> merged;
    for (const auto& r : ranges_) {
      if (!merged.empty() && r.first <= merged.back().second + 1) {
        merged.back().second = std::max(merged.back().second, r.second);
      } else {
        merged.push_back(r);
      }
    }
    ranges_ = std::move(merged);
  }
  std::vector<std::pair<int, int>> ranges_;
};

}  // namespace sampleline::twin
