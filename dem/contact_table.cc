#include "dem/contact_table.h"

#include <numbers>
#include <stdexcept>

namespace sampleline::dem {

ContactTable::ContactTable(const ContactLaw& law, const std::vector<double>& class_diameters_m,
                           double particle_density_kg_per_m3)
    : law_(law) {
  for (double d : class_diameters_m) {
    if (!(d > 0.0)) throw std::invalid_argument("ContactTable: class diameter must be > 0");
    const double r = 0.5 * d;
    sides_.push_back({SurfaceKind::kParticle, r,
                      particle_density_kg_per_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r});
  }
  sides_.push_back({SurfaceKind::kSampler, 0.0, 0.0});
  sides_.push_back({SurfaceKind::kBelt, 0.0, 0.0});
  const auto n = sides_.size();
  params_.resize(n * n);
  if (law_.depends_on_overlap()) return;
  for (int i = 0; i < size(); ++i) {
    for (int j = 0; j < size(); ++j) {
      if (IsWall(side(i).kind) && IsWall(side(j).kind)) continue;  // walls never touch
      params_[Index(i, j)] = law_.SolverParams({side(i), side(j), 0.0});
    }
  }
}

}  // namespace sampleline::dem
