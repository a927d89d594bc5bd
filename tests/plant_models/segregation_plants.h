#pragma once

// The two plants the segregation fit's test and benchmark use (the study): the original
// configuration (config.h defaults) with the nominal primary increment of the feed make-up,
// 73 t/h * 0.05 m / 0.45 m/s = 2.253 kg; the improved one, 60 t/h, primary cutter
// 0.34 m/s, belt 1 at 0.015 m/s: 2.451 kg.

#include "plant_models/fits/segregation_trip.h"

namespace sampleline::plant {

inline SegregationTrip PlantTrip(bool improved = false) {
  LineConfig line;
  if (improved) {
    line.feed.total_rate_kg_per_s = TonnesPerHourToKgPerS(60.0);
    line.primary.speed_m_per_s = 0.34;
    line.belts.belt_1.speed_m_per_s = 0.015;
  }
  return SegregationTrip::Nominal(line);
}

}  // namespace sampleline::plant
