#include "twin/run_results.h"

#include <utility>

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
  }
}

}  // namespace sampleline::twin
