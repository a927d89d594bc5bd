#pragma once

// What leaves a belt's head pulley in the belt-transfer experiment (issue 14): the mass of
// each class whose centre passes the pulley's vertical plane, in time bins from the first
// crossing, and the CSV that `sampleline calibrate segregation` reads
// (twin/cli/calibrate_segregation.h: seed,bin_start_s,bin_end_s,class,diameter_m,mass_kg).
// Each particle is counted once, the first time its centre is beyond the plane.

#include <cstdint>
#include <ostream>
#include <set>
#include <vector>

#include "dem/particle_world.h"

namespace sampleline::dem {

class DischargeCounter {
 public:
  /// @throws std::invalid_argument on no classes or a non-positive bin.
  DischargeCounter(int classes, double plane_x_m, double bin_s);
  /// Counts the world's particles that are beyond the plane at time `t_s` and were not
  /// before (call after every step, with the time at its end).
  void Observe(const ParticleWorld& world, double t_s);
  /// Counts one particle of `mass_kg` at time `t_s` (what Observe does for each crossing).
  void Count(std::int64_t id, int class_index, double mass_kg, double t_s);
  /// Whether particle `id` has been counted.
  bool Counted(std::int64_t id) const { return counted_.count(id) > 0; }
  /// Mass per bin and class (kg), bin 0 starting at the first crossing.
  std::vector<std::vector<double>> BinnedMass() const;
  /// Total mass counted per class (kg).
  std::vector<double> Total() const;
  /// Rows of the discharge CSV for this run (no header; WriteDischargeHeader writes it).
  void WriteRows(std::ostream& out, std::int64_t seed,
                 const std::vector<double>& diameters_m) const;

 private:
  struct Crossing {
    int class_index = 0;
    double mass_kg = 0.0;
    double t_s = 0.0;
  };
  int classes_ = 0;
  double plane_x_m_ = 0.0;
  double bin_s_ = 0.0;
  std::set<std::int64_t> counted_;
  std::vector<Crossing> crossings_;
};

/// The discharge CSV's header line.
void WriteDischargeHeader(std::ostream& out);

}  // namespace sampleline::dem
