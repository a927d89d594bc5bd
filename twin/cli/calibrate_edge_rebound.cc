#include "twin/cli/calibrate_edge_rebound.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "dem/bullet_pass_model.h"
#include "kernel/random.h"
#include "plant_models/extraction.h"
#include "plant_models/stations/geometric_pass.h"
#include "twin/atomic_file.h"
#include "twin/cli/compare_pass_command.h"
#include "twin/dem_factory.h"
#include "twin/labels.h"

namespace sampleline::twin {
namespace {

// The study's aperture levels in top sizes (the study's parameter sweeps, scenarios/study/).
constexpr double kStudyLevelsInTopSizes[] = {1.0, 1.5, 2.0, 3.0, 4.0};

double ProcessCpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

PassVariant ApertureVariant(const plant::LineConfig& line, double aperture_m) {
  const plant::VezinConfig& v = line.vezin;
  return {"A = " + std::to_string(aperture_m * 1e3) + " mm", false, aperture_m, v.edge_angle_rad,
          v.cutter_speed_m_per_s};
}

}  // namespace

EdgeReboundCalibration RunEdgeReboundCalibration(
    const scenarios::Scenario& scenario, const EdgeReboundOptions& options,
    const std::function<void(const std::string&)>& note) {
  if (options.draws < 2) {
    throw std::invalid_argument("calibrate edge-rebound: --draws must be at least 2 (got " +
                                std::to_string(options.draws) + "): the errors come from draws");
  }
  if (options.blocks > 1 && options.draws < 2 * options.blocks) {
    throw std::invalid_argument("calibrate edge-rebound: --blocks " +
                                std::to_string(options.blocks) + " needs at least " +
                                std::to_string(2 * options.blocks) + " draws (got " +
                                std::to_string(options.draws) + "): 2 per block");
  }
  const plant::LineConfig& line = scenario.line;
  std::vector<double> apertures = options.apertures_m;
  if (apertures.empty()) {
    for (double k : kStudyLevelsInTopSizes) apertures.push_back(k * line.material.top_size_m);
  }
  for (double a : apertures) {
    if (!(a > 0.0)) {
      throw std::invalid_argument("calibrate edge-rebound: --aperture-mm " +
                                  std::to_string(a * 1e3) + " (allowed: a number > 0)");
    }
  }
  EdgeReboundCalibration out;
  for (const auto& c : line.material.classes) out.class_sizes_mm.push_back(c.diameter_m * 1e3);
  for (int i = 0; i < options.draws; ++i) {
    out.seeds.push_back(kernel::RandomStreams::ReplicateSeed(options.seed, i));
  }
  dem::DemConfig config = MakeDemConfig(scenario);  // the plant's belt 2 throws the stream
  config.threads = 1;
  const double cpu0 = ProcessCpuSeconds();
  std::vector<plant::CutterPassRequest> requests;  // per aperture, for the geometric model
  for (double a : apertures) {
    const PassVariant variant = ApertureVariant(line, a);
    if (note) note("A = " + Fixed(a * 1e3, 1) + " mm: " + std::to_string(options.draws) + " draws");
    plant::ApertureRuns runs;
    runs.aperture_m = a;
    // One cutter for the aperture's draws, as the line runs a cycle's passes: each pass
    // carries its stream's part-particle remainder to the next (stream_generator.h). On a
    // clean cutter per draw a class whose window holds less than one particle's mass (the
    // 15 mm class: ~3 g a pass against 5.0 g a sphere) would never be fed a sphere at all,
    // and a part-particle of every class would go unsimulated: a bias against the coarse
    // classes that has nothing to do with the edges. What rests on a blade top also falls in
    // a later pass, as in the plant (at 70 deg nothing rests: docs/dem.md, "Edge angle").
    dem::BulletPassModel model(config);
    for (std::uint64_t seed : out.seeds) {
      const plant::CutterPassRequest request =
          VariantRequest(line, variant, options.flow_kg_per_s, seed);
      const plant::CutterPassResult r = model.Pass(request);
      runs.fed_kg.push_back(r.fed_kg);
      runs.sample_kg.push_back(r.sample_kg);
    }
    // The geometric model's stream is the mean flow: the same for every draw's seed.
    requests.push_back(VariantRequest(line, variant, options.flow_kg_per_s, out.seeds.front()));
    out.runs.push_back(std::move(runs));
  }
  out.cpu_s = ProcessCpuSeconds() - cpu0;
  const plant::GeometricExtraction geometric = [&](std::size_t a, double f) {
    plant::GeometricPassModel model(plant::GeometricPassOptions{f});
    const plant::CutterPassResult r = model.Pass(requests[a]);
    return plant::ComputeExtraction(r.sample_kg, r.fed_kg);
  };
  out.fit = plant::FitEdgeRebound(out.runs, geometric);
  if (options.blocks > 1)
    out.blocks = plant::FitEdgeReboundBlocks(out.runs, geometric, options.blocks);
  return out;
}

std::string EdgeReboundMarkdown(const EdgeReboundCalibration& c, const std::string& scenario_name) {
  const plant::EdgeReboundFit& fit = c.fit;
  std::ostringstream md;
  md << "# Edge rebound of the geometric pass model, measured on the particle stage\n\n"
     << "Scenario `" << scenario_name << "`, " << c.seeds.size()
     << " draws per aperture (one after the other on one cutter, each carrying its part-particle "
        "remainder to the next), "
     << Fixed(c.cpu_s, 1) << " s of CPU for the particle passes.\n\n"
     << "**f = " << Fixed(fit.f, 3) << "**, 95 % interval " << Fixed(fit.low, 3)
     << (fit.low_at_bound ? " (the bound)" : "") << " to " << Fixed(fit.high, 3)
     << (fit.high_at_bound ? " (the bound)" : "") << "; chi2 " << Fixed(fit.chi2, 2) << " at "
     << fit.dof << " degrees of freedom, p = " << Fixed(fit.p_value, 4)
     << (fit.p_value >= 0.05 ? " (one f describes every cell)"
                             : " (no single f describes every cell)")
     << ".\nClasses within an aperture share the sample mass: their errors are correlated, "
        "and chi2 treats them as independent.\n\n";
  if (c.blocks) {
    md << "Batch means over " << c.blocks->f.size() << " consecutive blocks of draws, each fitted "
       << "alone: f =";
    for (std::size_t b = 0; b < c.blocks->f.size(); ++b) {
      md << (b == 0 ? " " : ", ") << Fixed(c.blocks->f[b], 3);
    }
    md << "; mean " << Fixed(c.blocks->mean, 3) << ", standard error " << Fixed(c.blocks->se, 3)
       << ", 95 % interval " << Fixed(c.blocks->low, 3) << " to " << Fixed(c.blocks->high, 3)
       << " (Student t): the error that holds whatever the correlations.\n\n";
  }
  md << "| aperture (mm) | class (mm) | particles E (%) | se (%) | geometric f = 0 (%) | "
        "geometric f = fit (%) | residual / se |\n|---|---|---|---|---|---|---|\n";
  for (const plant::EdgeReboundCell& cell : fit.cells) {
    md << "| " << Fixed(cell.aperture_m * 1e3, 1) << " | " << Fixed(c.class_sizes_mm[cell.cls], 1)
       << " | ";
    if (!cell.measured) {
      md << "none | | " << Fixed(cell.geometric_at_zero_pct, 1) << " | "
         << Fixed(cell.geometric_at_fit_pct, 1) << " | " << cell.excluded << " |\n";
      continue;
    }
    md << Fixed(cell.particles_pct, 1) << " | " << Fixed(cell.se_pct, 1) << " | "
       << Fixed(cell.geometric_at_zero_pct, 1) << " | " << Fixed(cell.geometric_at_fit_pct, 1)
       << " | ";
    if (cell.used) {
      md << Fixed((cell.particles_pct - cell.geometric_at_fit_pct) / cell.se_pct, 2);
    } else {
      md << "not fitted: " << cell.excluded;
    }
    md << " |\n";
  }
  return md.str();
}

CalibrateEdgeReboundCommand::CalibrateEdgeReboundCommand(CLI::App& calibrate) {
  command_ = calibrate.add_subcommand(
      "edge-rebound",
      "Measure the geometric model's edge rebound fraction on the particle stage: the vezin's "
      "passes at several apertures in both models, f by weighted least squares, with its "
      "interval");
  command_->add_option("--scenario", scenario_, "Plant configuration (none: the built-in plant)")
      ->check(CLI::ExistingFile);
  command_->add_option("--draws", options_.draws, "Draws of the stream per aperture")
      ->capture_default_str()
      ->check(CLI::Range(2, 10000));
  command_->add_option("--seed", options_.seed, "Base seed (draw i: ReplicateSeed(seed, i))")
      ->capture_default_str();
  command_
      ->add_option("--aperture-mm", apertures_mm_,
                   "Apertures (repeatable; default the study's 1, 1.5, 2, 3, 4 top sizes)")
      ->check(CLI::Range(1.0, 1000.0));
  command_->add_option("--flow-kg-per-s", options_.flow_kg_per_s, "Mass flow of the stream")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 100.0));
  command_
      ->add_option("--blocks", options_.blocks,
                   "Consecutive blocks of draws fitted alone, for the batch-means error (1: none)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  command_->add_option("--out", out_dir_, "Output folder")->capture_default_str();
}

bool CalibrateEdgeReboundCommand::parsed() const { return command_->parsed(); }

int CalibrateEdgeReboundCommand::Run() const {
  const scenarios::Scenario scenario =
      scenario_.empty() ? scenarios::LoadScenarioText("name: edge-rebound\n", "<calibrate>", {})
                        : scenarios::LoadScenario(scenario_, {});
  EdgeReboundOptions options = options_;
  for (double mm : apertures_mm_) options.apertures_m.push_back(mm * 1e-3);
  const EdgeReboundCalibration c = RunEdgeReboundCalibration(
      scenario, options,
      [](const std::string& what) { std::cerr << "calibrate edge-rebound: " << what << "\n"; });
  const std::filesystem::path dir = out_dir_;
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "edge_rebound.md", EdgeReboundMarkdown(c, scenario.line.name));
  std::ostringstream runs;
  runs << "aperture_mm,draw,seed,class,diameter_mm,fed_kg,sample_kg\n" << std::setprecision(17);
  for (const plant::ApertureRuns& a : c.runs) {
    for (std::size_t i = 0; i < a.fed_kg.size(); ++i) {
      for (std::size_t k = 0; k < a.fed_kg[i].size(); ++k) {
        runs << a.aperture_m * 1e3 << ',' << i << ',' << c.seeds[i] << ',' << k << ','
             << c.class_sizes_mm[k] << ',' << a.fed_kg[i][k] << ',' << a.sample_kg[i][k] << '\n';
      }
    }
  }
  WriteFileAtomically(dir / "runs.csv", runs.str());
  std::ostringstream profile;
  profile << "f,chi2\n" << std::setprecision(10);
  for (std::size_t i = 0; i < c.fit.profile_f.size(); ++i) {
    profile << c.fit.profile_f[i] << ',' << c.fit.profile_chi2[i] << '\n';
  }
  WriteFileAtomically(dir / "profile.csv", profile.str());
  std::cout << "edge rebound f = " << Fixed(c.fit.f, 3) << " (95 %: " << Fixed(c.fit.low, 3)
            << " to " << Fixed(c.fit.high, 3) << "), chi2 " << Fixed(c.fit.chi2, 2) << " at "
            << c.fit.dof << " dof, p = " << Fixed(c.fit.p_value, 4);
  if (c.blocks) {
    std::cout << "; blocks: mean " << Fixed(c.blocks->mean, 3)
              << " (95 %: " << Fixed(c.blocks->low, 3) << " to " << Fixed(c.blocks->high, 3) << ")";
  }
  std::cout << "; " << Fixed(c.cpu_s, 1) << " s CPU\nwrote " << (dir / "edge_rebound.md").string()
            << ", runs.csv, profile.csv\n";
  return c.fit.p_value >= 0.05 ? 0 : 1;
}

}  // namespace sampleline::twin
