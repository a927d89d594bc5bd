#include "plant_models/fits/segregation_trip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plant_models/per_class.h"
#include "plant_models/pile/pile_shape.h"

namespace sampleline::plant {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("segregation trip: " + what);
}

}  // namespace

SegregationTrip SegregationTrip::FromLine(const LineConfig& line, const PerClass& increment_kg) {
  SegregationTrip trip;
  trip.material = line.material;
  trip.primary = line.primary;
  trip.belts = line.belts;
  trip.increment_kg = increment_kg;
  return trip;
}

SegregationTrip SegregationTrip::Nominal(const LineConfig& line) {
  const double kg = NominalPrimaryIncrementKg(line);
  PerClass increment;
  for (const SizeClass& c : line.material.classes) increment.push_back(kg * c.mass_fraction);
  return FromLine(line, increment);
}

PerClass DischargeCurves::Total() const {
  PerClass total;
  for (const PerClass& bin : mass_kg) {
    if (total.empty()) total.assign(bin.size(), 0.0);
    AddTo(total, bin);
  }
  return total;
}

DischargeCurves BinDischarge(const std::vector<PerClass>& columns, double column_m,
                             double speed_m_per_s, double bin_s, int min_bins, double zero_s) {
  Require(bin_s > 0.0 && std::isfinite(bin_s), "bin must be > 0 s, got " + std::to_string(bin_s));
  Require(speed_m_per_s > 0.0, "belt 2 speed must be > 0");
  Require(column_m > 0.0, "column length must be > 0");
  Require(!columns.empty(), "no columns to discharge");
  const std::size_t classes = columns.front().size();
  Require(zero_s >= 0.0 && std::isfinite(zero_s), "time zero must be >= 0");
  const double column_s = column_m / speed_m_per_s;
  const double tail_s = column_s * static_cast<double>(columns.size()) - zero_s;
  // Bins up to the tail (a bin ending within 1e-9 of it is the last).
  const int bins =
      std::max({min_bins, 1, static_cast<int>(std::ceil(tail_s / bin_s * (1.0 - 1e-12)))});
  DischargeCurves out;
  out.bin_s = bin_s;
  out.mass_kg.assign(static_cast<std::size_t>(bins), PerClass(classes, 0.0));
  for (std::size_t i = 0; i < columns.size(); ++i) {
    // The column crosses over [t0, t1] from time zero; bin 0 also takes what crosses
    // before zero (t < 0).
    const double t0 = column_s * static_cast<double>(i) - zero_s;
    const double t1 = t0 + column_s;
    const int first = t0 <= 0.0 ? 0 : static_cast<int>(std::floor(t0 / bin_s));
    const int last = std::clamp(static_cast<int>(std::floor(t1 / bin_s)), 0, bins - 1);
    // Shares of the column in each bin it overlaps; the last overlapped bin takes the
    // remainder so that the column's mass is kept exactly.
    double given = 0.0;
    for (int b = first; b <= last; ++b) {
      const double from = b == 0 ? t0 : std::max(t0, bin_s * b);
      double share = (std::min(t1, bin_s * (b + 1)) - from) / column_s;
      share = std::clamp(share, 0.0, 1.0 - given);
      if (b == last) share = 1.0 - given;
      given += share;
      for (std::size_t c = 0; c < classes; ++c) out.mass_kg[b][c] += share * columns[i][c];
    }
  }
  return out;
}

DischargeCurves SimulateDischarge(const SegregationTrip& trip, const SegregationConfig& config,
                                  const SegregationOptions& options, double bin_s, int min_bins) {
  const BeltConfig& b1 = trip.belts.belt_1;
  const BeltConfig& b2 = trip.belts.belt_2;
  Require(b1.speed_m_per_s > 0.0 && b2.speed_m_per_s > 0.0, "belt speeds must be > 0");
  Require(trip.increment_kg.size() == trip.material.classes.size(),
          "the increment needs one mass per size class");
  double mass = 0.0;
  for (double m : trip.increment_kg) mass += m;
  Require(mass > 0.0, "the increment's mass must be > 0");
  const BurdenShape shape = ShapeBurden(
      mass / trip.material.bulk_density_kg_per_m3, trip.material.repose_angle_rad, b1.speed_m_per_s,
      trip.primary.discharge_duration_s, b1.width_m, std::max(config.grid_cells, 1));
  PileSegregation pile(config, trip.material, options);
  pile.Lay(shape.length_m, b1.width_m, DistributeColumns(shape, trip.increment_kg));
  const double shear = pile.parameters().belt_shear_rate_1_per_s;
  if (trip.primary.discharge_duration_s > 0.0) pile.FormHeap(trip.primary.discharge_duration_s);
  pile.Evolve(std::max(0.0, b1.length_m - shape.front_offset_m) / b1.speed_m_per_s, shear);
  pile.Transfer(b2.speed_m_per_s / b1.speed_m_per_s, trip.belts.transfer_time_s);
  pile.Evolve(b2.length_m / b2.speed_m_per_s, shear);
  const std::vector<PerClass> columns = pile.ColumnMass();
  const double column_m = pile.length_m() / pile.columns();
  const double first_m =
      ExpectedBodyFront(columns, column_m, ClassParticleMasses(trip.material), trip.body_gap_m);
  return BinDischarge(columns, column_m, b2.speed_m_per_s, bin_s, min_bins,
                      first_m / b2.speed_m_per_s);
}

}  // namespace sampleline::plant
