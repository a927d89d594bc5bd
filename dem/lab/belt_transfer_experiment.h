#pragma once

// The virtual segregation experiment (issue 14 item 1; docs/segregation.md, "The particle
// runs"): one primary increment, seed by seed, through the sample belts in the Bullet stage.
//
//   pour      the cutter's discharge chute pours the increment's particles (the plant's
//             size distribution, lab_tools.h PouredClassSequence, each with its own mass)
//             at a uniform rate for the primary's discharge_duration_s onto belt 1 running
//             at its speed (RunningBelt), from an inlet 3 largest diameters above the
//             pile's top (the lab heap's pour, calibration.h); then the pile settles.
//   ride 1    the pile rides belt 1 to its head. A belt without idler vibration carries a
//             resting pile rigidly (Galilean invariance: nothing in the belt's frame
//             changes), so the ride is a rigid translation (ParticleWorld::Translate) that
//             brings the pile's front to the head edge. `dynamic_ride_s` simulates that
//             long of the ride first (the shortcut's check).
//   transfer  the pile falls over belt 1's head (a square edge: at 1.5-3 cm/s the
//             centripetal term v^2 / (g R) of any pulley radius is negligible) onto belt 2,
//             drop_height_m below, running at its speed; skirt plates (steel) along both
//             belts' sides and behind the landing zone keep bouncing grains on the belts. Then
//             the pile settles on belt 2.
//             Grains that landed apart from the pile (the drop's splash: beyond a 3 cm
//             stretch of belt with no grain, kSplashGapM) are taken off belt 2 and counted
//             per class as splashed: the continuum model has no splash (a missing term,
//             docs/segregation.md), so the discharge data hold the pile's body only and
//             time zero is the body's front.
//   ride 2    rigid translation again, the front to belt 2's head edge.
//   discharge the pile leaves over belt 2's head; DischargeCounter counts each particle's
//             mass once when its centre passes the edge's vertical plane, in bins from
//             the first crossing: the CSV `sampleline calibrate segregation` reads.
// A particle that leaves the belts anywhere else (below belt 2 without crossing the head
// plane) is counted as spilled: poured = discharged + splashed + spilled, particle by
// particle.
// Frame: x along the travel, belt 1's head edge at x = 0, its top at z = 0; belt 2's top at
// z = -drop_height_m. SI units.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/dem_config.h"
#include "dem/lab/belt_transfer_active_zone.h"
#include "dem/lab/belt_transfer_discharge.h"
#include "dem/lab/belt_transfer_landing.h"
#include "dem/lab/belt_transfer_pile.h"
#include "plant_models/config.h"

namespace sampleline::dem {

struct BeltTransferSetup {
  /// Material, primary cutter (discharge_duration_s) and belts (speeds, widths,
  /// transfer_time_s): the plant configuration of the run.
  plant::LineConfig line;
  /// Contact law and knobs; time_step_s is replaced by the lab's step (LabTimeStep).
  DemConfig dem;
  /// Particles of the (reduced) increment; its mass follows from the size distribution.
  int particles = 1000;
  double bin_s = 0.25;
  /// Fall from belt 1's top to belt 2's (m); 0: the free fall of belts.transfer_time_s,
  /// g t^2 / 2 (the study gives no transfer geometry: the drop time is the config's figure).
  double drop_height_m = 0.0;
  /// Seconds of belt 1's ride simulated in full before the rigid translation (0: none).
  double dynamic_ride_s = 0.0;
  /// A pile has settled when every particle is slower than this relative to its belt...
  double rest_speed_m_per_s = 0.01;
  /// ... or after this long.
  double settle_max_s = 1.5;
  /// Columns of the stage profiles along the pile.
  int profile_bins = 20;
  /// The active zone (belt_transfer_active_zone.h) during the transfer and the discharge.
  /// Off by default: measured against the full simulation it saves 1.3 x of CPU and moves
  /// the original plant's discharge later in every pair run (0.25-1.6 s at the 50 % mass
  /// time; docs/segregation.md, "Shortcuts"), so it is not yet a substitute for it.
  bool active_zone = false;
  /// Its rest criterion.
  ActiveZoneOptions zone;
};

/// How far the particles moved in belt 1's frame during the dynamic part of the ride.
struct RideCheck {
  double simulated_s = 0.0;
  double rms_displacement_m = 0.0;
  double max_displacement_m = 0.0;
};

struct BeltTransferRun {
  std::uint64_t seed = 0;
  std::vector<double> particle_kg;  // per class: one particle's mass
  std::vector<int> poured_count;    // per class
  std::vector<double> poured_kg;    // per class
  std::vector<int> discharged_count;
  std::vector<int> splashed_count;
  std::vector<double> splashed_kg;
  std::vector<int> spilled_count;
  std::vector<double> spilled_kg;
  std::vector<std::array<double, 3>> spills;  // x, y (m) and time (s) of each spilled particle
  DischargeCounter discharge{1, 0.0, 1.0};
  std::vector<StageProfile> stages;
  /// Every particle's landing on belt 2 against the rigid stream's (belt_transfer_landing.h).
  std::vector<TransferLanding> landings;
  RideCheck ride;
  double drop_height_m = 0.0;
  double ride_1_translation_m = 0.0;  // the kinematic rides' rigid translations
  double ride_2_translation_m = 0.0;
  double pour_s = 0.0, transfer_s = 0.0, discharge_s = 0.0;  // simulated, per phase
  std::int64_t steps = 0;
  std::int64_t particle_steps = 0;          // integrated by the solver
  std::int64_t carried_particle_steps = 0;  // carried by the active zone
  std::int64_t zone_carries = 0, zone_releases = 0;
  /// The active zone's regions: belt 1 behind its head edge, belt 2 beyond the landing
  /// point (the landing point itself) and behind its head edge (m); 0 when off.
  double zone_head_1_m = 0.0, zone_landing_m = 0.0, landing_x_m = 0.0, zone_head_2_m = 0.0;
  double max_wall_penetration_fraction = 0.0;
  double cpu_s = 0.0;  // process CPU time spent in the run
};

/// Runs the experiment for one seed. `progress` (may be empty) gets each phase's name.
/// @throws std::invalid_argument on a non-positive particle count, bin, belt speed, width or
/// discharge duration, or a negative drop height or dynamic ride.
BeltTransferRun RunBeltTransfer(const BeltTransferSetup& setup, std::uint64_t seed,
                                const std::function<void(const std::string&)>& progress = {});

/// Rows `seed,stage,column,x_from_front_m,length_m,top_m,class,mass_kg,mean_height_m` of a
/// run's stage profiles (WriteProfileHeader writes the header).
void WriteProfileRows(std::ostream& out, const BeltTransferRun& run);
void WriteProfileHeader(std::ostream& out);

}  // namespace sampleline::dem
