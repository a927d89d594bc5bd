#include "dem/lab/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "dem/lab/svg_plot.h"
#include "plant_models/number_text.h"

namespace sampleline::dem {
namespace {

// A figure of the report: significant digits, "-" for none (nan), "inf" for no bound.
std::string Fmt(double v, int digits = 4) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return "inf";
  return plant::Significant(v, digits);
}

bool Measured(const CalibrationRecord& r, Response resp) {
  for (const auto& a : r.design.analyses) {
    if (a.response == resp) return true;
  }
  return false;
}

std::string Coded(const std::vector<double>& x) {
  std::string s;
  for (double v : x) s += (s.empty() ? "" : ", ") + Fmt(v, 3);
  return "(" + s + ")";
}

std::string Knobs(const CalibrationRecord& r, const ContactKnobs& k) {
  std::string s;
  ContactKnobs copy = k;
  for (const auto& f : r.design.factors) {
    s += (s.empty() ? "" : ", ") + f.name + " " + Fmt(KnobByName(copy, f.name));
  }
  return s;
}

PlotPanel MainEffects(const CalibrationRecord& r, const ResponseAnalysis& a) {
  PlotPanel p;
  p.title = "main effects: " + ResponseName(a.response);
  p.x_label = "coded level (-1 low, +1 high)";
  p.y_label = ResponseName(a.response) +
              (ResponseUnit(a.response).empty() ? "" : " (" + ResponseUnit(a.response) + ")");
  const char* colours[] = {"#1f77b4", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  for (std::size_t i = 0; i < r.design.factors.size(); ++i) {
    PlotSeries s;
    s.label = r.design.factors[i].name;
    s.colour = colours[i % 6];
    s.lines = true;
    for (double level : {-1.0, 1.0}) {
      double sum = 0.0;
      int n = 0;
      for (const auto& run : r.design.runs) {
        if (run.role != "factorial" || run.coded[i] != level) continue;
        sum += run.Value(a.response);
        ++n;
      }
      s.x.push_back(level);
      s.y.push_back(n > 0 ? sum / n : std::nan(""));
    }
    p.series.push_back(s);
  }
  p.bands.push_back({"target " + Fmt(a.target), a.target, a.tolerance});
  return p;
}

PlotPanel AgainstFirstFactor(const CalibrationRecord& r, const ResponseAnalysis& a) {
  PlotPanel p;
  const auto& f = r.design.factors.front();
  p.title = ResponseName(a.response) + " of every run";
  p.x_label = f.name;
  p.y_label = ResponseName(a.response);
  const std::pair<const char*, const char*> roles[] = {
      {"factorial", "#1f77b4"}, {"centre", "#ff7f0e"}, {"verify", "#2ca02c"}};
  for (const auto& [role, colour] : roles) {
    PlotSeries s;
    s.label = role;
    s.colour = colour;
    for (const auto& run : r.design.runs) {
      if (run.role != role) continue;
      ContactKnobs k = run.knobs;
      s.x.push_back(KnobByName(k, f.name));
      s.y.push_back(run.Value(a.response));
    }
    p.series.push_back(s);
  }
  p.bands.push_back({"target " + Fmt(a.target), a.target, a.tolerance});
  return p;
}

void Write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// The title, the lab and the design's factors.
void MarkdownDesign(std::ostringstream& m, const CalibrationRecord& r) {
  const auto& d = r.design;
  const auto& o = r.options;
  m << "# Contact calibration by a designed experiment\n\n"
    << "Written by `sampleline calibrate`. Law: **" << d.law << "**; " << d.runs.size()
    << " lab runs, " << Fmt(d.wall_s, 3) << " s wall, "
    << Fmt(static_cast<double>(d.particle_steps), 3) << " particle-steps.\n\n"
    << "Virtual lab (dem/lab/calibration.h, incline.h, draw_down.h, box_flow.h): drop test ("
    << Fmt(o.drop_diameter_m * 1e3) << " mm sphere, " << Fmt(o.drop_height_m * 1e3)
    << " mm onto the sampler plate); incline test (a lone " << Fmt(o.incline.diameter_m * 1e3)
    << " mm sphere on the sampler's steel: the steepest tilt it rests on, beside the study's "
       "closed form); poured heap of "
    << o.heap_particles
    << " particles of the plant's size distribution on the belt surface, each entering the "
       "inlet only where it overlaps nothing (dem/lab/pour_inlet.h); draw-down test of "
    << o.draw_down_particles << " particles (box " << Fmt(o.draw_down.box_length_m * 1e3) << " x "
    << Fmt(o.draw_down.box_depth_m * 1e3) << " mm, slot " << Fmt(o.draw_down.slot_width_m * 1e3)
    << " mm); box-flow test of " << o.box_flow_particles << " particles (box "
    << Fmt(o.box_flow.box_length_m * 1e3) << " x " << Fmt(o.box_flow.box_depth_m * 1e3)
    << " mm, the gate opened). Size distribution (by mass):";
  for (const auto& c : o.material.classes) {
    m << " " << Fmt(c.diameter_m * 1e3) << " mm " << Fmt(c.mass_fraction * 100) << " %;";
  }
  m << "\n\n## Design\n\n2-level full factorial, " << o.replicates << " seed(s) per corner, "
    << o.centre_points << " centre point(s), " << o.verify_seeds
    << " verification seed(s) at the chosen knobs (base seed " << o.seed << ").\n\n"
    << "| factor | low (-1) | high (+1) |\n|---|---|---|\n";
  for (const auto& f : d.factors)
    m << "| " << f.name << " | " << Fmt(f.low) << " | " << Fmt(f.high) << " |\n";
}

// Every lab run, one row each.
void MarkdownRuns(std::ostringstream& m, const CalibrationRecord& r) {
  const auto& d = r.design;
  const double deg = 180.0 / std::numbers::pi;
  m << "\n## Runs\n\nrepose: the cone fit over the ring medians (dem/lab/heap_surface.h); +- its "
       "standard error over the sectors; ring max: the highest-particle-per-ring estimator of "
       "2026-12-15 on the same heap. Draw-down and slump: the line from the foot to the rim "
       "(dem/lab/lab_box.h); a figure marked * is a flank the box is too short for, no "
       "reading.\n\n"
       "| # | role | seed | coded | restitution | rest angle (deg) | repose (deg) | +- (deg) | "
       "ring max (deg) | draw-down (deg) | slump (deg) | heap particles | drained | CPU (s) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < d.runs.size(); ++i) {
    const auto& run = d.runs[i];
    m << "| " << i + 1 << " | " << run.role << " | " << run.seed << " | " << Coded(run.coded)
      << " | " << Fmt(run.drop.restitution) << " | " << Fmt(run.incline.rest_angle_rad * deg, 3)
      << " | " << (Measured(r, Response::kReposeAngle) ? Fmt(run.heap.angle_rad * deg, 3) : "-")
      << " | "
      << (Measured(r, Response::kReposeAngle)
              ? Fmt(run.heap.surface.standard_error_rad * deg, 2) + " | " +
                    Fmt(run.heap.surface.ring_max_angle_rad * deg, 3)
              : "- | -")
      << " | "
      << (Measured(r, Response::kDrawDownAngle)
              ? Fmt(run.draw_down.angle_rad * deg, 3) + (run.draw_down.Bounded() ? "*" : "")
              : "-")
      << " | "
      << (Measured(r, Response::kSlumpAngle) ? Fmt(run.box_flow.slope.angle_rad * deg, 3) +
                                                   (run.box_flow.slope.bounded_by_wall ? "*" : "")
                                             : "-")
      << " | " << run.heap.particles << " | " << run.draw_down.drained << " | " << Fmt(run.cpu_s, 3)
      << " |\n";
  }
}

// Per response, the analysis of variance and the response surface.
void MarkdownAnalyses(std::ostringstream& m, const CalibrationRecord& r) {
  const auto& d = r.design;
  m << "\n## Analysis of variance\n\n";
  for (const auto& a : d.analyses) {
    m << "### " << ResponseName(a.response) << " (" << (a.InObjective() ? "target " : "beside ")
      << Fmt(a.target) << " " << ResponseUnit(a.response)
      << (a.InObjective() ? "" : ", the internal friction angle: no lab figure, not a target")
      << ")\n\n"
      << "Error: " << a.error_source << ", " << a.error_dof << " dof, mean square "
      << Fmt(a.error_mean_square) << "; curvature (centre mean - factorial mean) "
      << Fmt(a.curvature)
      << ".\n\n| term | effect | sum of squares | F | p |\n|---|---|---|---|---|\n";
    for (const auto& e : a.effects) {
      m << "| " << e.term << " | " << Fmt(e.effect) << " | " << Fmt(e.sum_squares) << " | "
        << Fmt(e.f, 3) << " | " << Fmt(e.p, 3) << " |\n";
    }
    m << "\nResponse surface (coded): y = " << Fmt(a.coefficients[0]);
    for (std::size_t t = 0; t < a.effects.size(); ++t) {
      m << " + " << Fmt(a.coefficients[t + 1]) << " [" << a.effects[t].term << "]";
    }
    m << "\n\n";
  }
}

// The chosen knobs and their verification.
void MarkdownChosen(std::ostringstream& m, const CalibrationRecord& r) {
  const auto& d = r.design;
  const auto& o = r.options;
  m << "## Chosen knobs\n\nAt coded " << Coded(d.chosen_coded) << ": **" << Knobs(r, d.chosen)
    << "**."
    << (o.verify_seeds == 0 ? " **Not verified yet** (no verification seeds: the surface's "
                              "prediction only)."
                            : "")
    << "\n\n| response | target | surface predicts | verified mean | seed-to-seed sd | "
       "standard error of the mean | residual |\n|---|---|---|---|---|---|---|\n";
  for (const auto& v : d.verified) {
    m << "| " << ResponseName(v.response) << " | " << Fmt(v.target) << " | " << Fmt(v.predicted)
      << " | " << Fmt(v.mean) << " | " << Fmt(v.sd) << " | "
      << Fmt(v.sd / std::sqrt(static_cast<double>(std::max(1, o.verify_seeds)))) << " | "
      << Fmt(v.residual) << " |\n";
  }
}

// The soft law's dashpot and heap, when calibrated.
void MarkdownSoftLaw(std::ostringstream& m, const CalibrationRecord& r) {
  const auto& o = r.options;
  const double deg = 180.0 / std::numbers::pi;
  if (r.soft_damping) {
    const auto& s = *r.soft_damping;
    m << "\n## Soft law (Hertz-Mindlin)\n\nDashpot: soft_restitution_scale **" << Fmt(s.scale)
      << "** makes the " << Fmt(o.drop_diameter_m * 1e3) << " mm drop test rebound at "
      << Fmt(r.base.material.restitution) << " with a contact that cannot pull (time step "
      << Fmt(r.soft_time_step_s) << " s; bisection, " << s.tried.size()
      << " drop tests). Check at every class:\n\n| diameter (mm) | impact (m/s) | rebound (m/s) | "
         "restitution |\n|---|---|---|---|\n";
    for (const auto& [dia, res] : s.check) {
      m << "| " << Fmt(dia * 1e3) << " | " << Fmt(res.impact_speed_m_per_s) << " | "
        << Fmt(res.rebound_speed_m_per_s) << " | " << Fmt(res.restitution) << " |\n";
    }
  }
  if (r.soft_heap) {
    const auto& h = *r.soft_heap;
    m << "\nSoft-law heap at the chosen rolling and friction knobs (" << h.particles
      << " particles, one seed): angle of repose " << Fmt(h.angle_rad * deg, 3) << " +- "
      << Fmt(h.surface.standard_error_rad * deg, 2) << " deg (height " << Fmt(h.height_m * 1e3, 3)
      << " mm, foot radius " << Fmt(h.radius_m * 1e3, 3) << " mm, " << h.surface.fitted_rings.size()
      << " rings fitted), " << Fmt(h.wall_s, 3) << " s wall.\n";
  }
}

// The contact parameters the chosen knobs map to, per pair.
void MarkdownPairs(std::ostringstream& m, const CalibrationRecord& r) {
  m << "\n## Mapped parameters at the chosen knobs\n\n| pair | friction | rolling arm (mm) | "
       "restitution |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.pairs.names.size(); ++i) {
    const auto& p = r.pairs.params[i];
    m << "| " << r.pairs.names[i] << " | " << Fmt(p.friction) << " | "
      << Fmt(p.rolling_friction_m * 1e3) << " | " << Fmt(p.restitution) << " |\n";
  }
}

}  // namespace

std::string CalibrationMarkdown(const CalibrationRecord& r) {
  std::ostringstream m;
  MarkdownDesign(m, r);
  MarkdownRuns(m, r);
  MarkdownAnalyses(m, r);
  MarkdownChosen(m, r);
  MarkdownSoftLaw(m, r);
  MarkdownPairs(m, r);
  m << "\n## Plots\n\n![main effects](main_effects.svg)\n\n![responses](responses.svg)\n";
  return m.str();
}

std::string CalibrationCsv(const CalibrationRecord& r) {
  std::ostringstream c;
  const double deg = 180.0 / std::numbers::pi;
  c << "run,role,seed";
  for (const auto& f : r.design.factors) c << "," << f.name;
  c << ",restitution,repose_deg,repose_se_deg,ring_max_deg,height_mm,foot_radius_mm,draw_down_deg,"
       "heap_particles,drained,particle_steps,wall_s,overlapping_pours,pour_s,cpu_s,"
       "rest_angle_deg,draw_down_bounded,slump_deg,slump_bounded\n";
  for (std::size_t i = 0; i < r.design.runs.size(); ++i) {
    const auto& run = r.design.runs[i];
    c << i + 1 << "," << run.role << "," << run.seed;
    ContactKnobs k = run.knobs;
    for (const auto& f : r.design.factors) c << "," << Fmt(KnobByName(k, f.name), 6);
    c << "," << Fmt(run.drop.restitution, 6) << "," << Fmt(run.heap.angle_rad * deg, 6) << ","
      << Fmt(run.heap.surface.standard_error_rad * deg, 4) << ","
      << Fmt(run.heap.surface.ring_max_angle_rad * deg, 6) << "," << Fmt(run.heap.height_m * 1e3, 5)
      << "," << Fmt(run.heap.radius_m * 1e3, 5) << "," << Fmt(run.draw_down.angle_rad * deg, 6)
      << "," << run.heap.particles << "," << run.draw_down.drained << ","
      << run.heap.particle_steps + run.draw_down.particle_steps + run.box_flow.particle_steps << ","
      << Fmt(run.heap.wall_s + run.draw_down.wall_s + run.box_flow.wall_s, 4) << ","
      << run.heap.overlapping_pours << "," << Fmt(run.heap.pour_s, 4) << "," << Fmt(run.cpu_s, 4)
      << "," << Fmt(run.incline.rest_angle_rad * deg, 6) << "," << (run.draw_down.Bounded() ? 1 : 0)
      << "," << Fmt(run.box_flow.slope.angle_rad * deg, 6) << ","
      << (run.box_flow.slope.bounded_by_wall ? 1 : 0) << "\n";
  }
  return c.str();
}

std::string ChosenKnobsYaml(const CalibrationRecord& r) {
  std::ostringstream y;
  const bool soft = r.design.law == "hertz_mindlin";
  y << "# The chosen knobs of a designed experiment (sampleline calibrate, law " << r.design.law
    << "; calibration.md beside this file has the design, its analysis and the verification).\n"
    << "# Load it as a scenario (sampleline calibrate chosen.yaml --heap-only ...), or copy the\n"
    << "# dem.contact keys into the defaults to ship them (docs/calibration.md).\n"
    << (r.options.verify_seeds == 0
            ? "# NOT VERIFIED: chosen from the factorial runs alone (--verify-seeds 0); do not "
              "ship it before a verification.\n"
            : "")
    << "name: chosen_knobs\ndem:\n";
  if (soft) y << "  contact_law: hertz_mindlin\n";
  y << "  contact:\n";
  ContactKnobs k = r.design.chosen;
  for (const auto& f : r.design.factors) {
    y << "    " << f.name << ": " << Fmt(KnobByName(k, f.name), 6) << "\n";
  }
  if (soft) {
    // The dashpot the design ran with (the drop test's, when calibrate calibrated it).
    bool varied = false;
    for (const auto& f : r.design.factors) varied = varied || f.name == "soft_restitution_scale";
    if (!varied) y << "    soft_restitution_scale: " << Fmt(k.soft_restitution_scale, 6) << "\n";
  }
  return y.str();
}

std::string HeapGrainsCsv(const HeapTestResult& heap) {
  std::ostringstream c;
  c << "x_mm,y_mm,z_mm,radius_mm\n";
  for (const auto& g : heap.grains) {
    c << Fmt(g.x * 1e3, 6) << "," << Fmt(g.y * 1e3, 6) << "," << Fmt(g.z * 1e3, 6) << ","
      << Fmt(g.radius * 1e3, 6) << "\n";
  }
  return c.str();
}

std::string HeapProfileCsv(const HeapTestResult& heap) {
  const HeapSurface& s = heap.surface;
  std::ostringstream c;
  c << "r_mm,surface_mm,fitted";
  const std::size_t sectors = s.cell_z_m.empty() ? 0 : s.cell_z_m.front().size();
  for (std::size_t k = 0; k < sectors; ++k) c << ",sector_" << k << "_mm";
  c << "\n";
  for (std::size_t b = 0; b < s.ring_r_m.size(); ++b) {
    const bool fitted = std::find(s.fitted_rings.begin(), s.fitted_rings.end(),
                                  static_cast<int>(b)) != s.fitted_rings.end();
    c << Fmt(s.ring_r_m[b] * 1e3, 5) << ","
      << (s.ring_z_m[b] < 0 ? "-1" : Fmt(s.ring_z_m[b] * 1e3, 5)) << "," << (fitted ? 1 : 0);
    for (double z : s.cell_z_m[b]) c << "," << (z < 0 ? "-1" : Fmt(z * 1e3, 5));
    c << "\n";
  }
  return c.str();
}

std::vector<std::filesystem::path> WriteHeapDump(const std::filesystem::path& dir,
                                                 const std::string& stem,
                                                 const HeapTestResult& heap) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path grains = dir / (stem + "_grains.csv");
  const std::filesystem::path profile = dir / (stem + "_profile.csv");
  Write(grains, HeapGrainsCsv(heap));
  Write(profile, HeapProfileCsv(heap));
  return {grains, profile};
}

std::vector<std::filesystem::path> WriteCalibrationReport(const std::filesystem::path& dir,
                                                          const CalibrationRecord& r) {
  std::filesystem::create_directories(dir);
  std::vector<PlotPanel> effects;
  std::vector<PlotPanel> responses;
  for (const auto& a : r.design.analyses) {
    effects.push_back(MainEffects(r, a));
    responses.push_back(AgainstFirstFactor(r, a));
  }
  const std::vector<std::pair<std::string, std::string>> files = {
      {"calibration.md", CalibrationMarkdown(r)},
      {"runs.csv", CalibrationCsv(r)},
      {"chosen.yaml", ChosenKnobsYaml(r)},
      {"main_effects.svg", SvgPanels(effects)},
      {"responses.svg", SvgPanels(responses)}};
  std::vector<std::filesystem::path> out;
  for (const auto& [name, text] : files) {
    Write(dir / name, text);
    out.push_back(dir / name);
  }
  return out;
}

}  // namespace sampleline::dem
