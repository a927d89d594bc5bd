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

PairTable MakePairTable(const DemMaterial& material, const std::vector<double>& diameters_m,
                        double density_kg_per_m3) {
  const std::vector<ContactSide> sides = Sides(diameters_m, density_kg_per_m3);
  const ImpulseContactLaw study(material, ContactKnobs{});  // its adhesion is the study's
  PairTable t;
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
  return t;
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
  AppendTable(&out, "m_coh", "cohesionEnergyDensity", t.types, t.cohesion_energy_density_j_per_m3);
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
