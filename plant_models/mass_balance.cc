#include "plant_models/mass_balance.h"

#include <algorithm>
#include <cmath>

#include "plant_models/per_class.h"

namespace sampleline::plant {

MassBalance MassBalance::Empty(kernel::SimTime time, std::size_t classes) {
  MassBalance b;
  b.time = time;
  b.fed_kg = b.mill_feed_kg = b.primary_cutter_kg = b.belt_1_kg = b.belt_2_kg = b.in_flight_kg =
      b.sample_kg = b.reject_kg = b.reject_returned_kg = Zeros(classes);
  return b;
}

PerClass MassBalance::Accounted() const {
  PerClass sum = Zeros(fed_kg.size());
  for (const PerClass* p : {&mill_feed_kg, &primary_cutter_kg, &belt_1_kg, &belt_2_kg,
                            &in_flight_kg, &sample_kg, &reject_kg}) {
    AddTo(sum, *p);
  }
  return sum;
}

PerClass MassBalance::Residual() const {
  PerClass r = fed_kg;
  const PerClass a = Accounted();
  for (std::size_t j = 0; j < r.size(); ++j) r[j] -= a[j];
  return r;
}

double MassBalance::MaxRelativeResidual() const {
  const PerClass r = Residual();
  double worst = 0.0;
  for (std::size_t j = 0; j < r.size(); ++j) {
    if (fed_kg[j] > 0.0)
      worst = std::max(worst, std::abs(r[j]) / fed_kg[j]);
    else if (r[j] != 0.0)
      worst = std::max(worst, std::abs(r[j]));
  }
  return worst;
}

}  // namespace sampleline::plant
