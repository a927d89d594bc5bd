#pragma once

// Size segregation of a sample pile on the belts (docs/segregation.md).
//
// CONTRACT (plant line <-> segregation): the belt transport in plant_models/ moves the pile
// and decides when it travels, stops, transfers and discharges; this class only evolves
// the pile's internal size make-up in the pile's own co-moving frame. x runs along the
// pile from its FRONT (the end nearest the head pulley, which discharges first) to its
// BACK; the pile discharges column by column in x order, so the x-distribution of each
// class is its arrival-time distribution at the vezin feed.
//
// The model (docs/segregation.md has the equations, parameters and sources): the pile is
// a grid of `grid_cells` columns along x by `grid_layers` layers through its depth (layer
// 0 on the belt); each cell holds a mass of every class. Three mechanisms move mass
// between neighbouring cells, all through fluxes at cell faces (finite volumes, zero flux
// through the pile's boundary, so each class's mass is conserved to round-off):
//   - percolation (Gray & Thornton 2005; Fan et al. 2014; polydisperse form of Schlick et
//     al. 2016): smaller particles sink, larger rise, at S0 * shear_rate * ln(d_large /
//     d_small) times the local concentrations;
//   - shear-driven diffusion D = k * shear_rate * d_mean^2 (Fan et al. 2014);
//   - a surface-flow circulation: the upper part of the pile flows towards the FRONT and
//     returns along the belt (heap flow: the coarse-rich top runs down the front slope to
//     the toe; the study's "circular pattern"). It is what moves coarse to the front and
//     fines to the back; it acts at every re-pouring (Transfer, FormHeap: for one slope
//     run) and, as a slower creep, while the pile rides the belt (Evolve).
// The method of lines system is integrated with SUNDIALS CVODE (kernel::CvodeIntegrator).
// Every rate is proportional to the shear rate: a zero rate changes nothing.

#include <memory>
#include <vector>

#include "plant_models/config.h"
#include "plant_models/pile/segregation_options.h"

namespace sampleline::plant {

/// The parameter values in force (config values, with documented defaults where 0).
struct SegregationParameters {
  double percolation_scale_m = 0.0;          // S0
  double diffusion_scale = 0.0;              // k
  double belt_shear_rate_1_per_s = 0.0;      // default for Evolve's callers
  double transfer_shear_rate_1_per_s = 0.0;  // used by Transfer and FormHeap
  double mean_diameter_m = 0.0;              // feed mass-mean diameter the defaults use
};

class PileSegregation {
 public:
  /// @throws std::invalid_argument on a bad configuration (naming the parameter).
  PileSegregation(const SegregationConfig& config, const MaterialConfig& material);
  PileSegregation(const SegregationConfig& config, const MaterialConfig& material,
                  const SegregationOptions& options);
  ~PileSegregation();
  PileSegregation(PileSegregation&&) noexcept;
  PileSegregation& operator=(PileSegregation&&) noexcept;

  /// The parameters with defaults resolved (the numbers docs/segregation.md derives).
  static SegregationParameters ResolveParameters(const SegregationConfig& config,
                                                 const MaterialConfig& material);
  const SegregationParameters& parameters() const;
  const SegregationOptions& options() const;

  /// Lays a pile of `length_m` on a belt of `width_m`: column_mass_kg[i] is the mass of
  /// each class in column i (from the front), as the cutter's discharge laid it. Input
  /// columns are remapped conservatively onto the model's `grid_cells` equal columns
  /// (mass spread uniformly within each input column); within a column the make-up is
  /// uniform in depth. The cross-section across the belt is an isosceles triangle at the
  /// angle of repose (raised on a belt-wide rectangle when it would overflow the belt), see
  /// SegregationOptions::CrossSection. Replaces any previous pile.
  /// @pre every column has one entry per class. @throws std::invalid_argument.
  void Lay(double length_m, double width_m, const std::vector<PerClass>& column_mass_kg);

  /// Evolves the field for `duration_s` at shear rate `shear_rate_1_per_s` (CVODE,
  /// method of lines). Mass of every class is conserved. A zero rate changes nothing.
  /// @throws std::invalid_argument on a negative duration or rate; std::logic_error
  /// before Lay.
  void Evolve(double duration_s, double shear_rate_1_per_s);

  /// The pile drops from one belt onto the next, which runs `stretch` times faster
  /// (speed_2 / speed_1): the pile lengthens by `stretch`. Then, with a landing kernel in
  /// the configuration (landing_*, segregation_landing.h), every class lands spread by its
  /// kernel and each column's make-up is uniform in depth (the particle runs: the drop
  /// leaves a layer with no vertical order; the kernel is what the transfer does, so there
  /// is no pour). Without one it is sheared at the transfer shear rate while it re-forms
  /// under the pour (percolation, diffusion and the surface-flow circulation at
  /// SegregationOptions::pour_surface_speed_ratio) for `transfer_time_s` or PourRunTime(),
  /// whichever is shorter. Returns how far the pile's front landed ahead of the stretched
  /// pile's (m; 0 without a kernel or when disabled).
  double Transfer(double stretch, double transfer_time_s);

  /// Heap formation without a length change (e.g. right after Lay, for the pile formed
  /// under the primary cutter's discharge chute): the Transfer physics over `duration_s`.
  void FormHeap(double duration_s);

  /// How long a pour's surface flow acts: each particle runs down the pile's slope once
  /// (length h_max / tan(repose)) at the flowing layer's surface speed, then rests in the
  /// heap. Transfer and FormHeap integrate min(their duration, this) (s). @pre after Lay.
  double PourRunTime() const;

  double length_m() const;
  int columns() const;
  int layers() const;
  /// Mass of each class in each column, front first.
  std::vector<PerClass> ColumnMass() const;
  /// Mass of each class in one cell (layer 0 on the belt). @pre indices in range.
  PerClass CellMass(int column, int layer) const;
  PerClass TotalMass() const;
  /// Height of a column's cross-section (m).
  double ColumnHeight(int column) const;
  /// Mass-weighted mean distance from the pile's front of each class (m); NaN for a class
  /// with no mass. Its order is the classes' mean arrival order at the vezin feed.
  std::vector<double> ClassMeanPosition() const;

  /// Total CVODE steps so far (for benchmarks).
  long cvode_steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sampleline::plant
