#include "dem/lab/calibration_design.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

#include "dem/lab/calibration_jobs.h"
#include "dem/lab/calibration_journal.h"

namespace sampleline::dem {
namespace {

constexpr std::array<Response, kResponseCount> kResponses = {
    Response::kReposeAngle, Response::kDrawDownAngle, Response::kRestitution, Response::kSlumpAngle,
    Response::kRestAngle};

// log of the beta function's continued fraction for I_x(a, b) (Lentz's method).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < 1e-14) break;
  }
  return h;
}

// Regularised incomplete beta I_x(a, b).
double IncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

std::vector<std::vector<int>> ModelTerms(int k) {
  std::vector<std::vector<int>> terms;
  for (int size = 1; size <= k; ++size) {
    for (int mask = 1; mask < (1 << k); ++mask) {
      if (__builtin_popcount(static_cast<unsigned>(mask)) != size) continue;
      std::vector<int> t;
      for (int i = 0; i < k; ++i) {
        if (mask & (1 << i)) t.push_back(i);
      }
      terms.push_back(t);
    }
  }
  return terms;
}

double TermValue(const std::vector<int>& term, const std::vector<double>& coded) {
  double v = 1.0;
  for (int i : term) v *= coded[static_cast<std::size_t>(i)];
  return v;
}

ContactKnobs KnobsAt(const ContactKnobs& base, const std::vector<DesignFactor>& factors,
                     const std::vector<double>& coded) {
  ContactKnobs k = base;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const double mid = 0.5 * (factors[i].low + factors[i].high);
    const double half = 0.5 * (factors[i].high - factors[i].low);
    KnobByName(k, factors[i].name) = mid + coded[i] * half;
  }
  return k;
}

// The pure error of response r: the sum of squares about each design point's mean and its
// degrees of freedom, over the points run more than once (factorial runs, then centre).
void PureError(Response r, const std::vector<const LabRun*>& fact,
               const std::vector<const LabRun*>& centre, double& ss_error, int& dof) {
  std::map<std::vector<double>, std::vector<double>> groups;
  for (const LabRun* run : fact) groups[run->coded].push_back(run->Value(r));
  for (const LabRun* run : centre) groups[run->coded].push_back(run->Value(r));
  for (const auto& [x, ys] : groups) {
    if (ys.size() < 2) continue;
    double mean = 0.0;
    for (double y : ys) mean += y;
    mean /= static_cast<double>(ys.size());
    for (double y : ys) ss_error += (y - mean) * (y - mean);
    dof += static_cast<int>(ys.size()) - 1;
  }
}

ResponseAnalysis Analyse(Response r, const DesignResult& d, double target, double tolerance) {
  ResponseAnalysis a;
  a.response = r;
  a.target = target;
  a.tolerance = tolerance;
  std::vector<const LabRun*> fact;
  std::vector<const LabRun*> centre;
  for (const auto& run : d.runs) {
    if (run.role == "factorial") fact.push_back(&run);
    if (run.role == "centre") centre.push_back(&run);
  }
  const auto n = static_cast<double>(fact.size());
  double b0 = 0.0;
  for (const LabRun* run : fact) b0 += run->Value(r);
  b0 /= n;
  a.coefficients.push_back(b0);
  for (const auto& term : d.terms) {
    double b = 0.0;
    for (const LabRun* run : fact) b += run->Value(r) * TermValue(term, run->coded);
    a.coefficients.push_back(b / n);
  }
  // Error: replicates at the corners and the centre points (pure error), else the highest
  // interaction pooled (one dof; the study's unreplicated design had to do the same).
  double ss_error = 0.0;
  int dof = 0;
  PureError(r, fact, centre, ss_error, dof);
  std::size_t pooled = d.terms.size();
  if (dof > 0) {
    a.error_source = "replicates (centre points" +
                     std::string(fact.size() > (1u << d.factors.size()) ? " and corners" : "") +
                     ")";
  } else if (d.terms.size() > 1) {
    pooled = d.terms.size() - 1;
    ss_error = n * a.coefficients[pooled + 1] * a.coefficients[pooled + 1];
    dof = 1;
    a.error_source = "pooled highest interaction";
  } else {
    a.error_source = "none";
  }
  a.error_dof = dof;
  a.error_mean_square = dof > 0 ? ss_error / dof : std::numeric_limits<double>::quiet_NaN();
  for (std::size_t t = 0; t < d.terms.size(); ++t) {
    EffectRow row;
    for (int i : d.terms[t]) {
      if (!row.term.empty()) row.term += " x ";
      row.term += d.factors[static_cast<std::size_t>(i)].name;
    }
    const double b = a.coefficients[t + 1];
    row.effect = 2.0 * b;
    row.sum_squares = n * b * b;
    if (t == pooled || dof == 0) {
      row.f = std::numeric_limits<double>::quiet_NaN();
      row.p = std::numeric_limits<double>::quiet_NaN();
    } else if (row.sum_squares <= 1e-24 * (1.0 + b0 * b0)) {
      // Rounding noise of an effect that is zero (the drop test against rolling).
      row.f = 0.0;
      row.p = 1.0;
    } else if (a.error_mean_square > 0.0) {
      row.f = row.sum_squares / a.error_mean_square;
      row.p = FTailProbability(row.f, 1, dof);
    } else {
      // No scatter at all (a deterministic response such as the drop test).
      row.f = row.sum_squares > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
      row.p = row.sum_squares > 0.0 ? 0.0 : 1.0;
    }
    a.effects.push_back(row);
  }
  if (!centre.empty()) {
    double c = 0.0;
    for (const LabRun* run : centre) c += run->Value(r);
    a.curvature = c / static_cast<double>(centre.size()) - b0;
  }
  return a;
}

// @throws std::invalid_argument on a design RunDesign cannot run (its header says which).
void RequireValidDesign(const DemConfig& base, const DesignOptions& o) {
  const int k = static_cast<int>(o.factors.size());
  if (k < 1 || k > 6) throw std::invalid_argument("calibration design: 1 to 6 factors");
  std::set<std::string> names;
  for (const auto& f : o.factors) {
    ContactKnobs probe;
    KnobByName(probe, f.name);
    if (!KnobBelongsToLaw(f.name, base.contact_law)) {
      throw std::invalid_argument(
          "calibration design: factor '" + f.name + "' is not read by the " +
          (base.contact_law == ContactLawKind::kImpulse ? "impulse" : "hertz_mindlin") +
          " law (the soft_* knobs are hertz_mindlin's, adhesion_scale both laws', the others the "
          "impulse law's)");
    }
    if (!names.insert(f.name).second) {
      throw std::invalid_argument("calibration design: factor '" + f.name + "' twice");
    }
    if (!(f.low > 0.0 && f.high > f.low)) {
      throw std::invalid_argument("calibration design: factor '" + f.name +
                                  "' needs 0 < low < high");
    }
  }
  if (o.replicates < 1 || o.centre_points < 0 || o.verify_seeds < 1) {
    throw std::invalid_argument(
        "calibration design: replicates >= 1, centre points >= 0, verify seeds >= 1");
  }
}

// Runs batches of plans into the design's runs: the journal's runs reused, the others run
// (and journaled as each ends); each recorded in the batch's order as soon as every
// earlier one is in, so that `progress` sees the design's order.
struct PlanRunner {
  const DemConfig& base;
  const DesignOptions& o;
  const DesignProgress& progress;
  LabJournal* journal;
  DesignResult& d;
  int total = 0;
  int done = 0;

  void Record(const LabRun& run) {
    d.particle_steps +=
        run.heap.particle_steps + run.draw_down.particle_steps + run.box_flow.particle_steps;
    d.runs.push_back(run);
    ++done;
    if (progress) progress(d.runs.back(), done, total);
  }

  void Run(const std::vector<LabPlan>& batch) {
    std::vector<std::optional<LabRun>> slots(batch.size());
    std::vector<LabPlan> missing;
    std::vector<std::size_t> where;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const LabRun* hit = journal != nullptr ? journal->Find(batch[i]) : nullptr;
      if (hit == nullptr) {
        missing.push_back(batch[i]);
        where.push_back(i);
        continue;
      }
      LabRun run = *hit;
      run.coded = batch[i].coded;
      run.role = batch[i].role;
      run.resumed = true;
      slots[i] = std::move(run);
    }
    std::size_t next = 0;
    std::size_t got = 0;
    const auto flush = [&] {
      while (next < slots.size() && slots[next]) Record(*slots[next++]);
    };
    flush();
    RunLabs(base, o, missing, o.jobs, [&](const LabRun& run) {
      if (journal != nullptr) journal->Append(run);
      slots[where[got++]] = run;
      flush();
    });
  }
};

// The factorial corners (replicated) and the centre points, seeds from `seed` on.
std::vector<LabPlan> FactorialPlans(const DemConfig& base, const DesignOptions& o, int k,
                                    std::uint64_t& seed) {
  const int corners = 1 << k;
  std::vector<LabPlan> plans;
  for (int rep = 0; rep < o.replicates; ++rep) {
    for (int c = 0; c < corners; ++c) {
      std::vector<double> x(static_cast<std::size_t>(k));
      for (int i = 0; i < k; ++i) x[static_cast<std::size_t>(i)] = (c >> i) & 1 ? 1.0 : -1.0;
      plans.push_back({KnobsAt(base.knobs, o.factors, x), x, seed++, "factorial"});
    }
  }
  for (int c = 0; c < o.centre_points; ++c) {
    const std::vector<double> x(static_cast<std::size_t>(k), 0.0);
    plans.push_back({KnobsAt(base.knobs, o.factors, x), x, seed++, "centre"});
  }
  return plans;
}

// One analysis per response the lab measured, against its target and tolerance; the slump
// angle against the internal friction angle, outside the objective (no lab figure).
void AnalyseResponses(const DemConfig& base, const DesignOptions& o, DesignResult& d) {
  const double deg = std::numbers::pi / 180.0;
  const double targets[kResponseCount] = {
      (o.repose_target_rad > 0.0 ? o.repose_target_rad : o.material.repose_angle_rad) / deg,
      (o.draw_down_target_rad > 0.0 ? o.draw_down_target_rad : o.material.drawdown_angle_rad) / deg,
      o.restitution_target > 0.0 ? o.restitution_target : base.material.restitution,
      o.material.internal_friction_angle_rad / deg,
      StudyRestAngleRad(base.material, o.incline.surface) / deg};
  const double tolerances[kResponseCount] = {
      o.repose_tolerance_rad / deg, o.draw_down_tolerance_rad / deg, o.restitution_tolerance, 0.0,
      o.rest_angle_tolerance_rad / deg};
  for (int r = 0; r < kResponseCount; ++r) {
    const Response resp = kResponses[static_cast<std::size_t>(r)];
    if (resp == Response::kReposeAngle && o.heap_particles <= 0) continue;
    if (resp == Response::kDrawDownAngle && o.draw_down_particles <= 0) continue;
    if (resp == Response::kSlumpAngle && o.box_flow_particles <= 0) continue;
    d.analyses.push_back(Analyse(resp, d, targets[r], tolerances[r]));
  }
}

// The chosen knobs: the response surface's best point in the design cube (grid 0.05).
void ChooseCoded(DesignResult& d, int k) {
  const int steps = 40;
  const auto points = static_cast<long long>(std::pow(steps + 1, k));
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> x(static_cast<std::size_t>(k));
  for (long long idx = 0; idx < points; ++idx) {
    long long rest = idx;
    for (int i = 0; i < k; ++i) {
      x[static_cast<std::size_t>(i)] = -1.0 + 2.0 * static_cast<double>(rest % (steps + 1)) / steps;
      rest /= steps + 1;
    }
    // Where the targets leave a valley of equal fits, the point nearest the design's
    // centre (the least extrapolated): a tie-break 1e-6 of one tolerance squared.
    double j = 0.0;
    for (double xi : x) j += 1e-6 * xi * xi;
    for (const auto& a : d.analyses) {
      if (!a.InObjective()) continue;
      const double z = (a.Predict(x) - a.target) / a.tolerance;
      j += z * z;
    }
    if (j < best) {
      best = j;
      d.chosen_coded = x;
    }
  }
}

// Each response's verification runs against its prediction and target.
void Verify(DesignResult& d) {
  for (const auto& a : d.analyses) {
    VerifiedResponse v;
    v.response = a.response;
    v.target = a.target;
    v.predicted = a.Predict(d.chosen_coded);
    std::vector<double> ys;
    for (const auto& run : d.runs) {
      if (run.role == "verify") ys.push_back(run.Value(a.response));
    }
    for (double y : ys) v.mean += y;
    v.mean /= static_cast<double>(ys.size());
    double ss = 0.0;
    for (double y : ys) ss += (y - v.mean) * (y - v.mean);
    v.sd = ys.size() > 1 ? std::sqrt(ss / static_cast<double>(ys.size() - 1)) : 0.0;
    v.residual = v.mean - v.target;
    d.verified.push_back(v);
  }
}

}  // namespace

double& KnobByName(ContactKnobs& knobs, const std::string& name) {
  if (name == "rolling_scale") return knobs.rolling_scale;
  if (name == "restitution_scale") return knobs.restitution_scale;
  if (name == "friction_scale") return knobs.friction_scale;
  if (name == "soft_restitution_scale") return knobs.soft_restitution_scale;
  if (name == "soft_rolling_scale") return knobs.soft_rolling_scale;
  if (name == "soft_friction_scale") return knobs.soft_friction_scale;
  if (name == "adhesion_scale") return knobs.adhesion_scale;
  throw std::invalid_argument("calibration factor '" + name + "' is not one of " +
                              std::string(kKnobNames));
}

bool KnobBelongsToLaw(const std::string& name, ContactLawKind law) {
  if (name == "adhesion_scale") return true;  // both laws' adhesion (dem_config.h)
  const bool soft = name.rfind("soft_", 0) == 0;
  return soft == (law == ContactLawKind::kHertzMindlin);
}

double ResponseAnalysis::Predict(const std::vector<double>& coded) const {
  double y = coefficients.empty() ? 0.0 : coefficients[0];
  const auto terms = ModelTerms(static_cast<int>(coded.size()));
  for (std::size_t t = 0; t < terms.size() && t + 1 < coefficients.size(); ++t) {
    y += coefficients[t + 1] * TermValue(terms[t], coded);
  }
  return y;
}

double FTailProbability(double f, int d1, int d2) {
  if (!(f > 0.0)) return 1.0;
  if (std::isinf(f)) return 0.0;
  const double x = d2 / (d2 + d1 * f);
  return IncompleteBeta(0.5 * d2, 0.5 * d1, x);
}

DesignResult RunDesign(const DemConfig& base, const DesignOptions& o,
                       const DesignProgress& progress, LabJournal* journal) {
  const auto wall_start = std::chrono::steady_clock::now();
  RequireValidDesign(base, o);
  const int k = static_cast<int>(o.factors.size());
  DesignResult d;
  d.law = base.contact_law == ContactLawKind::kImpulse ? "impulse" : "hertz_mindlin";
  d.factors = o.factors;
  d.terms = ModelTerms(k);
  const int corners = 1 << k;
  const int total = corners * o.replicates + o.centre_points + o.verify_seeds;
  PlanRunner runner{base, o, progress, journal, d, total};
  std::uint64_t seed = o.seed;
  runner.Run(FactorialPlans(base, o, k, seed));
  AnalyseResponses(base, o, d);
  ChooseCoded(d, k);
  d.chosen = KnobsAt(base.knobs, o.factors, d.chosen_coded);
  std::vector<LabPlan> plans;
  for (int s = 0; s < o.verify_seeds; ++s) {
    plans.push_back({d.chosen, d.chosen_coded, seed++, "verify"});
  }
  runner.Run(plans);
  Verify(d);
  d.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return d;
}

DampingCalibration CalibrateSoftDamping(const DemConfig& config,
                                        const plant::MaterialConfig& material, double diameter_m,
                                        double height_m) {
  DampingCalibration out;
  DemConfig c = config;
  c.time_step_s = LabTimeStep(c, material);
  const double target = config.material.restitution;
  const auto rebound = [&](double scale) {
    c.knobs.soft_restitution_scale = scale;
    const double e =
        RunDropTest(c, diameter_m, material.particle_density_kg_per_m3, height_m).restitution;
    out.tried.emplace_back(scale, e);
    return e;
  };
  // The rebound grows with the dashpot's nominal e (less damping): bisection on the scale.
  double lo = 0.05;
  double hi = 1.5;
  if (rebound(lo) > target || rebound(hi) < target) {
    throw std::runtime_error("soft damping: the target restitution is outside the bracket");
  }
  while (hi - lo > 1e-4) {
    const double mid = 0.5 * (lo + hi);
    (rebound(mid) < target ? lo : hi) = mid;
  }
  out.scale = 0.5 * (lo + hi);
  c.knobs.soft_restitution_scale = out.scale;
  for (const auto& k : material.classes) {
    out.check.emplace_back(
        k.diameter_m, RunDropTest(c, k.diameter_m, material.particle_density_kg_per_m3, height_m));
  }
  return out;
}

}  // namespace sampleline::dem
