#pragma once

// The study's contact model in LIGGGHTS 3.8 terms (docs/dem.md, "LIGGGHTS: the contact
// model"). Atom type 1 is the sampler's walls, types 2..n+1 the size classes (LIGGGHTS
// wants the smallest type in use to be 1, and the walls are always there).
//
//   normal      `model hertz`: Hertz with E per type and Poisson's ratio per type, the
//               damping that gives the restitution e of every pair (Tsuji/EDEM form);
//   tangential  `tangential history`: Mindlin spring capped by Coulomb with mu per pair;
//   rolling     `rolling_friction epsd2`: elastic-plastic spring, torque capped at
//               mu_r R* F_n (the study's "type C" model without its viscous part);
//   adhesion    `cohesion sjkr`: F = k A while the surfaces overlap (A: the contact area).
//
// LIGGGHTS has no constant-force adhesion acting across a gap. What the study's model fixes
// is the force needed to pull a particle off (f m g, f = 0.58, m the lighter particle); SJKR
// with Hertz gives a pull-off force too: with A = 2 pi R* delta and F_Hertz = K delta^1.5,
// K = 4/3 E* sqrt(R*), the net attraction C delta - K delta^1.5 (C = 2 pi R* k) peaks at
// delta* = (2 C / 3 K)^2 with the value 4 C^3 / (27 K^2). So k is set per type pair for that
// peak to equal f m g: the same pull-off force, acting only in contact (range 0 instead of
// 1.25 mm). tests/liggghts/ pulls a sphere off a plate in LIGGGHTS to check the force.

#include <string>
#include <vector>

#include "dem/dem_config.h"

namespace sampleline::dem::liggghts {

/// Atom type of a size class (0-based index).
inline int ClassType(int class_index) { return class_index + 2; }
inline constexpr int kWallType = 1;

struct PairTable {
  int types = 0;                                         // 1 wall type + n classes
  std::vector<double> young_pa;                          // per type
  std::vector<double> poisson;                           // per type
  std::vector<double> restitution;                       // per pair, row-major types x types
  std::vector<double> friction;                          // per pair
  std::vector<double> rolling_friction;                  // per pair
  std::vector<double> cohesion_energy_density_j_per_m3;  // per pair: SJKR's k
};

/// The table for the classes' diameters (m) and particle density (kg/m3).
/// @throws std::invalid_argument on a diameter <= 0.
PairTable MakePairTable(const DemMaterial& material, const std::vector<double>& diameters_m,
                        double density_kg_per_m3);

/// SJKR's k (J/m3) whose pull-off force against Hertz equals `force_n` for a pair of
/// reduced radius R* and effective modulus E*.
double CohesionForPullOff(double force_n, double reduced_radius_m, double effective_modulus_pa);

/// The largest net attraction SJKR with energy density k gives against Hertz (N): the force
/// that pulls the pair apart (4 C^3 / 27 K^2, see above).
double PullOffForce(double k_j_per_m3, double reduced_radius_m, double effective_modulus_pa);

/// The Hertz (repulsive) force of an SJKR contact at rest under a normal load `load_n`
/// pressing the surfaces together (N; negative: pulling them apart, down to minus the
/// pull-off force): the overlap where K delta^1.5 = load + C delta, on the stable branch
/// (delta > delta*). LIGGGHTS 3.8's Coulomb cap (mu |F_n|) and EPSD2 rolling cap
/// (mu_r R* |F_n|) see this force, not the net load: SJKR adds its cohesion to them only
/// with `tangential_reduce on`, which the pass does not set (the default off). At zero
/// load it is C^3 / K^2, 27/4 of the pull-off force. @throws std::invalid_argument on a
/// load below minus the pull-off force.
double RestingHertzForce(double k_j_per_m3, double reduced_radius_m, double effective_modulus_pa,
                         double load_n);

/// The `fix property/global` lines of the table (youngsModulus ... cohesionEnergyDensity).
std::string PropertyCommands(const PairTable& table);

/// The contact model keywords shared by `pair_style gran` and `fix wall/gran`.
inline constexpr const char* kContactModel =
    "model hertz tangential history cohesion sjkr rolling_friction epsd2";

/// Default LIGGGHTS step: the smallest Hertz contact time of any pair (particle-particle
/// and particle-wall) at the reference impact speed, over 20 steps.
double DefaultTimeStep(const DemConfig& config, const std::vector<double>& diameters_m,
                       double density_kg_per_m3);

}  // namespace sampleline::dem::liggghts
