#pragma once

// The designed experiment that calibrates the contact knobs (issue 12 item 4), as the study
// calibrated its own (the study): a 2-level full factorial over the mapped knobs (rolling,
// restitution and friction scales by default) with centre points, each run the virtual lab
// (drop test, poured heap, draw-down test) on the plant's size distribution; per response an
// analysis of variance of the factorial effects (error from the centre points' replicates)
// and the interaction model y = b0 + sum b_i x_i + sum b_ij x_i x_j + b_123 x_1 x_2 x_3
// (coded x in [-1, 1]) as the response surface; the chosen knobs minimise
// sum_r ((y_r(x) - target_r) / tolerance_r)^2 over the design cube; and a verification at the
// chosen knobs over several seeds gives each response's mean, seed-to-seed spread and
// residual against its target. The targets are the lab's (the study): angle of
// repose 29 deg, draw-down angle 67 deg, restitution 0.30. Never tuned to an output: the
// fit is only against those targets.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/dem_config.h"
#include "dem/lab/calibration_lab_run.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// Reads and writes a knob by its name (one of kKnobNames). @throws std::invalid_argument
/// otherwise.
double& KnobByName(ContactKnobs& knobs, const std::string& name);
inline constexpr const char* kKnobNames =
    "rolling_scale, restitution_scale, friction_scale (the impulse law's), "
    "soft_restitution_scale, soft_rolling_scale, soft_friction_scale (hertz_mindlin's), "
    "adhesion_scale (both laws')";

/// True when `name` (a knob of kKnobNames) is read by the law `law`: the soft_* knobs by
/// hertz_mindlin, adhesion_scale by both, the others by impulse. A design that varies a knob its
/// law does not read measures nothing.
bool KnobBelongsToLaw(const std::string& name, ContactLawKind law);

struct EffectRow {
  std::string term;     // "rolling_scale", "rolling_scale x friction_scale", ...
  double effect = 0.0;  // mean at + minus mean at - (twice the coefficient)
  double sum_squares = 0.0;
  double f = 0.0;  // against the error mean square (NaN without error dof)
  double p = 0.0;  // P(F(1, error_dof) > f)
};

struct ResponseAnalysis {
  Response response = Response::kReposeAngle;
  double target = 0.0;
  /// 0: a plausibility figure beside `target`, outside the objective (the slump angle).
  double tolerance = 0.0;
  bool InObjective() const { return tolerance > 0.0; }
  std::vector<double> coefficients;  // b0, then one per term, as `terms`
  std::vector<EffectRow> effects;
  int error_dof = 0;
  double error_mean_square = 0.0;
  std::string error_source;  // "centre points" or "pooled highest interaction"
  double curvature = 0.0;    // centre mean - factorial mean
  double Predict(const std::vector<double>& coded) const;
};

struct VerifiedResponse {
  Response response = Response::kReposeAngle;
  double target = 0.0;
  double predicted = 0.0;
  double mean = 0.0;
  double sd = 0.0;        // seed to seed
  double residual = 0.0;  // mean - target
};

struct DesignResult {
  std::string law;
  std::vector<DesignFactor> factors;
  std::vector<std::vector<int>> terms;  // factor indices of each model term
  std::vector<LabRun> runs;
  std::vector<ResponseAnalysis> analyses;
  std::vector<double> chosen_coded;
  ContactKnobs chosen;
  std::vector<VerifiedResponse> verified;
  double wall_s = 0.0;
  std::int64_t particle_steps = 0;
};

using DesignProgress = std::function<void(const LabRun& run, int done, int total)>;

class LabJournal;

/// Runs the whole design from `base` (its law, material, time step as LabTimeStep). With a
/// journal, every run it holds (by its key: calibration_journal.h) is reused, not run again,
/// and every run made is appended to it as soon as it finishes; `progress` sees the runs in
/// the design's order either way.
/// @throws std::invalid_argument on an empty design, a factor twice, bad levels, or a factor
/// the law does not read (KnobBelongsToLaw).
DesignResult RunDesign(const DemConfig& base, const DesignOptions& options,
                       const DesignProgress& progress = {}, LabJournal* journal = nullptr);

/// The soft law's dashpot: the soft_restitution_scale at which the drop test of `config`'s
/// law rebounds at the material's restitution (bisection over [0.05, 1.5], 1e-4).
struct DampingCalibration {
  double scale = 0.0;
  std::vector<std::pair<double, double>> tried;          // (scale, drop-test restitution)
  std::vector<std::pair<double, DropTestResult>> check;  // other diameters at the scale
};
DampingCalibration CalibrateSoftDamping(const DemConfig& config,
                                        const plant::MaterialConfig& material, double diameter_m,
                                        double height_m);

/// P(F(d1, d2) > f), the F distribution's upper tail (regularised incomplete beta).
double FTailProbability(double f, int d1, int d2);

}  // namespace sampleline::dem
