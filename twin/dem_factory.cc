#include "twin/dem_factory.h"

#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "dem/bullet_pass_model.h"

namespace sampleline::twin {
namespace {

// The scenario's `dem:` keys, each bound to a DemConfig field (SI, as in dem_config.h).
struct DemKey {
  std::function<void(dem::DemConfig&, double)> set;
  std::string allowed;
};

const std::map<std::string, DemKey>& DemKeys() {
  static const std::map<std::string, DemKey> keys = {
      {"threads",
       {[](dem::DemConfig& c, double v) { c.threads = static_cast<int>(v); },
        "a whole number from 1 to 64"}},
      {"time_step_s",
       {[](dem::DemConfig& c, double v) { c.time_step_s = v; }, "a number > 0 and <= 0.001 (s)"}},
      {"solver_iterations",
       {[](dem::DemConfig& c, double v) { c.solver_iterations = static_cast<int>(v); },
        "a whole number from 1 to 1000"}},
      {"vezin_slice_depth_m",
       {[](dem::DemConfig& c, double v) { c.vezin_slice_depth_m = v; },
        "a number >= 0 (m; 0: whole stream)"}},
      {"primary_slice_depth_m",
       {[](dem::DemConfig& c, double v) { c.primary_slice_depth_m = v; }, "a number >= 0 (m)"}},
      {"settle_max_s",
       {[](dem::DemConfig& c, double v) { c.settle_max_s = v; }, "a number >= 0 (s)"}},
      {"edge_rebound_fraction",
       {[](dem::DemConfig&, double) {}, "used by the geometric model only"}},
  };
  return keys;
}

}  // namespace

std::unique_ptr<plant::CutterPassModel> MakeDemPassModel(const scenarios::Scenario& scenario,
                                                         const std::filesystem::path& vtk_dir) {
  dem::DemConfig config;
  config.vtk_dir = vtk_dir.string();
  for (const auto& [key, value] : scenario.dem) {
    const auto it = DemKeys().find(key);
    if (it == DemKeys().end()) {
      std::string known;
      for (const auto& [k, unused] : DemKeys()) known += (known.empty() ? "" : ", ") + k;
      throw scenarios::ScenarioError(scenario.source, 0, 0, "dem." + key, std::to_string(value),
                                     "unknown particle-stage setting", "keys: " + known);
    }
    const bool whole = key == "threads" || key == "solver_iterations";
    const bool bad =
        value < 0 ||
        (whole &&
         (value < 1 || value != static_cast<double>(static_cast<long>(value)) || value > 1000)) ||
        (key == "threads" && value > 64) || (key == "time_step_s" && (value <= 0 || value > 1e-3));
    if (bad) {
      throw scenarios::ScenarioError(scenario.source, 0, 0, "dem." + key, std::to_string(value),
                                     "out of range", it->second.allowed);
    }
    it->second.set(config, value);
  }
  return std::make_unique<dem::BulletPassModel>(config);
}

}  // namespace sampleline::twin
