#pragma once

// A size spread within each class (issue 12 item 2), resolved by any pass model that
// simulates one size per class. The study used one size per class; with
// spread s the diameters of class j are uniform by number over [d_j (1 - s), d_j (1 + s)].
// That interval is cut into K equal-width sub-classes [a_k, b_k]; sub-class k carries the
// share w_k = (b_k^4 - a_k^4) / (b^4 - a^4) of the class's mass (number uniform in d, mass
// ~ d^3) and its spheres the diameter whose mass is the sub-class's mean particle mass,
// d_k^3 = (b_k^4 - a_k^4) / (4 (b_k - a_k)). The wrapped model sees K x classes classes
// (each with its own per-class remainder, so mass stays exact) and the result is folded
// back: class j's sample, reject, held and counts are the sums over its sub-classes.

#include <memory>
#include <vector>

#include "dem/dem_config.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::dem {

struct SubClass {
  int parent = 0;
  double diameter_m = 0.0;
  double mass_share = 0.0;  // of the parent class's mass
};

/// The sub-classes of `material`'s classes (parent by parent, K each).
/// @throws std::invalid_argument on a spread outside [0, 1) or K < 1.
std::vector<SubClass> SplitClasses(const plant::MaterialConfig& material,
                                   const SizeSpreadConfig& spread);

class SizeSpreadPassModel final : public plant::CutterPassModel {
 public:
  SizeSpreadPassModel(std::unique_ptr<plant::CutterPassModel> inner, SizeSpreadConfig spread);
  std::string name() const override { return inner_->name(); }
  plant::CutterPassResult Pass(const plant::CutterPassRequest& request) override;

 private:
  std::unique_ptr<plant::CutterPassModel> inner_;
  SizeSpreadConfig spread_;
};

}  // namespace sampleline::dem
