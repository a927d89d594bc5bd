#pragma once

// What a comparison needs of every cycle of every replicate, recorded as the line reports
// its cycle summaries (a LineObserver beside the run's writers): the primary increment
// and the pile's arrival at the vezin feed (upstream of a vezin setting: with common random
// numbers they are the same in a what-if that changes only the vezin), the vezin's window
// and what it took. A few numbers a cycle, so a long run's memory stays small.

#include <optional>
#include <vector>

#include "plant_models/line_events.h"
#include "plant_models/per_class.h"

namespace sampleline::twin {

struct CycleFigures {
  int cycle = 0;  // 0-based
  double primary_cut_s = 0.0;
  plant::PerClass lot_kg;                          // the primary increment
  std::optional<double> pile_head_s, pile_tail_s;  // the burden into the vezin feed
  std::optional<double> vezin_start_s, vezin_stop_s;
  int increments = 0;
  double sample_kg = 0.0;
  /// The burden's head after the vezin started (s; negative: the head came first), as the
  /// increment_head_after_vezin_start check measures it.
  std::optional<double> head_margin_s() const;
  /// The burden's tail before the vezin stopped (s; negative: the tail came after), as
  /// increment_tail_before_vezin_stop measures it.
  std::optional<double> tail_margin_s() const;
};

class CycleFigureRecorder : public plant::LineObserver {
 public:
  void OnCycleSummary(const plant::CycleSummaryEvent& e) override;
  /// Closes the replicate being recorded (call after each replicate, also a failed one).
  void EndReplicate();
  /// Per replicate (closed ones), its cycles in the order they were summarised.
  const std::vector<std::vector<CycleFigures>>& replicates() const { return replicates_; }

 private:
  std::vector<CycleFigures> current_;
  std::vector<std::vector<CycleFigures>> replicates_;
};

}  // namespace sampleline::twin
