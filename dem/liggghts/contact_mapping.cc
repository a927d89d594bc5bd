#include "dem/liggghts/contact_mapping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "dem/contact_law.h"
#include "dem/hertz_mindlin_contact_law.h"
#include "dem/impulse_contact_law.h"

namespace sampleline::dem::liggghts {
namespace {

std::vector<ContactSide> Sides(const std::vector<double>& diameters_m, double density) {
  std::vector<ContactSide> sides = {{SurfaceKind::kSampler, 0.0, 0.0}};  // kWallType
  for (double d : diameters_m) {
    if (!(d > 0.0)) throw std::invalid_argument("liggghts: a class diameter must be > 0");
    const double r = 0.5 * d;
    sides.push_back(
        {SurfaceKind::kParticle, r, density * 4.0 / 3.0 * std::numbers::pi * r * r * r});
  }
  return sides;
}

// Hertz's K in F = K delta^1.5.
double HertzK(double reduced_radius_m, double effective_modulus_pa) {
  return 4.0 / 3.0 * effective_modulus_pa * std::sqrt(reduced_radius_m);
}

void AppendTable(std::string* out, const char* fix, const char* name, int types,
                 const std::vector<double>& values) {
  char buf[64];
  *out += std::string("fix ") + fix + " all property/global " + name + " peratomtypepair " +
          std::to_string(types);
  for (double v : values) {
    std::snprintf(buf, sizeof buf, " %.9g", v);
    *out += buf;
  }
  *out += "\n";
}

}  // namespace

double PullOffForce(double k, double reduced_radius_m, double effective_modulus_pa) {
  const double c = 2.0 * std::numbers::pi * reduced_radius_m * k;
  const double kh = HertzK(reduced_radius_m, effective_modulus_pa);
  return 4.0 * c * c * c / (27.0 * kh * kh);
}

double CohesionForPullOff(double force_n, double reduced_radius_m, double effective_modulus_pa) {
  const double kh = HertzK(reduced_radius_m, effective_modulus_pa);
  const double c = std::cbrt(27.0 * kh * kh * force_n / 4.0);
  return c / (2.0 * std::numbers::pi * reduced_radius_m);
}

double RestingHertzForce(double k, double reduced_radius_m, double effective_modulus_pa,
                         double load_n) {
  const double c = 2.0 * std::numbers::pi * reduced_radius_m * k;
  const double kh = HertzK(reduced_radius_m, effective_modulus_pa);
  if (load_n < -PullOffForce(k, reduced_radius_m, effective_modulus_pa)) {
    throw std::invalid_argument("SJKR contact: a pull beyond the pull-off force has no rest");
  }
  // With u = sqrt(delta): f(u) = K u^3 - C u^2 - load grows from u* = 2C / 3K (the pull-off
  // point, f <= 0 there) and is >= 0 at C / K + cbrt(max(load, 0) / K).
  double lo = 2.0 * c / (3.0 * kh);
  double hi = c / kh + std::cbrt(std::max(load_n, 0.0) / kh) + 1e-300;
  for (int i = 0; i < 200; ++i) {
    const double u = 0.5 * (lo + hi);
    (kh * u * u * u - c * u * u - load_n > 0.0 ? hi : lo) = u;
  }
  const double u = 0.5 * (lo + hi);
  return kh * u * u * u;
}

std::string ContactModelText(const ContactOptions& o, bool walls) {
  std::string s = "model hertz tangential history cohesion ";
  switch ((walls ? o.walls : o.particles).model) {
    case CohesionModel::kSjkr:
      s += "sjkr";
      break;
    case CohesionModel::kSjkr2:
      s += "sjkr2";
      break;
    case CohesionModel::kEasoCapillary:
      s += "easo/capillary/viscous";
      break;
  }
  s += " rolling_friction ";
  switch (o.rolling) {
    case RollingModel::kCdt:
      s += "cdt";
      break;
    case RollingModel::kEpsd:
      s += "epsd";
      break;
    case RollingModel::kEpsd2:
      s += "epsd2";
      break;
    case RollingModel::kEpsd3:
      s += "epsd3";
      break;
  }
  return s;
}

std::string ContactSettingsText(const ContactOptions& o, bool walls) {
  return (walls ? o.walls : o.particles).tangential_reduce ? " tangential_reduce on" : "";
}

std::string PairStyleCommand(const PairTable& t) {
  return "pair_style gran " + ContactModelText(t.options, false) +
         ContactSettingsText(t.options, false) + "\npair_coeff * *\n";
}

std::string WallGranCommand(const PairTable& t, const std::string& id, const std::string& walls) {
  return "fix " + id + " all wall/gran " + ContactModelText(t.options, true) + " " + walls +
         ContactSettingsText(t.options, true) + "\n";
}

namespace {

// The liquid bridge's volume (m^3) and the radius it is scaled by, as LIGGGHTS 3.8 computes
// them: each sphere gives half its liquid times the share of its surface the other subtends
// (1 - sqrt(1 - r_other^2 / (r_i + r_j)^2)); a wall is dry, with r_j = r_i and the sum r_i.
struct Bridge {
  double volume_m3 = 0.0;
  double r_max_m = 0.0;
  double r_j_m = 0.0;  // r_i for a wall
  double radius_sum_m = 0.0;
};

Bridge MakeBridge(double r_i, double r_j, double liquid_content) {
  Bridge b;
  const bool wall = !(r_j > 0.0);
  b.r_j_m = wall ? r_i : r_j;
  b.radius_sum_m = wall ? r_i : r_i + r_j;
  const double v_i = 4.0 / 3.0 * std::numbers::pi * r_i * r_i * r_i * liquid_content;
  const double v_j = wall ? 0.0 : 4.0 / 3.0 * std::numbers::pi * r_j * r_j * r_j * liquid_content;
  const double sum2 = b.radius_sum_m * b.radius_sum_m;
  b.volume_m3 = 0.5 * v_i * (1.0 - std::sqrt(std::max(0.0, 1.0 - b.r_j_m * b.r_j_m / sum2))) +
                0.5 * v_j * (1.0 - std::sqrt(std::max(0.0, 1.0 - r_i * r_i / sum2)));
  b.r_max_m = std::max(r_i, b.r_j_m);
  return b;
}

}  // namespace

double EasoRuptureGap(double r_i_m, double r_j_m, double liquid_content) {
  return std::cbrt(MakeBridge(r_i_m, r_j_m, liquid_content).volume_m3);
}

double EasoBridgeForce(double surface_tension, double r_i_m, double r_j_m, double liquid_content,
                       double gap_m) {
  const Bridge b = MakeBridge(r_i_m, r_j_m, liquid_content);
  if (b.volume_m3 < 1e-17) return 0.0;  // LIGGGHTS skips bonds below 1e-14 / 1000
  if (gap_m > std::cbrt(b.volume_m3)) return 0.0;
  const double scaled = b.volume_m3 / (b.r_max_m * b.r_max_m * b.r_max_m);
  const double a = -1.1 * std::pow(scaled, -0.53);
  const double bb = -0.0082 * std::log(scaled) + 0.48;
  const double c = 0.0018 * std::log(scaled) + 0.078;
  const double decay = gap_m > 0.0 ? a * gap_m / b.r_max_m : 0.0;
  return std::numbers::pi * surface_tension * std::sqrt(r_i_m * b.r_j_m) *
         (std::exp(decay + bb) + c);
}

PairTable MakePairTable(const DemMaterial& material, const std::vector<double>& diameters_m,
                        double density_kg_per_m3, const ContactOptions& options, SurfaceKind wall) {
  if (!IsWall(wall)) throw std::invalid_argument("liggghts: the wall type must be a wall");
  std::vector<ContactSide> sides = Sides(diameters_m, density_kg_per_m3);
  sides.front().kind = wall;
  const ImpulseContactLaw study(material, ContactKnobs{});  // its adhesion is the study's
  PairTable t;
  t.wall = wall;
  t.options = options;
  t.types = static_cast<int>(sides.size());
  for (const auto& s : sides) {
    t.young_pa.push_back(IsWall(s.kind) ? material.young_boundary_pa : material.young_particle_pa);
    t.poisson.push_back(material.poisson_ratio);
  }
  for (const auto& a : sides) {
    for (const auto& b : sides) {
      t.restitution.push_back(material.restitution);
      if (IsWall(a.kind) && IsWall(b.kind)) {
        // Walls never touch each other; LIGGGHTS still wants every pair.
        t.friction.push_back(0.0);
        t.rolling_friction.push_back(0.0);
        t.cohesion_energy_density_j_per_m3.push_back(0.0);
        continue;
      }
      t.friction.push_back(PairFriction(material, a.kind, b.kind));
      t.rolling_friction.push_back(material.rolling_friction);
      const double force = study.AdhesionForce({a, b, 0.0});
      t.cohesion_energy_density_j_per_m3.push_back(CohesionForPullOff(
          force, Reduced(a.radius_m, b.radius_m), EffectiveModulus(material, a.kind, b.kind)));
    }
  }
  const bool easo_walls = options.walls.model == CohesionModel::kEasoCapillary;
  if (options.particles.model == CohesionModel::kEasoCapillary || easo_walls) {
    // The smallest class with itself (with the wall when the walls use it too): its bridge
    // ruptures at the adhesive distance (V_bond = d^3) and pulls with the study's force in
    // contact.
    const auto smallest = std::min_element(
        sides.begin() + 1, sides.end(),
        [](const ContactSide& x, const ContactSide& y) { return x.radius_m < y.radius_m; });
    const double r = smallest->radius_m, d = material.adhesion_distance_m;
    const double r_other = easo_walls ? 0.0 : r;
    t.liquid_content = d * d * d / std::pow(EasoRuptureGap(r, r_other, 1.0), 3.0);
    const double force =
        study.AdhesionForce({*smallest, easo_walls ? sides.front() : *smallest, 0.0});
    t.surface_tension_n_per_m = force / EasoBridgeForce(1.0, r, r_other, t.liquid_content, 0.0);
    // Every bridge of the smallest class (with the wall, or with its own size) breaks by the
    // adhesive distance; larger ones later, in proportion to their size.
    t.max_separation_ratio = 1.0 + d / (2.0 * r);
    for (std::size_t i = 1; i < sides.size(); ++i) {
      for (std::size_t j = easo_walls ? 0 : 1; j < sides.size(); ++j) {
        const double ri = sides[i].radius_m, rj = j == 0 ? 0.0 : sides[j].radius_m;
        const double cap = (t.max_separation_ratio - 1.0) * (j == 0 ? 2.0 * ri : ri + rj);
        t.adhesion_range_m =
            std::max(t.adhesion_range_m, std::min(cap, EasoRuptureGap(ri, rj, t.liquid_content)));
      }
    }
  }
  return t;
}

double NeighborSkin(const PairTable& t) {
  // Particle pairs: LIGGGHTS' Easo model widens the pair lists itself (by 1.1 x the maximum
  // separation ratio). The mesh walls' lists see the skin only.
  const bool easo_walls = t.options.walls.model == CohesionModel::kEasoCapillary;
  return easo_walls ? std::max(0.001, 1.1 * t.adhesion_range_m) : 0.001;
}

std::string PropertyCommands(const PairTable& t) {
  std::string out;
  char buf[64];
  for (const auto& [fix, name, values] : {std::tuple{"m_young", "youngsModulus", &t.young_pa},
                                          std::tuple{"m_poisson", "poissonsRatio", &t.poisson}}) {
    out += std::string("fix ") + fix + " all property/global " + name + " peratomtype";
    for (double v : *values) {
      std::snprintf(buf, sizeof buf, " %.9g", v);
      out += buf;
    }
    out += "\n";
  }
  AppendTable(&out, "m_rest", "coefficientRestitution", t.types, t.restitution);
  AppendTable(&out, "m_fric", "coefficientFriction", t.types, t.friction);
  AppendTable(&out, "m_roll", "coefficientRollingFriction", t.types, t.rolling_friction);
  const bool easo = t.options.particles.model == CohesionModel::kEasoCapillary ||
                    t.options.walls.model == CohesionModel::kEasoCapillary;
  const bool sjkr = t.options.particles.model != CohesionModel::kEasoCapillary ||
                    t.options.walls.model != CohesionModel::kEasoCapillary;
  if (easo) {
    const auto scalar = [&out](const char* fix, const char* name, double v) {
      char b[128];
      std::snprintf(b, sizeof b, "fix %s all property/global %s scalar %.9g\n", fix, name, v);
      out += b;
    };
    scalar("m_sigma", "surfaceTension", t.surface_tension_n_per_m);
    scalar("m_visc", "fluidViscosity", 0.0);  // the study's adhesion has no viscous part
    scalar("m_liquid", "surfaceLiquidContentInitial", t.liquid_content);
    scalar("m_sep_min", "minSeparationDistanceRatio", 1.01);  // read by the viscous part only
    scalar("m_sep_max", "maxSeparationDistanceRatio", t.max_separation_ratio);
    out += "fix m_angle all property/global contactAngle peratomtype";
    for (int i = 0; i < t.types; ++i) out += " 0";
    out += "\n";
  }
  if (sjkr) {
    AppendTable(&out, "m_coh", "cohesionEnergyDensity", t.types,
                t.cohesion_energy_density_j_per_m3);
  }
  if (t.options.rolling == RollingModel::kEpsd || t.options.rolling == RollingModel::kEpsd3) {
    AppendTable(&out, "m_roll_visc", "coefficientRollingViscousDamping", t.types,
                std::vector<double>(t.rolling_friction.size(), t.options.rolling_viscous_damping));
  }
  if (t.options.rolling == RollingModel::kEpsd3) {
    std::snprintf(buf, sizeof buf, "%.9g", t.options.rolling_stiffness_factor);
    out +=
        std::string("fix m_roll_stiff all property/global rollingStiffness scalar ") + buf + "\n";
  }
  return out;
}

double DefaultTimeStep(const DemConfig& config, const std::vector<double>& diameters_m,
                       double density_kg_per_m3) {
  const std::vector<ContactSide> sides = Sides(diameters_m, density_kg_per_m3);
  const HertzMindlinContactLaw law(config.material, config.knobs);
  double dt = 1.0;
  for (std::size_t i = 1; i < sides.size(); ++i) {  // every particle, with walls and particles
    for (std::size_t j = 0; j < sides.size(); ++j)
      dt = std::min(dt, law.MaxTimeStep(sides[i], sides[j]));
  }
  return dt;
}

}  // namespace sampleline::dem::liggghts
