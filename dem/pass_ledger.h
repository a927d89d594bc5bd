#pragma once

// The books of a cutter's passes, one ledger for both engines (the Bullet stage,
// bullet_pass_model.h; LIGGGHTS, liggghts/liggghts_pass_model.h; issue 26): what a request
// must hold, what each cutter keeps between passes (spheres resting on its lips and in
// flight, counted per class; the stream's part-sphere remainder; the plant mass one
// simulated sphere stands for), the stream a pass feeds (stream_generator.h, from the
// request's seed), the pass's timing, and every conservation check. An engine only moves
// particles: it keeps where its resting ones are, and counts where each one went.
//
// One pass:
//   1. PassLedger::Open validates the request, refuses a change of the class count or of a
//      sphere's plant mass since this cutter's earlier passes, puts what was in flight after
//      the previous pass to reject (between passes the cutter is out of the stream for most
//      of a turn) and generates the stream over the window;
//   2. the engine moves the particles and counts, per class, what went to the sample and to
//      the reject and what is resting and in flight at the end (PassBooks);
//   3. PassLedger::Close checks, per class (always on), fed + resting_before +
//      in_flight_before = sample + reject + resting_after + in_flight_after, in spheres
//      exactly and in mass (where in flight includes the stream's remainder, less than one
//      sphere per class), and turns counts into masses: counts times one sphere's mass (times
//      the slice multiplicity, 1 for a whole stream).
// PassLedger::EndCycle drains what is in flight when a cutter's cycle ends.

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "dem/cutter.h"
#include "dem/dem_config.h"
#include "dem/stream_generator.h"
#include "kernel/random.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::dem {

/// Free fall from the feed chute to the entry plane and the knife plane, as both engines
/// inject the stream (stream_generator.h gives each particle's own trajectory).
struct EntryKinematics {
  double z_entry_m = 0.0;         // height of the entry plane above the knife edges
  double v_entry_m_per_s = 0.0;   // downward speed there
  double v_knife_m_per_s = 0.0;   // downward speed at the knife plane
  double entry_to_knife_s = 0.0;  // from the entry plane to the knife plane
};

/// The entry plane is `injection_height_m` plus the largest radius above the knife edges
/// (the largest sphere enters whole), at most the drop height.
EntryKinematics EntryFor(double drop_height_m, double injection_height_m, double r_max_m);

/// "vezin cycle 1 pass 1": cycle and pass numbered from 1, as people read them
/// (docs/outputs.md).
std::string PassName(const plant::CutterPassRequest& request);

/// How long a pass is stepped at least, in either engine.
struct PassTiming {
  std::vector<double> diameters_m;  // per class
  double r_max_m = 0.0;             // the largest class's radius
  EntryKinematics entry;
  /// From the knife plane until the largest sphere, falling from there, has passed the lips'
  /// bottom by its diameter.
  double clear_s = 0.0;
  /// The last crossing (or the window's end, if later), plus clear_s and 5 ms.
  double min_end_s = 0.0;
};

/// @pre `stream` has particles (nothing to time otherwise).
PassTiming TimingOf(const plant::CutterPassRequest& request, const GeneratedStream& stream,
                    double injection_height_m);

/// What either engine builds from a request before it moves a particle: the timing, the
/// cutter and its path.
struct PassFrame {
  /// @pre `stream` has particles.
  PassFrame(const plant::CutterPassRequest& request, const GeneratedStream& stream,
            const DemConfig& config);

  const PassTiming timing;
  /// The lips half the simulated slice plus the lip margin long on either side.
  const CutterModel cutter;
  const MotionPath path;
  /// A centre in the throat's footprint above this height is still in the sample chute: the
  /// chute's exit less the largest radius (a sphere leaves it whole).
  const double chute_exit_z_m;
};

/// One pass's books, from PassLedger::Open to PassLedger::Close. Counts are spheres per class.
struct PassBooks {
  plant::CutterKind kind = plant::CutterKind::kVezinRotary;
  std::string what;            // "dem pass (vezin cycle 1 pass 1)": the start of every error
  double slice_depth_m = 0.0;  // configured for this cutter (DemConfig), before clamping
  GeneratedStream stream;      // this pass's particles (stream_generator.h, stream "dem.stream")
  kernel::RandomEngine redraw_rng;  // "dem.stream.redraw": entry points drawn again
  std::vector<std::int64_t> resting_before;
  std::vector<std::int64_t> held_before;  // resting and in flight before the pass
  plant::PerClass remainder_before;       // the stream's, kg
  // The engine's counts. reject starts with what was in flight before the pass.
  std::vector<std::int64_t> sample;
  std::vector<std::int64_t> reject;
  std::vector<std::int64_t> resting;  // after the pass
  std::vector<std::int64_t> flying;   // after the pass
  std::chrono::steady_clock::time_point wall_start;

  /// Nothing fell: nothing disturbed the material on the lips, all of it still rests.
  void KeepResting() { resting = resting_before; }
};

class PassLedger {
 public:
  /// @param engine "dem" or "liggghts": the results' model, and the start of its errors.
  explicit PassLedger(std::string engine) : engine_(std::move(engine)) {}

  /// Step 1 of a pass (above).
  /// @throws std::invalid_argument on a bad request, or a change of the classes or of the
  ///         sphere masses (the particle masses, the simulated slice) between passes.
  PassBooks Open(const plant::CutterPassRequest& request, const DemConfig& config);
  /// Step 3 of a pass: the result, with its wall time since Open.
  /// @throws std::logic_error when spheres or mass are not conserved.
  plant::CutterPassResult Close(const PassBooks& books);
  /// The cycle of `kind`'s cutter ends: the spheres in flight go to reject; those resting
  /// (the engine keeps them) and the stream's remainders are carried into the next cycle.
  /// @throws std::invalid_argument when `class_count` is not the passes' class count.
  plant::CycleEndResult EndCycle(plant::CutterKind kind, std::size_t class_count);

 private:
  /// What one cutter holds between passes.
  struct CutterBook {
    std::size_t class_count = 0;  // 0: no pass yet
    std::vector<std::int64_t> resting_count;
    std::vector<std::int64_t> in_flight_count;
    plant::PerClass remainder_kg;  // of the stream, not yet a whole particle
    plant::PerClass unit_kg;       // plant mass of one simulated sphere
  };

  void Validate(const plant::CutterPassRequest& request, const std::string& what) const;
  /// Refuses a change of the classes or of the sphere masses; sets the book's.
  void CheckClasses(const plant::CutterPassRequest& request, double slice_depth_m,
                    const std::string& what, CutterBook* book) const;

  std::string engine_;
  std::map<plant::CutterKind, CutterBook> books_;
  std::int64_t next_id_ = 0;  // stream particle ids, unique within a model
};

}  // namespace sampleline::dem
