#pragma once

// The study's contact model in LIGGGHTS 3.8 terms (docs/dem.md, "LIGGGHTS: the contact
// model", where the options are chosen by the single-particle tests). Atom type 1 is the
// walls (the sampler's steel, or the belt), types 2..n+1 the size classes (LIGGGHTS wants
// the smallest type in use to be 1, and the walls are always there).
//
//   normal      `model hertz`: Hertz with E per type and Poisson's ratio per type, the
//               damping that gives the restitution e of every pair (Tsuji/EDEM form);
//   tangential  `tangential history`: Mindlin spring capped by Coulomb with mu per pair;
//   rolling     `rolling_friction epsd2`: elastic-plastic spring, torque capped at
//               mu_r R* F_n (the study's "type C" model without its viscous part);
//   adhesion    particle pairs `cohesion easo/capillary/viscous` (viscosity 0): a force
//               independent of the overlap while in contact, which lasts as a decaying bridge
//               to a rupture gap; walls `cohesion sjkr`, `tangential_reduce on`.
//
// LIGGGHTS has no constant-force adhesion acting across a gap. Easo's capillary bridge is the
// nearest: its contact force is constant, so mapped to the study's f m g (f = 0.58, m the
// lighter particle) it adds f m g to the Hertz force the caps see, as the study's model does;
// but it forms only on contact, decays across the gap, and scales with sqrt(R_i R_j), one
// surface tension for every pair: it is mapped to the smallest class. On walls it crashes
// LIGGGHTS 3.8 (a segfault in its surfacesClose when a sphere nears or touches a mesh edge or a
// primitive wall), so the walls keep SJKR. SJKR pulls with F = k A where the surfaces
// overlap, A the contact area, 2 pi R* delta for an overlap delta; against Hertz (F = K
// delta^1.5, K = 4/3 E* sqrt(R*)) the net attraction C delta - K delta^1.5 (C = 2 pi R* k)
// peaks at delta* = (2 C / 3 K)^2 with the value 4 C^3 / (27 K^2). So k is set per type pair
// for that peak to equal f m g: the same pull-off force, acting only in contact (range 0
// instead of 1.25 mm). tests/liggghts/ pulls a sphere off a plate in LIGGGHTS to check the
// force. At rest SJKR's Hertz force carries 27/4 of it and more, which the caps would see
// with tangential_reduce off; on, they see the net load.

#include <string>
#include <vector>

#include "dem/contact_law.h"
#include "dem/dem_config.h"

namespace sampleline::dem::liggghts {

/// Atom type of a size class (0-based index).
inline int ClassType(int class_index) { return class_index + 2; }
inline constexpr int kWallType = 1;

/// LIGGGHTS 3.8's cohesion models (as Debian packages it: `liggghts -h` lists sjkr, sjkr2,
/// easo/capillary/viscous and washino/capillary/viscous).
enum class CohesionModel {
  /// F = k A while the surfaces overlap, A the exact lens (sphere-sphere) or cap (wall) area.
  kSjkr,
  /// The same with A = 2 pi R* delta, the area to first order: the mapping's closed forms.
  kSjkr2,
  /// Easo's capillary bridge (Soulie et al. 2006) with its viscous part off: a force
  /// independent of the overlap while in contact, pi sigma sqrt(R_i R_j) (e^B + C), that
  /// decays with the gap until the bridge ruptures (EasoContactForce below). Formed on
  /// contact, so it acts across a gap only after one.
  kEasoCapillary,
};

/// LIGGGHTS 3.8's rolling models, each capping the torque at mu_r R* |F_n| (R* = R on a wall):
/// kCdt a constant torque against the relative rotation (Ai et al. 2011's model A); kEpsd
/// the elastic-plastic spring-dashpot of Ai et al. 2011's model C (spring 2.25 k_n mu_r^2 R*^2,
/// dashpot eta_r 2 sqrt(I k_r) while the spring is below the cap); kEpsd2 the spring (k_t R*^2)
/// without a dashpot; kEpsd3 model C with a given stiffness factor.
enum class RollingModel { kCdt, kEpsd, kEpsd2, kEpsd3 };

/// One cohesion model and its `tangential_reduce`: on, its attraction is added to the normal
/// force the Coulomb and rolling caps see (they then see the net load); off (LIGGGHTS'
/// default), they see the repulsive (Hertz) force alone, which with a constant attraction
/// is the study's load plus adhesion.
struct CohesionOptions {
  CohesionModel model = CohesionModel::kSjkr;
  bool tangential_reduce = false;
};

/// The contact options of `pair_style gran` (particle pairs) and `fix wall/gran` (walls),
/// each with its own cohesion (docs/dem.md, "LIGGGHTS: the contact model", where the
/// choice is justified with the single-particle tests).
///
/// The defaults are the choice: particle pairs Easo's bridge with tangential_reduce off (the
/// study's constant force, seen by the caps as the study's model has it: the fines rest on
/// a sphere of their size at the study's 29.9 deg), walls SJKR with tangential_reduce on
/// (Easo's bridge crashes LIGGGHTS 3.8 on mesh walls; SJKR with its cohesion outside the
/// caps holds a sphere on any face up to vertical, with it inside them at the friction angle,
/// the nearer of the two to the study's 41.6 deg), rolling EPSD2 (EPSD and EPSD3 rest it
/// alike; CDT does not).
struct ContactOptions {
  CohesionOptions particles{CohesionModel::kEasoCapillary, false};
  CohesionOptions walls{CohesionModel::kSjkr, true};
  RollingModel rolling = RollingModel::kEpsd2;
  /// kEpsd, kEpsd3: the rolling dashpot's eta_r (Ai et al. 2011 used 0.3). The study gives
  /// none.
  double rolling_viscous_damping = 0.3;
  /// kEpsd3: its spring is this x k_n mu_r^2 R*^2 (kEpsd: 2.25).
  double rolling_stiffness_factor = 2.25;
};

/// `model hertz tangential history cohesion ... rolling_friction ...`: the model keywords
/// of `pair_style gran` (walls false) or of `fix wall/gran` (walls true; before its `mesh`).
std::string ContactModelText(const ContactOptions& options, bool walls);
/// The models' settings (e.g. " tangential_reduce on"; empty for LIGGGHTS' defaults): at the
/// end of `pair_style gran`'s line or of `fix wall/gran`'s (after its meshes).
std::string ContactSettingsText(const ContactOptions& options, bool walls);

struct PairTable;

/// `pair_style gran MODEL SETTINGS` and `pair_coeff * *` (two lines) for the table's options.
std::string PairStyleCommand(const PairTable& table);
/// `fix ID all wall/gran MODEL WALLS SETTINGS` (one line): `walls` is what names the walls,
/// e.g. "mesh n_meshes 1 meshes plate" or "primitive type 1 zplane 0.0".
std::string WallGranCommand(const PairTable& table, const std::string& id,
                            const std::string& walls);

/// Easo's capillary bridge as LIGGGHTS 3.8 computes it (cohesion_model_easo_capillary_
/// viscous.h, contact angle 0, no viscosity): the attraction (N) between a sphere of radius
/// r_i and a sphere of radius r_j (r_j = 0: a dry wall) at the surface gap `gap_m` (<= 0: in
/// contact; the bridge pulls with its contact value whatever the overlap) when each sphere
/// carries `liquid_content` of its volume as liquid; 0 beyond the rupture distance.
double EasoBridgeForce(double surface_tension_n_per_m, double r_i_m, double r_j_m,
                       double liquid_content, double gap_m);
/// The gap (m) at which that bridge ruptures: (1 + theta / 2) V_bond^(1/3) with theta = 0
/// (Lian et al. 1993), V_bond the liquid the two spheres put into it.
double EasoRuptureGap(double r_i_m, double r_j_m, double liquid_content);

struct PairTable {
  int types = 0;  // 1 wall type + n classes
  /// What the wall type (1) is made of: its friction with the particles is this surface's.
  SurfaceKind wall = SurfaceKind::kSampler;
  ContactOptions options;
  std::vector<double> young_pa;                          // per type
  std::vector<double> poisson;                           // per type
  std::vector<double> restitution;                       // per pair, row-major types x types
  std::vector<double> friction;                          // per pair
  std::vector<double> rolling_friction;                  // per pair
  std::vector<double> cohesion_energy_density_j_per_m3;  // per pair: SJKR's k
  /// kEasoCapillary (global in LIGGGHTS, one value for every pair): the surface tension
  /// (N/m), the liquid content (of each sphere's volume), and the separation ratio (gap over
  /// the radii's sum, plus 1) beyond which every bridge breaks.
  double surface_tension_n_per_m = 0.0;
  double liquid_content = 0.0;
  double max_separation_ratio = 0.0;
  /// The largest gap (m) at which any pair attracts: 0 for SJKR (only in contact).
  double adhesion_range_m = 0.0;
};

/// The table for the classes' diameters (m) and particle density (kg/m3), with the wall
/// type made of `wall` (kSampler or kBelt). SJKR's k is set per pair for the study's pull-off
/// force (above). Easo's one surface tension is set so that the bridge of the smallest class
/// with itself (with the wall, when the walls use Easo too) pulls with the study's constant
/// force (the other pairs follow its scaling, sqrt(R_i R_j), not the study's lighter weight),
/// and its liquid content so that this bridge ruptures at the study's adhesive distance.
/// @throws std::invalid_argument on a diameter <= 0 or a wall that is not a wall.
PairTable MakePairTable(const DemMaterial& material, const std::vector<double>& diameters_m,
                        double density_kg_per_m3, const ContactOptions& options = {},
                        SurfaceKind wall = SurfaceKind::kSampler);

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

/// The `fix property/global` lines of the table (youngsModulus ... cohesionEnergyDensity, and
/// what the options' models read).
std::string PropertyCommands(const PairTable& table);

/// The `neighbor` skin (m) a script with this table needs: 1 mm, or more when the walls use
/// Easo's bridge, to keep every wall within its range in the walls' neighbour lists.
double NeighborSkin(const PairTable& table);

/// Default LIGGGHTS step: the smallest Hertz contact time of any pair (particle-particle
/// and particle-wall) at the reference impact speed, over 20 steps.
double DefaultTimeStep(const DemConfig& config, const std::vector<double>& diameters_m,
                       double density_kg_per_m3);

}  // namespace sampleline::dem::liggghts
