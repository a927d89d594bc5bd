#pragma once

// The continuum model's prediction of what leaves belt 2's head pulley: one pile's trip
// as the plant line makes it (belts.cc), and its per-class discharge mass in time bins.
// This is the forward model that the segregation fit (segregation_fit.h) compares with
// the particle runs' discharge (docs/segregation.md, "Fitting the model").
//
// The trip (the same steps and durations as plant_models/stations/belts.cc on running belts):
//   lay     ShapeBurden(m / rho_bulk, repose, v1, discharge duration, belt 1 width),
//           DistributeColumns with the given make-up (pile_shape.h)
//   heap    FormHeap(discharge duration)
//   belt 1  Evolve((L1 - front offset) / v1, belt shear rate)
//   transfer Transfer(v2 / v1, transfer time)
//   belt 2  Evolve(L2 / v2, belt shear rate)
// then the pile discharges column by column at v2: column i (length dx, front first)
// crosses the pulley over [i dx / v2, (i + 1) dx / v2], at a uniform rate within it.
// Time zero of the discharge is the expected front of the pile's body, as in the particle
// runs (pile_body_front.h); the model's mass ahead of it is binned with bin 0.

#include <vector>

#include "plant_models/config.h"
#include "plant_models/pile/pile_body_front.h"
#include "plant_models/pile/segregation.h"

namespace sampleline::plant {

/// Where a trip starts and what it passes through (all from a LineConfig).
struct SegregationTrip {
  MaterialConfig material;
  PrimaryCutterConfig primary;
  SampleBeltsConfig belts;
  PerClass increment_kg;  // the primary increment laid on belt 1, per class
  /// Where the discharge's time zero lies (above).
  double body_gap_m = kBodyGapM;

  /// The trip of `line`'s configuration for an increment of `increment_kg`.
  static SegregationTrip FromLine(const LineConfig& line, const PerClass& increment_kg);
  /// The same for the nominal primary increment: Q A_p / V (the feed's nominal rate, the
  /// primary aperture and cutter speed; the study) with the feed's make-up.
  static SegregationTrip Nominal(const LineConfig& line);
};

/// Per-class mass leaving the head pulley in consecutive bins of `bin_s` from time zero
/// (the pile's front at the pulley). mass_kg[b][c]; the flow is mass / bin_s.
struct DischargeCurves {
  double bin_s = 0.0;
  std::vector<PerClass> mass_kg;

  /// Sum over bins of every class (kg).
  PerClass Total() const;
};

/// Runs the trip with the segregation model `config` / `options` and bins the discharge.
/// The last bin ends at or after the pile's tail; `min_bins` pads with empty bins (so that
/// curves of different runs can share one time axis). Mass is binned exactly: every
/// class's total equals the increment's to round-off.
/// @throws std::invalid_argument on a non-positive bin, belt speed or increment.
DischargeCurves SimulateDischarge(const SegregationTrip& trip, const SegregationConfig& config,
                                  const SegregationOptions& options, double bin_s,
                                  int min_bins = 0);

/// Bins a discharged pile: columns (front first) of equal length `column_m` leaving at
/// `speed_m_per_s`, each at a uniform rate while it crosses the pulley, with time zero
/// `zero_s` after the front's crossing (what crosses before it goes into bin 0).
DischargeCurves BinDischarge(const std::vector<PerClass>& columns, double column_m,
                             double speed_m_per_s, double bin_s, int min_bins = 0,
                             double zero_s = 0.0);

}  // namespace sampleline::plant
