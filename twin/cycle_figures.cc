#include "twin/cycle_figures.h"

#include <utility>

#include "plant_models/extraction.h"

namespace sampleline::twin {
namespace {

// The summary's times are 0 where the cycle had none (line_events.h).
std::optional<double> Time(double t_s) {
  return t_s != 0.0 ? std::optional<double>(t_s) : std::nullopt;
}

}  // namespace

std::optional<double> CycleFigures::head_margin_s() const {
  if (!pile_head_s || !vezin_start_s) return std::nullopt;
  return *pile_head_s - *vezin_start_s;
}

std::optional<double> CycleFigures::tail_margin_s() const {
  if (!pile_tail_s || !vezin_stop_s) return std::nullopt;
  return *vezin_stop_s - *pile_tail_s;
}

void CycleFigureRecorder::OnCycleSummary(const plant::CycleSummaryEvent& e) {
  CycleFigures c;
  c.cycle = e.cycle;
  c.primary_cut_s = e.primary_cut_s;
  c.lot_kg = e.lot_kg;
  c.pile_head_s = Time(e.pile_head_s);
  c.pile_tail_s = Time(e.pile_tail_s);
  c.vezin_start_s = Time(e.vezin_start_s);
  c.vezin_stop_s = Time(e.vezin_stop_s);
  c.increments = e.increments;
  c.sample_kg = plant::Sum(e.sample_kg);
  current_.push_back(std::move(c));
}

void CycleFigureRecorder::EndReplicate() {
  replicates_.push_back(std::move(current_));
  current_.clear();
}

}  // namespace sampleline::twin
