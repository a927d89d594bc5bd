#pragma once

// The surfaces of one world and their contact law: one side per particle class, then the
// sampler, then the belt; the law's solver parameters cached per pair of sides when they
// do not depend on the overlap.

#include <cstddef>
#include <vector>

#include "dem/contact_law.h"

namespace sampleline::dem {

class ContactTable {
 public:
  /// `law` must outlive the table.
  /// @throws std::invalid_argument on a non-positive class diameter.
  ContactTable(const ContactLaw& law, const std::vector<double>& class_diameters_m,
               double particle_density_kg_per_m3);
  int size() const { return static_cast<int>(sides_.size()); }
  int sampler_index() const { return size() - 2; }
  int belt_index() const { return size() - 1; }
  const ContactSide& side(int index) const { return sides_.at(static_cast<std::size_t>(index)); }
  const ContactLaw& law() const { return law_; }
  /// Solver parameters of a contact between sides a and b at this gap (m).
  BulletContactParams Params(int a, int b, double gap_m = 0.0) const {
    if (!law_.depends_on_overlap()) return params_[Index(a, b)];
    return law_.SolverParams({side(a), side(b), gap_m});
  }
  /// Adhesion force (N) between sides a and b at this gap (m).
  double AdhesionForce(int a, int b, double gap_m) const {
    return law_.AdhesionForce(
        {sides_[static_cast<std::size_t>(a)], sides_[static_cast<std::size_t>(b)], gap_m});
  }

 private:
  std::size_t Index(int a, int b) const {
    return static_cast<std::size_t>(a) * sides_.size() + static_cast<std::size_t>(b);
  }
  const ContactLaw& law_;
  std::vector<ContactSide> sides_;
  std::vector<BulletContactParams> params_;
};

}  // namespace sampleline::dem
