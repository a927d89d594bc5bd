#pragma once

// A burden's trips computed once and reused (issue 27 item 9; docs/window.md, "Reuse of the
// pile's trips"). A burden's size field (pile.h, PileSegregation) is a function of what was
// done to it and of nothing else: the model (the segregation and material configuration and
// the model's options) and every operation with its arguments, in order (Lay with the laid
// columns and the heap's time, Evolve, Transfer). Those bytes are the key (PileTripKey), and
// an entry is found only by the very same bytes (the hash only picks the bucket): a setting
// that changes anything upstream of belt 2's head (a belt speed, the feed, a segregation
// parameter, a fault on the belts) asks another key and computes; one that changes only what
// lies downstream (the vezin's settings) asks the same keys and gets, bit for bit, the field
// the first computation left.
//
// Thread-safe (a window's two edges share one cache). Bounded: an entry that would take the
// cache past `max_bytes` is not kept; the entries kept stay, so settings that run the same
// cycles in the same order keep hitting on the first cycles (evicting the oldest would make
// every setting of a long window evict each entry just before the next setting asks it).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "plant_models/config.h"
#include "plant_models/pile/segregation_options.h"

namespace sampleline::plant {

/// The exact inputs of one burden's trip so far, as bytes.
class PileTripKey {
 public:
  /// The model every trip of a line shares: every field of the configuration the field is
  /// built from (but the material's moisture and draw-down angle, which no model reads),
  /// each number to its last bit.
  PileTripKey(const SegregationConfig& segregation, const MaterialConfig& material,
              const SegregationOptions& options);
  void AddLay(double length_m, double width_m, const std::vector<PerClass>& columns_kg,
              double heap_s);
  void AddEvolve(double duration_s, double shear_rate_per_s);
  void AddTransfer(double stretch, double transfer_s);
  /// The key of a question asked after the operations so far: the landing advance of the
  /// last Transfer ('A'), or the whole field ('F').
  std::string Question(char what) const { return bytes_ + what; }

 private:
  void Add(double v);
  void Add(std::int64_t v);
  std::string bytes_;
};

class PileTripCache {
 public:
  /// What a burden's readers see after the operations of its key.
  struct Outcome {
    double landing_advance_m = 0.0;  // the last Transfer's return (0 before one)
    double length_m = 0.0;
    int columns = 0, layers = 0, classes = 0;
    std::vector<double> cells_kg;  // [(column * layers + layer) * classes + class]
  };
  struct Stats {
    std::uint64_t hits = 0, misses = 0;
    std::uint64_t entries = 0, bytes = 0;
    std::uint64_t refused = 0;  // not kept: the cache was full
  };

  /// 256 MiB: a trip of the plant's 40 x 10 grid of 5 classes keeps ~19 kB (its field and
  /// two keys), so ~14 000 trips: every cycle of a 1000-cycle window fourteen times over.
  static constexpr std::size_t kDefaultMaxBytes = std::size_t{256} << 20;

  explicit PileTripCache(std::size_t max_bytes = kDefaultMaxBytes) : max_bytes_(max_bytes) {}
  PileTripCache(const PileTripCache&) = delete;
  PileTripCache& operator=(const PileTripCache&) = delete;

  /// The outcome kept for exactly `key`, or null (counted as a hit or a miss).
  std::shared_ptr<const Outcome> Find(const std::string& key);
  /// Keeps `outcome` for `key` unless the cache would go past its bound or holds the key.
  void Insert(const std::string& key, Outcome outcome);
  Stats stats() const;
  std::size_t max_bytes() const { return max_bytes_; }

 private:
  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const Outcome>> entries_;
  Stats stats_;
};

}  // namespace sampleline::plant
