#pragma once

// The LIGGGHTS reference engine behind plant::CutterPassModel (issue 13, docs/dem.md,
// "LIGGGHTS"). The same pass as BulletPassModel (bullet_pass_model.h), in the same order:
//   1. material still in flight after this cutter's previous pass goes to reject;
//   2. the stream over the window becomes the same particles (stream_generator.h, the same
//      seed and random streams), entering as in the Bullet stage (entry_plan.h);
//   3. particles resting on the lips after earlier passes are put back on the lips;
//   4. LIGGGHTS runs the pass as its own process (pass_script.h: the lips and the sample
//      chute are STL meshes of CutterModel's corner points moving with the plant's motion
//      samples; the study's Hertz-Mindlin model, contact_mapping.h);
//   5. its dump is read back (bounds-checked) and every particle classified with the Bullet
//      stage's classifier: the first time its centre is seen below the lip bottom, traced
//      back along its free fall to the lip bottom, CutterModel::InThroat at the cutter's
//      pose then says whether it entered the chute (else reject); in the chute it is sample
//      once it is below the chute's exit or out of the throat's footprint; a particle that
//      left the domain is reject; one still on the lips or in the chute at the end is
//      resting if it has been slower than the rest speed relative to the cutter for the
//      rest duration, else in flight.
// Step 1, the stream of step 2, the counts and the conservation checks are the pass
// ledger's (pass_ledger.h), the Bullet stage's too; this engine moves the particles.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dem/liggghts/entry_plan.h"
#include "dem/liggghts/liggghts_config.h"
#include "dem/pass_ledger.h"
#include "dem/pass_leftovers.h"
#include "plant_models/cutter_pass.h"

namespace sampleline::dem::liggghts {

/// What one pass cost (compare-pass and the benchmark read it).
struct LiggghtsPassCost {
  std::int64_t particles = 0;  // created in LIGGGHTS (stream + held)
  std::int64_t steps = 0;
  std::int64_t particle_steps = 0;  // sum over slices of the particles in the domain
  std::int64_t redraws = 0;
  double time_step_s = 0.0;
  double simulated_s = 0.0;
  double wall_s = 0.0;  // of the LIGGGHTS process
  std::filesystem::path dir;
  /// The particles in the domain at the last frame (resting and in flight),
  /// pass_leftovers.h.
  std::vector<LeftParticle> left;
};

class LiggghtsPassModel : public plant::CutterPassModel {
 public:
  /// @throws std::invalid_argument on a bad configuration.
  explicit LiggghtsPassModel(LiggghtsConfig config);
  ~LiggghtsPassModel() override;
  LiggghtsPassModel(const LiggghtsPassModel&) = delete;
  LiggghtsPassModel& operator=(const LiggghtsPassModel&) = delete;

  std::string name() const override { return "liggghts"; }
  /// @throws std::invalid_argument on a bad request, std::runtime_error when LIGGGHTS
  ///         fails (naming the pass and its log) or its output is malformed.
  plant::CutterPassResult Pass(const plant::CutterPassRequest& request) override;
  /// The cycle of `kind`'s cutter ends: the particles in flight fall to reject, those
  /// resting and the stream's remainders are carried into the next cycle (pass_ledger.h).
  plant::CycleEndResult EndCycle(plant::CutterKind kind, std::size_t class_count) override;

  const LiggghtsConfig& config() const { return config_; }
  const LiggghtsPassCost& last_cost() const { return cost_; }
  const std::vector<HeldParticle>& resting(plant::CutterKind kind) const;

 private:
  std::filesystem::path PassDir(const plant::CutterPassRequest& request) const;

  LiggghtsConfig config_;
  std::filesystem::path work_root_;
  PassLedger ledger_{"liggghts"};  // the passes' books, as the Bullet stage's (pass_ledger.h)
  std::map<plant::CutterKind, std::vector<HeldParticle>> resting_;
  LiggghtsPassCost cost_;
};

}  // namespace sampleline::dem::liggghts
