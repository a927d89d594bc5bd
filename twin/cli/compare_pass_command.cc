#include "twin/cli/compare_pass_command.h"

#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>

#include "dem/bullet_pass_model.h"
#include "dem/liggghts/liggghts_pass_model.h"
#include "kernel/random.h"
#include "plant_models/extraction.h"
#include "plant_models/stations/vezin_pass.h"
#include "plant_models/vezin_geometry.h"
#include "twin/atomic_file.h"
#include "twin/cli/compare_pass_report.h"
#include "twin/dem_factory.h"

namespace sampleline::twin {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU seconds (user + system) of this process or of its waited-for children so far.
double CpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  auto sec = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

EngineSummary Summarise(std::vector<EngineDraw> draws, std::size_t classes) {
  EngineSummary s;
  std::vector<plant::Extraction> extractions;
  std::vector<double> share, top, wall, cpu, rate, speed;
  for (const EngineDraw& d : draws) {
    extractions.push_back(plant::ComputeExtraction(d.sample_kg, d.fed_kg));
    share.push_back(plant::Sum(d.sample_kg) / plant::Sum(d.fed_kg));
    top.push_back(plant::Sum(d.resting_kg));
    wall.push_back(d.wall_s);
    cpu.push_back(d.cpu_s);
    rate.push_back(d.particle_steps / d.wall_s);
    speed.push_back(d.simulated_s / d.wall_s);
  }
  s.extraction = plant::ExtractionStats(extractions);
  s.extraction.resize(classes);
  s.sample_share = plant::ComputeReplicateStats(share, 0.95, 0.0);
  s.blade_top_kg = plant::ComputeReplicateStats(top, 0.95, 0.0);
  s.wall_s = plant::ComputeReplicateStats(wall, 0.95, 0.0);
  s.cpu_s = plant::ComputeReplicateStats(cpu, 0.95, 0.0);
  s.particle_steps_per_s = plant::ComputeReplicateStats(rate, 0.95, 0.0);
  s.simulated_s_per_wall_s = plant::ComputeReplicateStats(speed, 0.95, 0.0);
  s.draws = std::move(draws);
  return s;
}

// Per-class extractions of the draws that have one.
std::vector<double> ClassValues(const EngineSummary& s, std::size_t c) {
  std::vector<double> v;
  for (const EngineDraw& d : s.draws) {
    const auto e = plant::ComputeExtraction(d.sample_kg, d.fed_kg);
    if (e[c]) v.push_back(*e[c]);
  }
  return v;
}

}  // namespace

plant::CutterPassRequest PrimaryRequest(const plant::LineConfig& line, std::uint64_t seed) {
  const plant::PrimaryCutterConfig& p = line.primary;
  const plant::VezinConfig& z = line.vezin;
  plant::CutterPassRequest r;
  r.seed = seed;
  r.material = line.material;
  r.geometry.kind = plant::CutterKind::kPrimaryLinear;
  r.geometry.aperture_m = p.aperture_m;
  r.geometry.edge_angle_rad = z.edge_angle_rad;
  r.geometry.inclination_rad = z.inclination_rad;
  r.geometry.blade_height_m = z.blade_height_m;
  r.geometry.lip_width_m = z.lip_width_m;
  const double w = line.feed.stream_width_m;
  r.stream = {.start_m = 0.0,
              .width_m = w,
              .depth_m = w,
              .drop_height_m = z.drop_height_m,
              .segments = {},
              .bed_layers_kg_per_s = {}};
  const double v = p.speed_m_per_s, t_in = 1.0;
  r.window_start_s = t_in - z.lip_width_m / v;
  r.window_end_s = t_in + (p.aperture_m + w + z.lip_width_m) / v;
  const double period = z.pass_motion_sample_period_s;
  const int samples =
      static_cast<int>(std::ceil((r.window_end_s - r.window_start_s + 0.4) / period)) + 1;
  for (int i = 0; i < samples; ++i) {
    const double t = r.window_start_s - 0.2 + i * period;
    r.motion.push_back({t, v * (t - t_in), v});
  }
  plant::StreamSegment steady{0.0, r.window_end_s + 1.0, {}};
  for (const auto& c : line.material.classes)
    steady.flow_kg_per_s.push_back(line.feed.total_rate_kg_per_s * c.mass_fraction);
  r.stream.segments = {steady};
  return r;
}

double IdealShare(const plant::LineConfig& line, const PassVariant& v) {
  if (v.primary) {
    // The aperture over the stream for A / V of the window's (lip + A + W + lip) / V.
    const double a = line.primary.aperture_m;
    return a / (a + line.feed.stream_width_m + 2.0 * line.vezin.lip_width_m);
  }
  // A correct cutter keeps the stream for the time its sector is over it: the sector's
  // angle over the angle the leading edge turns through in the window.
  const plant::VezinGeometry g = plant::VezinGeometry::FromConfig(VariantVezin(line, v));
  return g.sector_share_of_window();
}

std::vector<PassVariant> ComparePassVariants(const plant::LineConfig& line, bool reference_only) {
  const plant::VezinConfig& v = line.vezin;
  const double d = line.material.top_size_m;
  std::vector<PassVariant> out = {
      {"reference", false, v.aperture_m, v.edge_angle_rad, v.cutter_speed_m_per_s}};
  if (reference_only) return out;
  // The study's levels (the study's parameter sweeps, scenarios/study/) around the reference, one
  // at a time.
  out.push_back({"A = 1 D", false, 1.0 * d, v.edge_angle_rad, v.cutter_speed_m_per_s});
  out.push_back({"A = 2 D", false, 2.0 * d, v.edge_angle_rad, v.cutter_speed_m_per_s});
  out.push_back(
      {"edge 20 deg", false, v.aperture_m, plant::DegToRad(20.0), v.cutter_speed_m_per_s});
  out.push_back({"105 cm/s", false, v.aperture_m, v.edge_angle_rad, 1.05});
  return out;
}

plant::VezinConfig VariantVezin(const plant::LineConfig& line, const PassVariant& v) {
  plant::VezinConfig z = line.vezin;
  z.aperture_m = v.aperture_m;
  z.edge_angle_rad = v.edge_angle_rad;
  z.cutter_speed_m_per_s = v.speed_m_per_s;
  return z;
}

plant::CutterPassRequest VariantRequest(const plant::LineConfig& line, const PassVariant& v,
                                        double flow_kg_per_s, std::uint64_t seed) {
  // The variant's vezin, and its pass as the line times it (plant_models/stations/vezin.h,
  // vezin_pass.cc): the window opens when the leading lip's outer edge meets the stream and
  // closes when the trailing lip's leaves; the path coordinate is the arc at the stream's
  // centre, 0 where the leading knife edge meets the stream; Vmax is quoted at r_e.
  const plant::VezinConfig z = VariantVezin(line, v);
  const plant::VezinGeometry g = plant::VezinGeometry::FromConfig(z);
  const double omega = v.speed_m_per_s / g.inner_radius_m();
  const double r_c = g.centre_radius_m();
  const double t_enter = 1.0;
  const double t_leave = t_enter + (g.leave_angle_rad() - g.enter_angle_rad()) / omega;
  // Constant speed, sampled as the plant samples it, from well before to well after.
  const double period = z.pass_motion_sample_period_s;
  const int samples = static_cast<int>(std::ceil((t_leave - t_enter + 0.4) / period)) + 1;
  std::vector<plant::MotionSample> motion;
  for (int i = 0; i < samples; ++i) {
    const double t = t_enter - 0.2 + i * period;
    motion.push_back({t, r_c * (omega * (t - t_enter) - g.lip_rad()), r_c * omega});
  }
  plant::CutterPassRequest r = plant::VezinPassRequest(z, line.belts.belt_2, line.material, t_enter,
                                                       t_leave, std::move(motion));
  r.seed = seed;
  // A mixed bed (no layers), steady.
  plant::StreamSegment steady{0.0, r.window_end_s + 1.0, {}};
  for (const auto& c : line.material.classes)
    steady.flow_kg_per_s.push_back(flow_kg_per_s * c.mass_fraction);
  r.stream.segments = {steady};
  return r;
}

std::optional<double> WelchPValue(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) return std::nullopt;
  const auto sa = plant::ComputeReplicateStats(a), sb = plant::ComputeReplicateStats(b);
  const double va = *sa.variance / static_cast<double>(a.size());
  const double vb = *sb.variance / static_cast<double>(b.size());
  const double diff = sa.mean - sb.mean;
  if (va + vb == 0.0) return diff == 0.0 ? 1.0 : 0.0;  // no spread: equal or not
  const double t = diff / std::sqrt(va + vb);
  const double dof =
      (va + vb) * (va + vb) /
      (va * va / static_cast<double>(a.size() - 1) + vb * vb / static_cast<double>(b.size() - 1));
  const boost::math::students_t dist(dof);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

namespace {

// One pass in Bullet, a clean cutter (Bullet's globals per pass), timed on this process.
EngineDraw BulletDraw(const dem::DemConfig& config, const plant::CutterPassRequest& request) {
  const double cpu0 = CpuSeconds(RUSAGE_SELF);
  dem::BulletPassModel model(config);
  const plant::CutterPassResult r = model.Pass(request);
  const dem::PassDiagnostics& dg = model.last_diagnostics();
  return {r.fed_kg,
          r.sample_kg,
          r.resting_kg,
          dg.particles_generated,
          r.wall_seconds,
          CpuSeconds(RUSAGE_SELF) - cpu0,
          static_cast<double>(dg.particle_steps),
          dg.simulated_s,
          config.time_step_s,
          dg.left};
}

// The same pass in LIGGGHTS. Its processes (and mpirun) are children, waited for within the
// pass, so their CPU is this process's children's.
EngineDraw LiggghtsDraw(const dem::liggghts::LiggghtsConfig& config, const PassVariant& variant,
                        int draw, bool keep_files, const plant::CutterPassRequest& request) {
  const double cpu0 = CpuSeconds(RUSAGE_CHILDREN);
  dem::liggghts::LiggghtsConfig lc = config;
  if (keep_files) {
    // Each pass in its own folder: OUT/liggghts/<pass>_draw_<i>/<cutter pass>/.
    std::string name = variant.label + "_draw_" + std::to_string(draw + 1);
    std::replace(name.begin(), name.end(), ' ', '_');
    lc.work_dir = (std::filesystem::path(config.work_dir) / name).string();
  }
  dem::liggghts::LiggghtsPassModel model(lc);
  const plant::CutterPassResult r = model.Pass(request);
  const auto& cost = model.last_cost();
  return {r.fed_kg,
          r.sample_kg,
          r.resting_kg,
          cost.particles,
          r.wall_seconds,
          CpuSeconds(RUSAGE_CHILDREN) - cpu0,
          static_cast<double>(cost.particle_steps),
          cost.simulated_s,
          cost.time_step_s,
          cost.left};
}

// Both engines' draws of one variant, their cost ratios and the per-class Welch tests.
VariantComparison CompareVariant(const plant::LineConfig& line, const PassVariant& v,
                                 const ComparePassOptions& options,
                                 const dem::DemConfig& bullet_config,
                                 const dem::liggghts::LiggghtsConfig& liggghts_config,
                                 const std::function<void(const std::string&)>& note) {
  const std::size_t n = line.material.classes.size();
  VariantComparison cmp;
  cmp.variant = v;
  cmp.ideal_share = IdealShare(line, v);
  std::vector<EngineDraw> bullet, liggghts;
  for (int i = 0; i < options.draws; ++i) {
    const std::uint64_t seed = kernel::RandomStreams::ReplicateSeed(options.seed, i);
    const auto request = v.primary ? PrimaryRequest(line, seed)
                                   : VariantRequest(line, v, options.flow_kg_per_s, seed);
    const std::string what =
        v.label + ", draw " + std::to_string(i + 1) + "/" + std::to_string(options.draws);
    if (note) note(what + ": Bullet");
    bullet.push_back(BulletDraw(bullet_config, request));
    if (note) note(what + ": LIGGGHTS");
    liggghts.push_back(LiggghtsDraw(liggghts_config, v, i, options.keep_liggghts_files, request));
  }
  std::vector<double> ratio, cpu_ratio;
  for (std::size_t i = 0; i < bullet.size(); ++i) {
    ratio.push_back(bullet[i].wall_s / liggghts[i].wall_s);
    cpu_ratio.push_back(bullet[i].cpu_s / liggghts[i].cpu_s);
  }
  cmp.wall_ratio = Median(ratio);
  cmp.cpu_ratio = Median(cpu_ratio);
  cmp.bullet = Summarise(std::move(bullet), n);
  cmp.liggghts = Summarise(std::move(liggghts), n);
  for (std::size_t c = 0; c < n; ++c) {
    cmp.p_value.push_back(WelchPValue(ClassValues(cmp.bullet, c), ClassValues(cmp.liggghts, c)));
  }
  return cmp;
}

}  // namespace

ComparePassResult RunComparePass(const scenarios::Scenario& scenario,
                                 const ComparePassOptions& options,
                                 const std::function<void(const std::string&)>& note) {
  // Intervals and the test need two draws; the study-scale pass may be run once.
  if (options.draws < (options.primary ? 1 : 2)) {
    throw std::invalid_argument("compare-pass: --draws must be at least 2 (1 with --primary)");
  }
  const plant::LineConfig& line = scenario.line;
  ComparePassResult result;
  result.scenario = scenario.line.name;
  result.draws = options.draws;
  result.seed = options.seed;
  for (const auto& c : line.material.classes) result.class_sizes_mm.push_back(c.diameter_m * 1e3);
  dem::DemConfig bullet_config = MakeDemConfig(scenario);  // the plant's belt 2 throws the stream
  bullet_config.threads = 1;                               // one core each
  dem::liggghts::LiggghtsConfig liggghts_config;
  liggghts_config.dem = bullet_config;
  liggghts_config.ranks = options.liggghts_ranks;
  liggghts_config.slice_s = options.liggghts_slice_s;
  liggghts_config.work_dir = (std::filesystem::path(options.out_dir) / "liggghts").string();
  liggghts_config.keep_files = options.keep_liggghts_files;

  std::vector<PassVariant> variants;
  if (options.primary) {
    const plant::PrimaryCutterConfig& p = line.primary;
    variants.push_back({"primary", true, p.aperture_m, line.vezin.edge_angle_rad, p.speed_m_per_s});
  } else {
    variants = ComparePassVariants(line, options.reference_only);
  }
  for (const PassVariant& v : variants) {
    result.variants.push_back(
        CompareVariant(line, v, options, bullet_config, liggghts_config, note));
  }
  return result;
}

int ComparePassCommand(const ComparePassOptions& options) {
  const scenarios::Scenario scenario =
      scenarios::LoadScenario(options.scenario, scenarios::ParseOverrides(options.sets));
  std::filesystem::create_directories(options.out_dir);
  const ComparePassResult result = RunComparePass(scenario, options, [](const std::string& what) {
    std::cerr << "compare-pass: " << what << "\n";
  });
  const std::filesystem::path dir = options.out_dir;
  WriteComparePassJson(result, dir / "compare_pass.json");
  const std::string table = ComparePassMarkdown(result);
  WriteFileAtomically(dir / "compare_pass.md", table);
  WriteComparePassSvg(result, dir / "compare_pass.svg");
  std::cout << table << "\nResults: " << (dir / "compare_pass.json").string() << "\n         "
            << (dir / "compare_pass.md").string() << "\n         "
            << (dir / "compare_pass.svg").string() << "\n";
  return 0;
}

Command AddComparePassCommand(CLI::App& app) {
  auto o = std::make_shared<ComparePassOptions>();
  auto* c = app.add_subcommand(
      "compare-pass", "The same cutter passes in Bullet and in LIGGGHTS, compared per class");
  c->add_option("FILE", o->scenario, "Scenario whose vezin, stream and material the passes use")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  c->add_option("--draws", o->draws,
                "Draws of the stream per pass and engine (2+; 1 with --primary)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  c->add_option("--seed", o->seed, "Base seed (draw i: ReplicateSeed(seed, i))")
      ->capture_default_str();
  c->add_option("--flow-kg-per-s", o->flow_kg_per_s, "Mass flow of the falling stream")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 100.0));
  c->add_option("--out", o->out_dir, "Output folder")->capture_default_str();
  c->add_option("--liggghts-ranks", o->liggghts_ranks, "MPI ranks of LIGGGHTS (mpirun -np N)")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  c->add_flag("--reference-only", o->reference_only, "Only the scenario's own pass");
  c->add_flag("--primary", o->primary,
              "The primary cutter's pass across the whole feed stream instead (study scale)");
  c->add_option("--liggghts-slice-s", o->liggghts_slice_s,
                "LIGGGHTS slice: particles enter and the state is written this often (s)")
      ->capture_default_str()
      ->check(CLI::Range(1e-5, 0.05));
  c->add_flag("--keep-liggghts-files", o->keep_liggghts_files,
              "Keep each LIGGGHTS pass's script, meshes, dump and log under OUT/liggghts");
  c->add_option("--set", o->sets, "KEY=VALUE on the scenario")->type_name("KEY=VALUE");
  return {c, [o] { return ComparePassCommand(*o); }};
}

}  // namespace sampleline::twin
