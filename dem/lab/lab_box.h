#pragma once

// What the virtual lab's two box tests share (the central-flow test, draw_down.h, and the
// box-flow test, box_flow.h): a quasi-2D steel box filled by a level, overlap-free rain of
// the material's size distribution and settled; a drain that removes what leaves the box
// until the rest is at rest; and the flank read off the surface left standing (FitFlank). Each test
// builds its own walls (where the box opens is what tells the two apart).

#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "dem/dem_config.h"
#include "dem/particle_world.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// How the box is filled and settled, and how long its drain may take.
struct LabBoxFill {
  /// Particles enter the rain over the whole box at this mean rate, several per step where
  /// there is room (pour_inlet.h), from 2 top sizes above the bed.
  double fill_interval_s = 2.5e-5;
  double settle_s = 0.1;  // after filling, before the box opens
  /// Drain until every particle is slower than rest_speed, at most this long.
  double drain_max_s = 1.0;
  double rest_speed_m_per_s = 0.01;
  /// A particle that finds no room in the rain waits; longer than this is an error.
  double max_fill_wait_s = 1.0;
};

/// What the fill left in the box.
struct LabBoxBed {
  int particles = 0;
  double highest_top_m = 0.0;  // the highest particle top after settling
  int overlapping_fills = 0;   // entered overlapping a particle already there
  double filled_mass_kg = 0.0;
  std::int64_t steps = 0;
};

/// The walls' height for `sequence` in a box of length x depth: twice the height it fills at
/// the ore's bulk density (the lab's loose fill), plus 4 d_max.
double LabBoxWallHeight(const plant::MaterialConfig& material, const std::vector<double>& diameters,
                        const std::vector<int>& sequence, double length_m, double depth_m);

/// Rains `sequence` into the box [-length/2, length/2] x [-depth/2, depth/2] above z = 0 (its
/// walls already in `world`), then settles it. @throws std::invalid_argument when the rain
/// finds no room for max_fill_wait_s or the bed reaches the walls' top (`test` names the
/// test in the message).
LabBoxBed FillLabBox(ParticleWorld& world, const std::vector<int>& sequence,
                     const std::vector<double>& diameters, double length_m, double depth_m,
                     double wall_height_m, double dt, const LabBoxFill& fill, std::mt19937_64& rng,
                     const char* test);

/// Called every tenth of a second of the drain with the time since the box opened (s) and
/// the particles removed so far: a trace of how the bed comes to rest (or does not).
using DrainTrace = std::function<void(double drain_s, int drained)>;

/// Steps until every particle is at rest (checked every 25 steps after the first 100) or
/// drain_max_s, removing each particle that falls below the floor by 2 d_max. Returns the
/// particles removed; `steps` grows by the steps taken; `at_rest` tells which ended it.
int DrainUntilAtRest(ParticleWorld& world, const LabBoxFill& fill, double d_max, double dt,
                     std::int64_t& steps, bool& at_rest, const DrainTrace& trace = {});

/// A flank read off a surface profile (the highest particle top per bin, bin 0 at the foot:
/// the slot's edge, the gate) as the lab reads a crater or a slump: the angle of the line
/// from the foot at the floor to the rim, where the surface reaches 85 % of the level the bed
/// still stands at after the drain.
/// - The level is the median surface of the third of the bins farthest from the foot, not the
///   level before the box opened: the bed compacts while it drains (by 11 % of its height in
///   the box-flow test at the study's values, 12 % of it out: docs/calibration.md).
/// - The surface is taken as its lower envelope from the far end inwards (each bin no higher
///   than any bin beyond it): a coarse sphere resting on the fines stands a top size proud of
///   them and would otherwise set the rim.
/// - The rim is interpolated between bin centres. A face still standing above the rim in the
///   first bin reads as the line to that bin's centre (about 87 deg for the plant's ore): the
///   bins resolve no steeper.
/// A fit of a straight line to the surface between 15 % and 85 % of the level (the reading
/// before 2026-12-25) takes a face that stands vertical to 75 % of the level and a gently
/// eroded top for a flank of a few degrees: it read 3 deg where the bed stood.
struct Flank {
  double angle_rad = 0.0;
  double level_m = 0.0;  // the far third's median surface
  double rim_m = 0.0;    // from the foot to where the surface reaches 85 % of the level
  int bins = 0;          // whole bins from the foot to the rim (0: the face is within one)
  /// The rim lies in the far third, or beyond: the box is too short for the flank and the
  /// angle is no reading of the material.
  bool bounded_by_wall = false;
};
Flank FitFlank(const std::vector<double>& surface, double bin_m);

/// The bed's level in a box of `length_m` centred at x = 0: the median over bins of `bin_m`
/// of the highest particle top per bin. Not the highest top: one coarse sphere stands a top
/// size proud of the bed (15 mm on a 60 mm bed), so a band of 85 % of the highest top would
/// take the undisturbed bed itself for a flank (docs/calibration.md).
double BedLevel(const ParticleWorld& world, double length_m, double bin_m);

/// The bin width of the box tests' surface profiles: half the larger of the count-median
/// diameter and half the top size (3.75 mm for the plant's ore: a coarse sphere's top lifts
/// one or two bins, not the whole flank).
double LabBoxBin(const plant::MaterialConfig& material, int count);

/// What every box test reports of its bed and its cost, beside its own reading.
struct LabBoxRunStats {
  int particles = 0;           // filled
  double fill_height_m = 0.0;  // the bed's level before the box opens (BedLevel)
  bool at_rest = false;        // the drain ended with every particle at rest (not at drain_max_s)
  /// Particles that entered overlapping one already in the box (counted over all of them).
  int overlapping_fills = 0;
  double filled_mass_kg = 0.0;
  double simulated_s = 0.0;
  std::int64_t particle_steps = 0;
  double wall_s = 0.0;
};

/// One box test, as each test sets it: its walls, where its opening goes, what it reads.
struct LabBoxProcedure {
  const char* test = "";        // names the test in messages
  std::uint64_t fill_salt = 0;  // the rain's random stream is seed ^ fill_salt
  double box_length_m = 0.0;    // the box [-length/2, length/2] x [-depth/2, depth/2]
  double box_depth_m = 0.0;
  LabBoxFill fill;
  /// Adds the floor and walls for walls `wall_height_m` high; returns the wall that opens.
  std::function<int(ParticleWorld& world, double wall_height_m)> add_walls;
  /// The opening wall is moved by this many wall heights (x, y, z) within one step, out of
  /// the way.
  std::array<double, 3> opened_offset_per_wall_height{0.0, 0.0, 0.0};
  /// Optional: the drain's trace, given the world and the surface bin (LabBoxBin).
  std::function<DrainTrace(const ParticleWorld& world, double bin_m)> trace;
  /// Reads the bed left standing, given the surface bin and the top size.
  std::function<void(const ParticleWorld& world, double bin_m, double d_max)> measure;
};

/// The box tests' one procedure: the material's poured sequence for `seed`, walls of
/// LabBoxWallHeight, the rain (FillLabBox), the level before the box opens (BedLevel), the
/// opening, the drain (DrainUntilAtRest), then `measure`. Returns the particles drained;
/// `stats` gets the rest. @throws std::invalid_argument as FillLabBox.
int RunLabBox(const DemConfig& config, const plant::MaterialConfig& material, int count,
              std::uint64_t seed, const LabBoxProcedure& procedure, LabBoxRunStats& stats);

}  // namespace sampleline::dem
