#include "plant_models/pile/belt_2_burden.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "plant_models/pile/pile_body_front.h"
#include "plant_models/pile/segregation.h"
#include "plant_models/pile/segregation_landing.h"

namespace sampleline::plant {

Belt2Burden PredictBelt2Burden(const LineConfig& config, const BurdenShape& shape,
                               double increment_kg) {
  const double v1 = config.belts.belt_1.speed_m_per_s, v2 = config.belts.belt_2.speed_m_per_s;
  if (!(v1 > 0.0 && v2 > 0.0)) {
    throw std::invalid_argument("belt 2 burden: belt speeds must be > 0");
  }
  const double stretched_m = shape.length_m * v2 / v1;
  const SegregationConfig& seg = config.belts.segregation;
  const LandingKernel kernel = LandingKernel::FromConfig(seg);
  // As PileSegregation::Transfer: no kernel without the segregation field.
  if (!seg.enabled || !kernel.Active() || !(increment_kg > 0.0)) {
    return {0.0, stretched_m, 0.0, stretched_m};
  }

  const MaterialConfig& material = config.material;
  PerClass make_up;
  std::vector<double> diameters_m;
  for (const SizeClass& c : material.classes) {
    make_up.push_back(increment_kg * c.mass_fraction);
    diameters_m.push_back(c.diameter_m);
  }
  const double reference_m = PileSegregation::ResolveParameters(seg, material).mean_diameter_m;
  const LandedPile landed =
      LandColumns(DistributeColumns(shape, make_up), stretched_m, diameters_m, reference_m, kernel);
  const double column_m = landed.length_m / static_cast<double>(landed.columns.size());
  const PerClass particle_kg = ClassParticleMasses(material);
  const double front_m = ExpectedBodyFront(landed.columns, column_m, particle_kg, kBodyGapM);
  std::vector<PerClass> back_first(landed.columns.rbegin(), landed.columns.rend());
  const double back_m = ExpectedBodyFront(back_first, column_m, particle_kg, kBodyGapM);
  return {front_m - landed.front_advance_m, std::max(0.0, landed.length_m - front_m - back_m),
          -landed.front_advance_m, landed.length_m};
}

}  // namespace sampleline::plant
