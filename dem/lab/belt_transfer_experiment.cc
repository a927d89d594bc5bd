#include "dem/lab/belt_transfer_experiment.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>

#include "dem/lab/belt_transfer_belt.h"
#include "dem/lab/belt_transfer_pile.h"
#include "dem/lab/calibration.h"
#include "dem/lab/lab_tools.h"
#include "dem/lab/lab_world.h"
#include "plant_models/config.h"

namespace sampleline::dem {
namespace {

// Skirt plates along both belts' sides up to their heads, and behind belt 2's landing zone
// (assumed: the study gives no transfer geometry): 0.4 m high; belt 2 starts 0.3 m behind
// belt 1's head. (With skirts 0.15 m high and on belt 2 only, 1-4 of 396 fines bounced off
// the belts; fines splash up to ~4 m ahead, so belt 2's head is placed beyond that.)
constexpr double kSkirtHeightM = 0.4;
constexpr double kBelt2TailM = -0.3;
constexpr double kSplashM = 4.0;
// A particle this far below belt 2's top has left the belts.
constexpr double kSinkBelowM = 0.05;
// The active zone's regions (belt_transfer_active_zone.h) reach this many of the largest
// grains beyond the place where something happens: a woken grain forms its contacts
// (Bullet builds them afresh) and the contact network carries an impact's or an edge's
// disturbance a few grains into a pile before it dies out.
constexpr double kZoneGrains = 3.0;

// Distance (m) behind a head edge, or beyond the landing point, over which particles stay
// dynamic: kZoneGrains d_max; plus h / tan(repose) on a pile `h` high at a head edge (the
// pile's front fails along its repose slope as the grains under it leave over the edge,
// so the grains within that run of the edge move); plus the belt's travel in the settle
// time, v t_s (a grain leaving the landing zone has been at rest for t_s only once it is
// that far from the impacts; a grain arriving at an edge has been dynamic for t_s before
// the edge disturbs it).
double ZoneReach(double d_max, double pile_height_m, double repose_rad, double v, double settle_s) {
  return kZoneGrains * d_max + pile_height_m / std::tan(repose_rad) + v * settle_s;
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("belt transfer experiment: " + what);
}

// The speed of the belt a particle at height z rides (belt 1 above half the drop).
double BeltSpeedAt(double z, double v1, double v2, double h) { return z > -0.5 * h ? v1 : v2; }

double MaxSpeedOnBelts(const ParticleWorld& world, double v1, double v2, double h) {
  double top = 0.0;
  for (int s : world.active()) {
    btVector3 v = world.Velocity(s);
    const double belt = BeltSpeedAt(static_cast<double>(world.Position(s).z()), v1, v2, h);
    v.setX(v.x() - static_cast<btScalar>(belt));
    top = std::max(top, static_cast<double>(v.length()));
  }
  return top;
}

// Height of the highest particle centre near the inlet that rests on the pile (slower than
// 5 cm/s relative to belt 1, RestingTop's threshold): where the next particle enters above.
double RestingTopNear(const ParticleWorld& world, double x, double reach, double v1) {
  double top = 0.0;
  for (int s : world.active()) {
    const btVector3 p = world.Position(s);
    btVector3 v = world.Velocity(s);
    v.setX(v.x() - static_cast<btScalar>(v1));
    if (std::fabs(static_cast<double>(p.x()) - x) < reach && v.length() < 0.05f) {
      top = std::max(top, static_cast<double>(p.z()));
    }
  }
  return top;
}

void TranslateAll(ParticleWorld& world, double dx) {
  for (int s : world.active()) world.Translate(s, btVector3(static_cast<btScalar>(dx), 0, 0));
}

void RequireValid(const BeltTransferSetup& setup) {
  const plant::BeltConfig& b1 = setup.line.belts.belt_1;
  const plant::BeltConfig& b2 = setup.line.belts.belt_2;
  Require(setup.particles > 0, "need particles > 0");
  Require(setup.bin_s > 0.0, "need bin_s > 0");
  Require(b1.speed_m_per_s > 0.0 && b2.speed_m_per_s > 0.0, "belt speeds must be > 0");
  Require(b1.width_m > 0.0 && b2.width_m > 0.0, "belt widths must be > 0");
  Require(setup.line.primary.discharge_duration_s > 0.0,
          "the primary's discharge_duration_s must be > 0");
  Require(setup.drop_height_m >= 0.0 && setup.dynamic_ride_s >= 0.0,
          "drop height and dynamic ride must be >= 0");
  Require(setup.profile_bins > 0 && setup.settle_max_s > 0.0 && setup.rest_speed_m_per_s > 0.0,
          "need profile_bins, settle_max_s and rest_speed > 0");
}

// The run's tallies sized for `classes`, and the poured sequence's counts and masses.
// Returns the sequence's bulk volume (m^3).
double StartTallies(BeltTransferRun& run, const LabWorld& lab, std::size_t classes,
                    const std::vector<int>& sequence, double bulk_density_kg_per_m3) {
  run.poured_count.assign(classes, 0);
  for (std::size_t c = 0; c < classes; ++c) {
    run.particle_kg.push_back(lab.table.side(static_cast<int>(c)).mass_kg);
  }
  run.poured_kg.assign(classes, 0.0);
  run.discharged_count.assign(classes, 0);
  run.splashed_count.assign(classes, 0);
  run.splashed_kg.assign(classes, 0.0);
  run.spilled_count.assign(classes, 0);
  run.spilled_kg.assign(classes, 0.0);
  double volume = 0.0;
  for (int c : sequence) {
    const double m = lab.table.side(c).mass_kg;
    ++run.poured_count[static_cast<std::size_t>(c)];
    run.poured_kg[static_cast<std::size_t>(c)] += m;
    volume += m / bulk_density_kg_per_m3;
  }
  return volume;
}

// Where the inlet and the belts' ends are along x (m; belt 1's head at 0).
struct TransferLayout {
  double x_inlet = 0.0;
  double tail_1 = 0.0;
  double length_1 = 0.0;  // the pile's length on belt 1, at most
  double x_head_2 = 0.0;
};

TransferLayout Layout(const BeltTransferSetup& setup, double volume, double d_max) {
  const plant::MaterialConfig& material = setup.line.material;
  const double v1 = setup.line.belts.belt_1.speed_m_per_s;
  const double v2 = setup.line.belts.belt_2.speed_m_per_s;
  const double pour_s = setup.line.primary.discharge_duration_s;
  TransferLayout layout;
  // The inlet: far enough behind belt 1's head that the pile (a cone at the angle of
  // repose at most, drawn out by v1 T, pile_shape.h) stays on the belt while it forms.
  const double r_cone =
      std::cbrt(3.0 * volume / (std::numbers::pi * std::tan(material.repose_angle_rad)));
  layout.x_inlet = -(v1 * pour_s + r_cone + 2.0 * d_max);
  // (Room behind for the dynamic ride's check: the pile is first moved back by its travel.)
  layout.tail_1 = layout.x_inlet - 2.0 * r_cone - 0.05 - v1 * setup.dynamic_ride_s;
  // Belt 2's head, beyond the settled pile: drawn out v2 / v1 times, plus settling travel
  // and the splash of the drop.
  layout.length_1 = v1 * pour_s + 2.0 * r_cone;
  layout.x_head_2 =
      kSplashM + 1.5 * (v2 / v1) * layout.length_1 + v2 * (2.0 * setup.settle_max_s + 1.0);
  return layout;
}

// Skirt plates along both sides of a belt `width_m` wide from x0 to x1, from its top z0 up.
void AddSideSkirts(ParticleWorld& world, double x0, double x1, double width_m, double z0) {
  const double half = 0.5 * width_m;
  for (double side : {-1.0, 1.0}) {
    const double y0 = side < 0 ? -half - 0.01 : half;
    world.AddWall(Box(x0, x1, y0, y0 + 0.01, z0, z0 + kSkirtHeightM), SurfaceKind::kSampler,
                  IdentityPose(), false);
  }
}

// The experiment's world while it runs: the particles, the two belts, the clock, the
// discharge counter and the active zone; Step advances them all and takes off the
// particles that left the belts.
struct TransferRig {
  const BeltTransferSetup& setup;
  ParticleWorld& world;
  RunningBelt& belt_1;
  RunningBelt& belt_2;
  DischargeCounter& counter;
  std::optional<ActiveZone>& zone;  // during the transfer and the discharge, when on
  BeltTransferRun& run;
  double dt = 0.0;
  double v1 = 0.0;
  double v2 = 0.0;
  double h = 0.0;
  double t = 0.0;
  bool counting = false;
  std::vector<int> slots{};  // a copy of the active slots: Step removes particles from them

  void Step() {
    belt_1.Hold();
    belt_2.Hold();
    world.Step();
    t += dt;
    if (counting) counter.Observe(world, t);
    slots = world.active();
    for (int s : slots) {
      if (static_cast<double>(world.Position(s).z()) > -h - kSinkBelowM) continue;
      const Particle& p = world.particle(s);
      const auto c = static_cast<std::size_t>(p.class_index);
      if (counter.Counted(p.id)) {
        ++run.discharged_count[c];
      } else {
        ++run.spilled_count[c];
        run.spilled_kg[c] += p.mass_kg;
        const btVector3 x = world.Position(s);
        run.spills.push_back({static_cast<double>(x.x()), static_cast<double>(x.y()), t});
      }
      world.RemoveParticle(s);
    }
    if (zone) zone->AfterStep();
  }

  // Steps until every particle moves with its belt (belt 1 at speed_v1), or for cap_s.
  void Settle(double speed_v1, double cap_s) {
    const auto cap = static_cast<std::int64_t>(std::ceil(cap_s / dt));
    for (std::int64_t i = 0; i < cap; ++i) {
      Step();
      if (i % 25 == 24 && MaxSpeedOnBelts(world, speed_v1, v2, h) < setup.rest_speed_m_per_s) break;
    }
  }
};

// Pour: one particle every pour_s / N, at the inlet's small disk (the lab heap's inlet).
void Pour(TransferRig& rig, const std::vector<int>& sequence, std::uint64_t seed, double x_inlet,
          double d_max) {
  const double pour_s = rig.setup.line.primary.discharge_duration_s;
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double interval = pour_s / static_cast<double>(sequence.size());
  std::size_t poured = 0;
  double top = 0.0;
  std::int64_t k = 0;
  while (poured < sequence.size()) {
    while (poured < sequence.size() && static_cast<double>(poured) * interval <= rig.t + 1e-12) {
      const double rho = 0.75 * d_max * std::sqrt(unit(rng));
      const double phi = 2.0 * std::numbers::pi * unit(rng);
      PourParticle(rig.world, sequence[poured], static_cast<std::int64_t>(poured),
                   x_inlet + rho * std::cos(phi), rho * std::sin(phi), top + 3.0 * d_max);
      ++poured;
    }
    rig.Step();
    if (++k % 50 == 0) top = RestingTopNear(rig.world, x_inlet, 3.0 * d_max, rig.v1);
  }
}

// Ride 1's dynamic part (the check): how far the particles move relative to belt 1.
void DynamicRide(TransferRig& rig) {
  ParticleWorld& world = rig.world;
  const double v1 = rig.v1;
  const double ride_s = rig.setup.dynamic_ride_s;
  // Back by the ride's travel first, so that the whole ride happens on belt 1 (a
  // uniform endless belt: where its resting pile sits on it changes nothing).
  TranslateAll(world, -v1 * ride_s);
  std::vector<std::pair<int, btVector3>> start;
  const double t0 = rig.t;
  for (int s : world.active()) start.emplace_back(s, world.Position(s));
  const auto n = static_cast<std::int64_t>(std::llround(ride_s / rig.dt));
  for (std::int64_t i = 0; i < n; ++i) rig.Step();
  double sum = 0.0;
  std::size_t j = 0;
  for (const auto& [s, x0] : start) {
    if (!std::binary_search(world.active().begin(), world.active().end(), s)) continue;
    ++j;
    btVector3 d = world.Position(s) - x0;
    d.setX(d.x() - static_cast<btScalar>(v1 * (rig.t - t0)));
    const double moved = static_cast<double>(d.length());
    sum += moved * moved;
    rig.run.ride.max_displacement_m = std::max(rig.run.ride.max_displacement_m, moved);
  }
  rig.run.ride.simulated_s = rig.t - t0;
  rig.run.ride.rms_displacement_m = j ? std::sqrt(sum / static_cast<double>(j)) : 0.0;
}

// Transfer: until belt 1 is empty and the pile has settled on belt 2; the splash is taken
// off and the landings recorded.
void Transfer(TransferRig& rig, double d_max, double length_1) {
  ParticleWorld& world = rig.world;
  BeltTransferRun& run = rig.run;
  const double v1 = rig.v1;
  const double h = rig.h;
  const ActiveZoneOptions& zone_options = rig.setup.zone;
  TransferLandingRecorder landing(v1, rig.v2, h);
  landing.Start(world, rig.t);
  if (rig.setup.active_zone) {
    rig.zone.emplace(world, v1, rig.v2, -h, 0.5 * d_max, zone_options);
    const double repose = rig.setup.line.material.repose_angle_rad;
    // Belt 1's pile fails at its head edge; the stream leaving the edge (at v1) lands
    // v1 sqrt(2 h / g) beyond it, where the impacts stir belt 2's layer.
    run.zone_head_1_m =
        ZoneReach(d_max, PileTop(run.stages.front()), repose, v1, zone_options.settle_s);
    run.landing_x_m = v1 * std::sqrt(2.0 * h / plant::kGravityMPerS2);
    run.zone_landing_m = ZoneReach(d_max, 0.0, repose, rig.v2, zone_options.settle_s);
    rig.zone->SetRegions(
        {{0, -run.zone_head_1_m, 1e300}, {1, -1e300, run.landing_x_m + run.zone_landing_m}});
  }
  const double t_transfer = rig.t;
  const double cap_s = (length_1 + 0.2) / v1 + 10.0;
  auto on_belt_1 = [&] {
    for (int s : world.active()) {
      if (static_cast<double>(world.Position(s).z()) > -0.5 * h) return true;
    }
    return false;
  };
  while (on_belt_1()) {
    for (int i = 0; i < 25; ++i) rig.Step();
    if (rig.t - t_transfer > cap_s) {
      throw std::runtime_error("belt transfer experiment: particles still on belt 1 after " +
                               std::to_string(rig.t - t_transfer) + " s of transfer");
    }
  }
  rig.Settle(rig.v2, rig.setup.settle_max_s);
  run.transfer_s = rig.t - t_transfer;
  const std::vector<int> splashed = ApartFromTheHeap(world);  // taken off in this order
  std::vector<int> splashed_sorted = splashed;
  std::sort(splashed_sorted.begin(), splashed_sorted.end());
  run.landings = landing.Finish(world, rig.t, -h, splashed_sorted);
  for (int s : splashed) {
    const Particle& p = world.particle(s);
    ++run.splashed_count[static_cast<std::size_t>(p.class_index)];
    run.splashed_kg[static_cast<std::size_t>(p.class_index)] += p.mass_kg;
    world.RemoveParticle(s);
  }
}

// Ride 2 and the discharge over belt 2's head, until no particle is left.
void Discharge(TransferRig& rig, double d_max, double x_head_2) {
  ParticleWorld& world = rig.world;
  BeltTransferRun& run = rig.run;
  run.ride_2_translation_m = std::max(0.0, x_head_2 - 0.002 - PileFront(world));
  TranslateAll(world, run.ride_2_translation_m);
  if (rig.zone) {
    rig.zone->Rekey();
    run.zone_head_2_m =
        ZoneReach(d_max, PileTop(run.stages.back()), rig.setup.line.material.repose_angle_rad,
                  rig.v2, rig.setup.zone.settle_s);
    rig.zone->SetRegions({{1, x_head_2 - run.zone_head_2_m, 1e300}});
  }
  rig.counting = true;
  const double t_discharge = rig.t;
  const double discharge_cap_s = (run.stages.back().length_m + 0.2) / rig.v2 + 10.0;
  while (!world.active().empty()) {
    rig.Step();
    if (rig.t - t_discharge > discharge_cap_s) {
      throw std::runtime_error(
          "belt transfer experiment: " + std::to_string(world.active().size()) +
          " particles still on belt 2 after " + std::to_string(rig.t - t_discharge) +
          " s of discharge");
    }
  }
  run.discharge_s = rig.t - t_discharge;
}

}  // namespace

BeltTransferRun RunBeltTransfer(const BeltTransferSetup& setup, std::uint64_t seed,
                                const std::function<void(const std::string&)>& progress) {
  const plant::MaterialConfig& material = setup.line.material;
  const plant::BeltConfig& b1 = setup.line.belts.belt_1;
  const plant::BeltConfig& b2 = setup.line.belts.belt_2;
  RequireValid(setup);
  const std::clock_t cpu_start = std::clock();
  auto say = [&](const std::string& what) {
    if (progress) progress(what);
  };

  DemConfig config = setup.dem;
  config.time_step_s = LabTimeStep(config, material);
  const std::vector<double> diameters = ClassDiameters(material);
  const std::size_t classes = diameters.size();
  LabWorld lab(config, diameters, material.particle_density_kg_per_m3, config.threads);
  ParticleWorld& world = lab.world;
  const double v1 = b1.speed_m_per_s;
  const double v2 = b2.speed_m_per_s;
  const double t_drop = setup.line.belts.transfer_time_s;
  const double h = setup.drop_height_m > 0.0 ? setup.drop_height_m
                                             : 0.5 * plant::kGravityMPerS2 * t_drop * t_drop;
  Require(h > 0.0, "no drop height: set drop_height_m or belts.transfer_time_s > 0");

  BeltTransferRun run;
  run.seed = seed;
  run.drop_height_m = h;
  const std::vector<int> sequence = PouredClassSequence(material, setup.particles, seed);
  const double volume = StartTallies(run, lab, classes, sequence, material.bulk_density_kg_per_m3);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const TransferLayout layout = Layout(setup, volume, d_max);
  RunningBelt belt_1(world, layout.tail_1, 0.0, b1.width_m, 0.0, v1);
  AddSideSkirts(world, layout.tail_1, 0.0, b1.width_m, 0.0);
  RunningBelt belt_2(world, kBelt2TailM, layout.x_head_2, b2.width_m, -h, v2);
  AddSideSkirts(world, kBelt2TailM, layout.x_head_2, b2.width_m, -h);
  const double half = 0.5 * b2.width_m;
  world.AddWall(
      Box(kBelt2TailM - 0.01, kBelt2TailM, -half - 0.01, half + 0.01, -h, -h + kSkirtHeightM),
      SurfaceKind::kSampler, IdentityPose(), false);
  DischargeCounter counter(static_cast<int>(classes), layout.x_head_2, setup.bin_s);
  std::optional<ActiveZone> zone;
  TransferRig rig{setup, world, belt_1, belt_2, counter, zone, run, config.time_step_s, v1, v2, h};

  say("pour");
  Pour(rig, sequence, seed, layout.x_inlet, d_max);
  rig.Settle(v1, setup.settle_max_s);
  run.pour_s = rig.t;
  run.stages.push_back(ProfileOnBelt(world, "belt_1", 0.0, setup.profile_bins, classes));

  // Ride 1: the dynamic part (the check), then the rigid translation to the head.
  if (setup.dynamic_ride_s > 0.0) {
    say("dynamic ride");
    DynamicRide(rig);
  }
  run.ride_1_translation_m = std::max(0.0, -0.002 - PileFront(world));
  TranslateAll(world, run.ride_1_translation_m);

  say("transfer");
  Transfer(rig, d_max, layout.length_1);
  run.stages.push_back(ProfileOnBelt(world, "belt_2", -h, setup.profile_bins, classes));

  say("discharge");
  Discharge(rig, d_max, layout.x_head_2);
  run.discharge = counter;
  run.steps = world.stats().steps;
  run.particle_steps = world.stats().particle_steps;
  run.carried_particle_steps = world.stats().carried_particle_steps;
  if (zone) {
    run.zone_carries = zone->carries();
    run.zone_releases = zone->releases();
  }
  run.max_wall_penetration_fraction = world.stats().max_wall_penetration_fraction;
  run.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return run;
}

void WriteProfileHeader(std::ostream& out) {
  out << "seed,stage,column,x_from_front_m,length_m,top_m,class,mass_kg,mean_height_m\n";
}

void WriteProfileRows(std::ostream& out, const BeltTransferRun& run) {
  out << std::setprecision(9);
  for (const StageProfile& stage : run.stages) {
    for (std::size_t i = 0; i < stage.columns.size(); ++i) {
      const PileColumn& c = stage.columns[i];
      for (std::size_t k = 0; k < c.mass_kg.size(); ++k) {
        out << run.seed << "," << stage.stage << "," << i << "," << c.x_from_front_m << ","
            << c.length_m << "," << c.top_m << "," << k << "," << c.mass_kg[k] << ","
            << c.mean_height_m[k] << "\n";
      }
    }
  }
}

}  // namespace sampleline::dem
