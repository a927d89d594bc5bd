// The cross-field checks: the one place where a key is checked against another. Each
// error is located at the first of the keys it names that the file (or a --set flag, or a
// sweep value) gave, so the user is sent to a line they wrote. Single-key ranges are in
// the schema table (schema.cc); station constructors only assert their invariants.

#include "scenarios/validate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plant_models/vezin_geometry.h"
#include "scenarios/scenario_error.h"
#include "scenarios/schema.h"

namespace sampleline::scenarios {
namespace {

using detail::FormatNumber;

class Checker {
 public:
  explicit Checker(const Scenario& sc) : sc_(sc) {}

  // Fails at the first of `keys` with a known position (else at the file).
  [[noreturn]] void Fail(std::initializer_list<std::string> keys, double value,
                         const std::string& problem, const std::string& allowed) const {
    Fail(keys, FormatNumber(value), problem, allowed);
  }
  [[noreturn]] void Fail(std::initializer_list<std::string> keys, const std::string& value,
                         const std::string& problem, const std::string& allowed) const {
    for (const std::string& k : keys) {
      if (const auto it = sc_.where.find(k); it != sc_.where.end()) {
        // Blamed on another key than the one the problem is about: say which it is about.
        const std::string about = k == *keys.begin() ? "" : *keys.begin() + ": ";
        throw ScenarioError(it->second.file, it->second.line, it->second.column, k, value,
                            about + problem, allowed);
      }
    }
    throw ScenarioError(sc_.source, 0, 0, *keys.begin(), value, problem, allowed);
  }

 private:
  const Scenario& sc_;
};

void CheckTiming(const Scenario& sc, const Checker& check) {
  const auto& l = sc.line;
  if (l.vezin.start_delay_s >= l.primary.cut_interval_s) {
    check.Fail({"vezin.delay_s", "primary.cut_interval_s"}, l.vezin.start_delay_s,
               "the vezin delay is not shorter than the cut interval (" +
                   FormatNumber(l.primary.cut_interval_s) + " s)",
               "a delay < primary.cut_interval_s");
  }
  // Each vezin cycle must be parked (at the latest by the backup stop) before the next
  // cut's vezin cycle starts, one cut interval later.
  const double vezin_s = l.vezin.run_duration_s + l.vezin.sensor_timeout_s;
  if (vezin_s >= l.primary.cut_interval_s) {
    check.Fail({"vezin.run_s", "vezin.sensor_timeout_s", "primary.cut_interval_s"},
               l.vezin.run_duration_s,
               "with the sensor timeout (" + FormatNumber(l.vezin.sensor_timeout_s) +
                   " s) is not shorter than the cut interval (" +
                   FormatNumber(l.primary.cut_interval_s) + " s)",
               "vezin.run_s + vezin.sensor_timeout_s < primary.cut_interval_s");
  }
  // The run's cycles end at the last cycle's end; a fault after it would never be injected.
  const double end_s = l.primary.first_cut_s + l.cycles * l.primary.cut_interval_s;
  for (std::size_t i = 0; i < l.faults.size(); ++i) {
    const std::string k = "faults[" + std::to_string(i) + "]";
    if (l.faults[i].time_s >= end_s) {
      check.Fail({k + ".time_s", "cycles", "primary.cut_interval_s"}, l.faults[i].time_s,
                 "is after the run's last cycle ends (" + FormatNumber(end_s) + " s)",
                 "a time < primary.first_cut_s + cycles x primary.cut_interval_s");
    }
  }
}

void CheckMaterial(const Scenario& sc, const Checker& check) {
  const auto& m = sc.line.material;
  if (m.bulk_density_kg_per_m3 > m.particle_density_kg_per_m3) {
    check.Fail({"material.bulk_density_g_per_cm3", "material.particle_density_g_per_cm3"},
               m.bulk_density_kg_per_m3 / 1000.0,
               "is above the particle density (" +
                   FormatNumber(m.particle_density_kg_per_m3 / 1000.0) + " g/cm3)",
               "<= material.particle_density_g_per_cm3");
  }
  double largest = 0.0;
  for (const auto& c : m.classes) largest = std::max(largest, c.diameter_m);
  if (largest > m.top_size_m * 1.0000001) {
    check.Fail({"material.top_size_mm", "material.classes"}, m.top_size_m * 1e3,
               "is smaller than the largest class (" + FormatNumber(largest * 1e3) + " mm)",
               ">= the largest class size");
  }
  const auto& f = sc.line.feed;
  const double fines = m.classes.front().mass_fraction;
  if (f.composition_drift > 0.0 &&
      !(f.composition_drift < fines && fines + f.composition_drift < 1.0)) {
    check.Fail({"feed.composition_drift_pct", "material.classes"}, f.composition_drift * 100.0,
               "would take the finest class's fraction (" + FormatNumber(fines * 100.0) +
                   " %) outside (0, 100) %",
               "less than the finest class's fraction and than 100 minus it");
  }
}

// A vezin figure stated at `radius` needs the radius key, and the radius key means nothing
// at another reference (a key that changes nothing would mislead).
void CheckStatedRadius(const Checker& check, const std::string& at_key,
                       const std::string& radius_key, plant::StreamRadius at, double radius_m) {
  const bool at_radius = at == plant::StreamRadius::kRadius;
  if (at_radius && !(radius_m > 0.0)) {
    check.Fail({radius_key, at_key}, radius_m * 1e3, "is not set, but " + at_key + " is 'radius'",
               "a radius > 0 mm with " + at_key + ": radius");
  }
  if (!at_radius && radius_m > 0.0) {
    check.Fail({radius_key, at_key}, radius_m * 1e3,
               "is given, but " + at_key + " is not 'radius', so nothing reads it",
               "0 (not used) unless " + at_key + " is 'radius'");
  }
}

void CheckGeometry(const Scenario& sc, const Checker& check) {
  const auto& l = sc.line;
  CheckStatedRadius(check, "vezin.aperture_at", "vezin.aperture_radius_mm", l.vezin.aperture_at,
                    l.vezin.aperture_radius_m);
  CheckStatedRadius(check, "vezin.cutter_speed_at", "vezin.cutter_speed_radius_mm",
                    l.vezin.cutter_speed_at, l.vezin.cutter_speed_radius_m);
  if (l.primary.aperture_m >= l.feed.stream_width_m + 2 * l.primary.park_clearance_m) {
    check.Fail({"primary.aperture_mm", "feed.stream_width_mm", "primary.park_clearance_mm"},
               l.primary.aperture_m * 1e3, "is wider than the cutter's whole travel",
               "< stream width + 2 park clearances");
  }
  // The vezin cutter is a sector of the rotor whose opening at the radius r_A the aperture
  // is stated at (vezin.aperture_at; by default the stream's inner edge, the effective
  // cutting radius) is the aperture (plant_models/cutter_pass.h, vezin_geometry.h):
  // beta = 2 asin(A / (2 r_A)) exists only for A < 2 r_A. The geometry is the station's
  // (plant_models/stations/vezin.h): the stream's width is measured at its centre r_e + depth / 2.
  const plant::VezinGeometry vg = plant::VezinGeometry::FromConfig(l.vezin);
  const double r_a = plant::ApertureRadiusM(l.vezin);
  if (!std::isfinite(vg.sector_rad())) {
    check.Fail({"vezin.aperture_mm", "vezin.cutting_radius_mm", "vezin.aperture_at",
                "vezin.aperture_radius_mm"},
               l.vezin.aperture_m * 1e3,
               l.vezin.aperture_at == plant::StreamRadius::kInner
                   ? "is not narrower than the diameter of the stream's inner edge (2 x " +
                         FormatNumber(r_a * 1e3) + " mm, the effective cutting radius)"
                   : "is not narrower than twice the radius it is stated at (2 x " +
                         FormatNumber(r_a * 1e3) + " mm, vezin.aperture_at)",
               "< 2 x the radius of vezin.aperture_at");
  } else if (vg.leave_angle_rad() - vg.enter_angle_rad() >= 2 * std::numbers::pi) {
    // The cutter's sector, its lips' tops and the stream's footprint must fit in one turn
    // (vezin.h: the pass window).
    check.Fail({"vezin.stream_width_mm", "vezin.aperture_mm", "vezin.lip_width_mm",
                "vezin.cutting_radius_mm"},
               l.vezin.stream_width_m * 1e3,
               "with the cutter's sector and its lips does not fit in one turn at the stream "
               "centre",
               "sector + 2 lips + stream width / (vezin.cutting_radius_mm + stream depth / 2) "
               "< 2 pi");
  }
  // A set drive torque fixes the rotor's steady speed: torque / drag (rad/s).
  const double steady =
      l.vezin.drive_torque_n_m / l.vezin.rotor_drag_n_m_s * l.vezin.cutting_radius_m;
  if (l.vezin.drive_torque_n_m > 0.0 && steady > 10.0) {
    check.Fail({"vezin.rotor.drive_torque_n_m", "vezin.rotor.drag_n_m_s"}, l.vezin.drive_torque_n_m,
               "drives the cutter to " + FormatNumber(steady) + " m/s",
               "a steady cutter speed (torque / drag x radius) of at most 10 m/s");
  }
  if (sc.pass_model == "dem" || sc.pass_model == "liggghts") {
    // The particle stage's cutter lips reach half the simulated slice plus the margin
    // from the stream centre toward the axis (dem/cutter.cc).
    const double depth = l.vezin.stream_depth_m;
    const double slice =
        sc.dem.vezin_slice_depth_m > 0.0 ? std::min(sc.dem.vezin_slice_depth_m, depth) : depth;
    const double half = 0.5 * slice + sc.dem.lip_margin_m;
    if (!(vg.centre_radius_m() > half)) {
      check.Fail({"vezin.cutting_radius_mm", "dem.lip_margin_m", "dem.vezin_slice_depth_m"},
                 l.vezin.cutting_radius_m * 1e3,
                 "puts the stream centre (" + FormatNumber(vg.centre_radius_m() * 1e3) +
                     " mm) within the particle stage's cutter lips (" + FormatNumber(half * 1e3) +
                     " mm from the stream centre)",
                 "vezin.cutting_radius_mm + stream depth / 2 > dem.vezin_slice_depth_m / 2 + "
                 "dem.lip_margin_m");
    }
  }
}

void CheckTargets(const Scenario& sc, const Checker& check) {
  const auto& l = sc.line;
  for (std::size_t i = 0; i < l.faults.size(); ++i) {
    const auto& f = l.faults[i];
    const std::string k = "faults[" + std::to_string(i) + "].target";
    if (f.kind == plant::FaultConfig::Kind::kFeederTrip) {
      const bool found = std::any_of(l.feed.feeders.begin(), l.feed.feeders.end(),
                                     [&](const auto& fd) { return fd.name == f.target; });
      if (!found) check.Fail({k}, f.target, "no feeder of that name", "a name from feed.feeders");
    }
    if (f.kind == plant::FaultConfig::Kind::kBeltStop && f.target != l.belts.belt_1.name &&
        f.target != l.belts.belt_2.name) {
      check.Fail({k}, f.target, "no belt of that name",
                 l.belts.belt_1.name + " or " + l.belts.belt_2.name);
    }
  }
}

}  // namespace

void ValidateScenario(const Scenario& sc) {
  const Checker check(sc);
  CheckTiming(sc, check);
  CheckMaterial(sc, check);
  CheckGeometry(sc, check);
  CheckTargets(sc, check);
}

}  // namespace sampleline::scenarios
