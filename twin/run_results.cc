#include "twin/run_results.h"

#include <utility>

#include "plant_models/expected_counts.h"
#include "plant_models/extraction.h"

namespace sampleline::twin {

ReplicateRecord MakeReplicate(int index, plant::LineResults line, CycleDigest digest,
                              std::shared_ptr<CycleSpool> spool) {
  ReplicateRecord rep;
  rep.index = index;
  rep.seed = line.seed;
  rep.digest = spool ? std::move(digest) : DigestOf(line.cycles, line.timing_checks);
  if (!spool) {
    for (const plant::CycleRecord& c : line.cycles) rep.completed_cycles.Add(c.cycle);
  }
  rep.spool = std::move(spool);
  rep.composite_pct = plant::ComputeExtraction(rep.digest.sample_kg(), rep.digest.lot_kg());
  rep.wall_seconds = line.stats.wall_seconds;
  rep.line = std::move(line);
  return rep;
}

namespace {

// The class's expected count over the replicates' composites (their digests: a results.json
// read back has none, and no class is then marked).
void SetExpectedCount(const RunResults& r, std::size_t j, ClassStats& s) {
  double sum = 0.0, cycles = 0.0;
  std::size_t n = 0;
  for (const auto& rep : r.replicates) {
    if (j >= rep.digest.expected_count().size()) continue;
    sum += rep.digest.expected_count()[j];
    cycles += rep.digest.finished();
    ++n;
  }
  if (n == 0) return;
  s.expected_count = sum / static_cast<double>(n);
  s.expected_count_per_cycle = cycles > 0.0 ? sum / cycles : 0.0;
  s.unresolved = !plant::Resolved(s.expected_count);
  if (!s.unresolved) return;
  s.cycles_to_resolve = plant::UnitsToResolve(s.expected_count_per_cycle);
  s.replicates_to_resolve = plant::UnitsToResolve(s.expected_count);
}

}  // namespace

void ComputeStatistics(RunResults* r) {
  const std::size_t classes = r->class_sizes_mm.size();
  r->class_stats.assign(classes, {});
  for (std::size_t j = 0; j < classes; ++j) {
    std::vector<double> values;
    for (const auto& rep : r->replicates) {
      if (j < rep.composite_pct.size() && rep.composite_pct[j])
        values.push_back(*rep.composite_pct[j]);
    }
    // An extraction cannot be negative: its interval is truncated at 0 (statistics.h).
    if (!values.empty())
      r->class_stats[j].stats = plant::ComputeReplicateStats(values, 0.95, /*floor=*/0.0);
    SetExpectedCount(*r, j, r->class_stats[j]);
  }
}

}  // namespace sampleline::twin
