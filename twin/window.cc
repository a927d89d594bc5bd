#include "twin/window.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "scenarios/scenario_error.h"
#include "twin/results_json.h"
#include "twin/run_fingerprint.h"
#include "twin/sweep_point.h"
#include "twin/sweep_summary.h"
#include "twin/twin.h"
#include "twin/window_folder.h"
#include "twin/window_prediction.h"

namespace sampleline::twin {
namespace {

// The key's value in the scenario, as a number. @throws ScenarioError when the key is no
// numeric parameter.
double CurrentValue(const scenarios::Scenario& scenario, const std::string& key) {
  scenarios::Scenario probe = scenario;
  for (const auto& p : scenarios::ResolveParameters(scenario)) {
    if (p.key != key) continue;
    char* end = nullptr;
    const double v = std::strtod(p.value.c_str(), &end);
    if (end != p.value.c_str()) {
      scenarios::SetParameter(probe, key, v, "--key");  // numeric, else it throws
      return v;
    }
  }
  scenarios::SetParameter(probe, key, 0.0, "--key");  // throws with a suggestion
  throw scenarios::ScenarioError("--key", 0, 0, "--key", key, "not a numeric scenario parameter",
                                 "a numeric key listed by 'sampleline describe'");
}

// The checks `s` fails that the window asks about (all but the independent ones).
std::vector<std::string> Dependent(const std::vector<std::string>& failing,
                                   const std::vector<IndependentCheck>& independent) {
  std::vector<std::string> out;
  for (const std::string& f : failing) {
    const bool skip = std::any_of(independent.begin(), independent.end(),
                                  [&f](const IndependentCheck& i) { return i.check == f; });
    if (!skip) out.push_back(f);
  }
  return out;
}

// The sampling rules that fail at every valid sample of the range.
std::vector<IndependentCheck> IndependentRules(const std::vector<PredictedSetting>& grid) {
  std::vector<IndependentCheck> out;
  const PredictedSetting* first = nullptr;
  for (const PredictedSetting& s : grid)
    if (s.invalid.empty() && !first) first = &s;
  if (!first) return out;
  for (const plant::CheckResult& r : first->rules) {
    if (r.verdict != plant::Verdict::kFail) continue;
    bool everywhere = true, constant = true;
    for (const PredictedSetting& s : grid) {
      if (!s.invalid.empty()) continue;
      const auto it = std::find_if(s.rules.begin(), s.rules.end(),
                                   [&r](const plant::CheckResult& x) { return x.rule == r.rule; });
      everywhere = everywhere && it != s.rules.end() && it->verdict == plant::Verdict::kFail;
      constant = constant && it != s.rules.end() && it->figures == r.figures;
    }
    if (everywhere) out.push_back({RuleCheckName(r.rule), r.text, constant});
  }
  return out;
}

bool PredictedHolds(const PredictedSetting& s, const std::vector<IndependentCheck>& independent) {
  return s.invalid.empty() && Dependent(s.failing, independent).empty();
}

// The closed forms' edge between `holds` and `fails` (values of the key), to the bit, and
// the check that fails just past it.
std::pair<double, std::string> PredictedEdge(const scenarios::Scenario& base,
                                             const std::string& key, double holds, double fails,
                                             const std::vector<IndependentCheck>& independent) {
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (holds + fails);
    if (mid == holds || mid == fails) break;
    (PredictedHolds(PredictSetting(base, key, mid), independent) ? holds : fails) = mid;
  }
  const PredictedSetting past = PredictSetting(base, key, fails);
  const std::vector<std::string> failing = Dependent(past.failing, independent);
  return {holds, !past.invalid.empty() ? "invalid setting: " + past.invalid
                 : failing.empty()     ? ""
                                       : failing.front()};
}

// Step 1: the bracket from the closed forms. False when no sample holds.
bool Bracket(const scenarios::Scenario& base, const WindowOptions& o, WindowResult* w) {
  std::vector<PredictedSetting> grid;
  for (int i = 0; i < o.grid; ++i) {
    const double x = w->range_low + (w->range_high - w->range_low) * i / (o.grid - 1);
    grid.push_back(PredictSetting(base, o.key, x));
  }
  w->independent = IndependentRules(grid);
  int best_first = -1, best_last = -2;
  for (int i = 0; i < o.grid;) {
    if (!PredictedHolds(grid[i], w->independent)) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < o.grid && PredictedHolds(grid[j + 1], w->independent)) ++j;
    if (j - i > best_last - best_first) best_first = i, best_last = j;
    i = j + 1;
  }
  if (best_first < 0) return false;
  w->low.predicted = grid[best_first].value;
  w->high.predicted = grid[best_last].value;
  if (best_first > 0) {
    std::tie(w->low.predicted, w->low.predicted_check) = PredictedEdge(
        base, o.key, grid[best_first].value, grid[best_first - 1].value, w->independent);
  }
  if (best_last + 1 < o.grid) {
    std::tie(w->high.predicted, w->high.predicted_check) = PredictedEdge(
        base, o.key, grid[best_last].value, grid[best_last + 1].value, w->independent);
  }
  return true;
}

// Thrown by a setting when the window's stop is requested: the search ends where it is.
struct WindowStopped {};

// Every setting simulated, once each (the two edges may run side by side), or taken from
// the folder where an earlier run of the request finished it.
class SettingRunner {
 public:
  SettingRunner(const scenarios::Scenario& base, const WindowOptions& options,
                const std::vector<IndependentCheck>& independent)
      : base_(base), options_(options), independent_(independent) {
    finished_ = FinishedWindowSettings(options.dir, options.key,
                                       [this](double value) { return RequestAt(value); });
  }

  /// @throws WindowStopped when the stop is requested before or while it runs.
  SimulatedSetting At(double value) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      const auto it = done_.find(value);
      if (it != done_.end()) return it->second;
    }
    if (options_.stop != nullptr && options_.stop->stop()) throw WindowStopped{};
    SimulatedSetting s = Run(value);
    if (options_.on_setting) options_.on_setting(value);
    const std::lock_guard<std::mutex> lock(mutex_);
    return done_.emplace(value, std::move(s)).first->second;
  }

  // Every setting simulated, by value, and what the trip cache and the folder gave.
  void Fill(WindowResult* w) const {
    w->settings.clear();
    for (const auto& [value, s] : done_) w->settings.push_back(s);
    const plant::PileTripCache::Stats trips = trips_.stats();
    w->trips_reused = trips.hits;
    w->trips_computed = trips.misses;
    w->resumed = resumed_;
  }

 private:
  // The setting's scenario; false (with why) when the value is no valid setting.
  bool SettingScenario(double value, scenarios::Scenario* sc, std::string* why) const {
    *sc = base_;
    try {
      scenarios::SetParameter(*sc, options_.key, value, "window");
    } catch (const scenarios::ScenarioError& e) {
      *why = e.what();
      return false;
    }
    return true;
  }

  WindowSettingRequest RequestAt(double value) const {
    scenarios::Scenario sc;
    std::string why;
    if (!SettingScenario(value, &sc, &why)) return {};
    const TwinOptions to = WindowRunOptions(options_);
    return {RunFingerprintOf(sc, to), scenarios::ResolveParameters(ScenarioAsRun(sc, to))};
  }

  // One replicate of the window's cycles at `value`, its results.json written below the
  // window's folder (last, as its presence marks the setting done) and its verdict read
  // back from it (as a sweep point's, sweep_verdict.h); or the finished one taken.
  SimulatedSetting Run(double value) {
    SimulatedSetting s;
    s.value = value;
    scenarios::Scenario sc;
    std::string why;
    if (!SettingScenario(value, &sc, &why)) {
      s.failures.push_back("invalid setting: " + why);
      s.worst_check = "invalid setting";
      return s;
    }
    const std::filesystem::path dir = options_.dir / WindowSettingDirName(options_.key, value);
    if (finished_.count(value) > 0) {
      ++resumed_;
    } else {
      TwinOptions to = WindowRunOptions(options_);
      to.pile_trips = &trips_;
      to.stop = options_.stop;
      std::filesystem::create_directories(dir);
      std::filesystem::remove(dir / "results.json");
      const RunResults r = RunScenario(sc, to);
      WriteResultsJson(r, dir / "results.json");  // a stopped one marked partial
      if (!r.interrupted.empty()) throw WindowStopped{};
    }
    s.verdict = ReadPointVerdict(dir / "results.json");
    Judge(&s);
    return s;
  }

  // Holds when no timing check fails in more than the limit's share of the cycles, no
  // dependent rule fails and nothing else failed; the worst check is the one failing most.
  void Judge(SimulatedSetting* s) const {
    for (const SweepCheckTally& t : s->verdict.timing) {
      if (t.rate.rate() > s->worst_rate) {
        s->worst_rate = t.rate.rate();
        s->worst_high = t.rate.upper;
        s->worst_check = TimingCheckName(t.rule);
      }
      if (t.rate.rate() > options_.max_failure_rate) s->failures.push_back(DescribeFailedCheck(t));
    }
    for (const SweepCheckTally& t : s->verdict.rules) {
      const std::string name = RuleCheckName(t.rule);
      if (t.failed == 0 || !Dependent({name}, independent_).size()) continue;
      s->failures.push_back(DescribeFailedCheck(t));
      s->worst_check = name;  // a rule fails the setting outright
      s->worst_rate = s->worst_high = 1.0;
    }
    s->failures.insert(s->failures.end(), s->verdict.other_failures.begin(),
                       s->verdict.other_failures.end());
    s->holds = s->failures.empty();
    if (!s->holds && s->worst_check.empty()) s->worst_check = s->failures.front();
  }

  const scenarios::Scenario& base_;
  const WindowOptions& options_;
  const std::vector<IndependentCheck>& independent_;
  std::set<double> finished_;  // by an earlier run, in the folder
  std::mutex mutex_;
  std::map<double, SimulatedSetting> done_;
  std::atomic<int> resumed_{0};
  plant::PileTripCache trips_;  // shared by the settings (thread-safe)
};

// Step 2 at one edge: from the predicted edge outwards (doubling steps) until a setting
// fails or the range ends, then bisection between the last holding and the first failing.
void FindEdge(SettingRunner& run, const WindowResult& w, double centre, bool upper,
              double tolerance, WindowEdge* e) {
  const double end = upper ? w.range_high : w.range_low;
  double holds = centre, probe = e->predicted, fails = centre;
  double step = std::max(tolerance, std::abs(end - centre) / 400.0);
  for (;;) {
    if (!run.At(probe).holds) {
      fails = probe;
      break;
    }
    holds = probe;
    if (probe == end) {
      e->at_range_end = true;
      e->inside = e->outside = end;
      e->complete = true;
      return;
    }
    probe = upper ? std::min(end, probe + step) : std::max(end, probe - step);
    step *= 2.0;
  }
  while (std::abs(fails - holds) > tolerance) {
    const double mid = 0.5 * (holds + fails);
    (run.At(mid).holds ? holds : fails) = mid;
  }
  e->inside = holds;
  e->outside = fails;
  const SimulatedSetting f = run.At(fails);
  e->limiting_check = f.worst_check;
  e->limiting_rate = f.worst_rate;
  e->limiting_high = f.worst_high;
  e->complete = true;
}

// Both edges, side by side with --jobs 2. Each edge's failure is caught so that the other
// is always joined; a failure is rethrown before a stop (an error is not an interruption).
// @throws WindowStopped when the stop came and nothing failed.
void FindEdges(SettingRunner& run, const WindowOptions& o, double centre, WindowResult* w) {
  const double tolerance = o.tolerance_of_range * (w->range_high - w->range_low);
  std::exception_ptr errors[2];
  auto find = [&](bool upper) {
    try {
      FindEdge(run, *w, centre, upper, tolerance, upper ? &w->high : &w->low);
    } catch (...) {
      errors[upper ? 1 : 0] = std::current_exception();
    }
  };
  std::thread low;
  if (o.jobs > 1) low = std::thread(find, false);
  find(true);
  if (low.joinable())
    low.join();
  else
    find(false);
  bool stopped = false;
  for (const std::exception_ptr& e : errors) {
    if (!e) continue;
    try {
      std::rethrow_exception(e);
    } catch (const WindowStopped&) {
      stopped = true;
    }
  }
  if (stopped) throw WindowStopped{};
}

void Range(const scenarios::Scenario& base, const WindowOptions& o, WindowResult* w) {
  const double v = CurrentValue(base, o.key);
  w->range_low = o.range_low.value_or(0.5 * v);
  w->range_high = o.range_high.value_or(2.0 * v);
  if (!(w->range_low < w->range_high))
    throw scenarios::ScenarioError(
        "--range", 0, 0, "--range",
        SweepValueText(w->range_low) + ":" + SweepValueText(w->range_high),
        v == 0.0 && !o.range_high ? "the scenario's value is 0: no default range"
                                  : "the range is empty",
        "A:B with A < B, in the key's unit");
}

}  // namespace

TwinOptions WindowRunOptions(const WindowOptions& o) {
  TwinOptions to;
  to.replicates = 1;
  to.cycles = o.cycles;
  to.seed = o.seed;
  to.pass_model = o.pass_model;
  return to;
}

WindowResult FindWindow(const scenarios::Scenario& base, const WindowOptions& o) {
  WindowResult w;
  w.key = o.key;
  w.scenario = base.line.name;
  Range(base, o, &w);
  w.turn_s = plant::PredictCycle(base.line).turn_s;
  w.predicted = Bracket(base, o, &w);
  if (!w.predicted) {
    w.not_found = "the closed forms hold nowhere in the range";
    return w;
  }
  SettingRunner run(base, o, w.independent);
  const double centre = 0.5 * (w.low.predicted + w.high.predicted);
  try {
    if (!run.At(centre).holds) {
      w.not_found = "the simulation fails at the centre of the closed forms' window (" +
                    SweepValueText(centre) + ")";
    } else {
      w.found = true;
      FindEdges(run, o, centre, &w);
    }
  } catch (const WindowStopped&) {
    w.interrupted = o.stop->Reason();
  }
  run.Fill(&w);
  return w;
}

}  // namespace sampleline::twin
