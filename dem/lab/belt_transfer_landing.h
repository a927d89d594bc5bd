#pragma once

// Where each particle lands on belt 2 against where the rigid stream would put it (issue 14:
// the transfer's spreading; docs/segregation.md, "The transfer's landing spread").
//
// A pile that left belt 1's head edge as a rigid stream would lie on belt 2 stretched by
// v2 / v1 about the point where its front landed: a particle x1 behind belt 1's head edge
// (x1 < 0) when the transfer starts reaches the edge -x1 / v1 later, falls for
// t_f = sqrt(2 h / g), landing v1 t_f beyond the edge, and rides belt 2 until the pile has
// settled, T after the transfer started:
//
//     x2_rigid = (v2 / v1) x1 + v1 t_f + v2 (T - t_f)
//
// The displacement x2 - x2_rigid (positive: towards belt 2's head) is what the drop, the
// bouncing on belt 2 and the head edge's failure did to that particle: the transfer's
// kernel, class by class, which the continuum model's Transfer lacked.

#include <cstdint>
#include <map>
#include <ostream>
#include <vector>

#include "dem/particle_world.h"

namespace sampleline::dem {

struct TransferLanding {
  enum class Fate { kOnBelt2, kSplashed, kSpilled };
  std::int64_t id = 0;
  int class_index = 0;
  double x1_m = 0.0;            // centre along belt 1 when the transfer starts (head edge at 0)
  double z1_m = 0.0;            // centre above belt 1's top
  double x2_m = 0.0;            // centre along belt 2 once the pile has settled (NaN: spilled)
  double z2_m = 0.0;            // centre above belt 2's top (NaN: spilled)
  double displacement_m = 0.0;  // x2 - x2_rigid (NaN: spilled)
  Fate fate = Fate::kOnBelt2;
};

/// Records the particles at the start of the transfer and measures their landings.
class TransferLandingRecorder {
 public:
  /// Belt speeds (m/s, > 0) and the drop from belt 1's top to belt 2's (m, > 0).
  /// @throws std::invalid_argument otherwise.
  TransferLandingRecorder(double v1_m_per_s, double v2_m_per_s, double drop_height_m);
  /// Every particle's place on belt 1 (top at z = 0) as the transfer starts at `t_s`.
  void Start(const ParticleWorld& world, double t_s);
  /// Every particle's place on belt 2 (top at z = `belt_2_top_z`) at `t_s` after the pile
  /// settled; `splashed` are the slots about to be taken off as splash. The particles
  /// recorded by Start that are no longer in the world are spilled.
  std::vector<TransferLanding> Finish(const ParticleWorld& world, double t_s, double belt_2_top_z,
                                      const std::vector<int>& splashed) const;
  /// Where the rigid stream puts a particle x1 behind belt 1's head edge, `elapsed_s` after
  /// the transfer started (the formula above).
  double RigidLanding(double x1_m, double elapsed_s) const;

 private:
  struct Place {
    int class_index = 0;
    double x1_m = 0.0, z1_m = 0.0;
  };
  double v1_ = 0.0, v2_ = 0.0, fall_s_ = 0.0, t0_ = 0.0;
  std::map<std::int64_t, Place> start_;
};

/// `seed,id,class,diameter_m,x1_m,z1_m,x2_m,z2_m,displacement_m,fate` (fate: on_belt_2,
/// splashed, spilled).
void WriteLandingHeader(std::ostream& out);
void WriteLandingRows(std::ostream& out, std::uint64_t seed,
                      const std::vector<TransferLanding>& landings,
                      const std::vector<double>& diameters_m);

}  // namespace sampleline::dem
