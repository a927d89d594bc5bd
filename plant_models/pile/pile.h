#pragma once

// A burden on the sample belts (one per primary increment): its size field and where it
// is. The belts station (belts.h) moves it; the field holds its mass per column.

#include <memory>
#include <optional>
#include <vector>

#include "kernel/event_queue.h"
#include "kernel/sim_time.h"
#include "plant_models/config.h"
#include "plant_models/pile/pile_realisation.h"
#include "plant_models/pile/pile_trip_cache.h"
#include "plant_models/pile/segregation.h"

namespace sampleline::plant {

/// The burden's size field: PileSegregation when segregation is enabled, otherwise the
/// columns as laid (only stretched at the transfer).
///
/// With a trip cache (pile_trip_cache.h) the segregating field is lazy: its operations are
/// noted in the trip's key and run only when a reader asks what they left (Transfer's
/// landing advance, the field at the discharge) and the cache has no answer for that key;
/// then every operation not yet run is run, in order, on the field, and the answer kept.
/// The field is a function of its operations alone, so a reader sees the same bits either
/// way.
class PileField {
 public:
  /// `trips`: null, or a cache that outlives the field.
  PileField(const LineConfig& config, bool segregate, PileTripCache* trips = nullptr);
  void Lay(double length_m, double width_m, const std::vector<PerClass>& columns, double heap_s);
  void Evolve(double duration_s, double shear_rate_per_s);
  /// Returns how far the pile's front landed ahead of the stretched pile's (m).
  double Transfer(double stretch, double transfer_s);
  double Length() const;
  std::vector<PerClass> Columns() const;
  /// Mass of each class in each cell, front column first, layer 0 on the belt (the
  /// segregation grid's layers; without segregation one layer per column, as laid).
  PileCells Cells() const;

 private:
  // An operation noted but not run yet (with a cache).
  struct Operation {
    enum class Kind { kLay, kEvolve, kTransfer } kind;
    double a = 0.0, b = 0.0;  // Lay: length, width; Evolve: duration, rate; Transfer: stretch, time
    double heap_s = 0.0;
    std::vector<PerClass> columns;
  };
  // Runs the operations not run yet (advance_m_: the landing advance of the last Transfer).
  void RunNoted() const;
  // The whole field after the operations so far, from the cache or computed.
  const PileTripCache::Outcome& Field() const;

  std::unique_ptr<PileSegregation> segregation_;
  double length_m_ = 0.0;
  std::vector<PerClass> columns_;
  // With a cache only.
  PileTripCache* trips_ = nullptr;
  std::optional<PileTripKey> key_;
  std::vector<Operation> noted_;  // run up to `run_`
  mutable std::size_t run_ = 0;
  mutable double advance_m_ = 0.0;
  mutable std::shared_ptr<const PileTripCache::Outcome> field_;  // for the operations so far
};

enum class PileStage { kBelt1, kTransfer, kBelt2, kDischarging };

struct Pile {
  int id = 0;
  int cycle = 0;
  PileStage stage = PileStage::kBelt1;
  std::unique_ptr<PileField> field;
  PerClass total_kg;
  double remaining_m = 0.0;        // front to the head pulley of its belt, at `updated`
  double landing_advance_m = 0.0;  // how far ahead of the stretched pile its front landed
  kernel::SimTime updated;
  double unevolved_s = 0.0;  // moving time on the current belt not yet given to Evolve
  kernel::EventId event;     // arrival, landing or column end
  // Discharge at the head of belt 2, column by column (front first): this cycle's
  // realisation of the field (pile_realisation.h), and the share of each column's class
  // mass in each of its layers (layer 0 on the belt; the bed's make-up at the pulley).
  std::vector<PerClass> columns;
  std::vector<std::vector<PerClass>> layer_share;
  double column_m = 0.0;
  // The expected front of the body behind the front of the columns (ExpectedBodyFront,
  // pile_body_front.h): the increment's head; what lies ahead of it is the grains the
  // transfer's landing spread threw forward.
  double body_front_m = 0.0;
  std::size_t next_column = 0;
  PerClass column_left_kg;
  std::vector<PerClass> column_layer_share;  // of the column discharging
  double column_left_m = 0.0;
  bool segment_open = false;
  kernel::SimTime segment_t0, segment_t1;
  PerClass segment_flow;
  PerClass discharged_kg;
  double last_flow_kg_per_s = 0.0;  // total flow of the last open segment (0 when none)

  /// The belt it is on (1 or 2); in the transfer it counts as belt 2's.
  int belt() const { return stage == PileStage::kBelt1 ? 1 : 2; }
};

}  // namespace sampleline::plant
