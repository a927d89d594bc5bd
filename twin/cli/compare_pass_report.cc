#include "twin/cli/compare_pass_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "twin/atomic_file.h"
#include "twin/labels.h"

namespace sampleline::twin {
namespace {

using nlohmann::json;

std::string Sci(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

// "mean +- half-width" (or "-" without an extraction: the study, never 0 % or NaN).
std::string Interval(const std::optional<plant::ReplicateStats>& s, int digits) {
  if (!s) return "-";
  return Fixed(s->mean, digits) + (s->half_width ? " ± " + Fixed(*s->half_width, digits) : "");
}

json Stats(const plant::ReplicateStats& s) {
  return {{"mean", s.mean},
          {"half_width_95", s.half_width ? json(*s.half_width) : json(nullptr)},
          {"n", s.n}};
}

json Left(const std::vector<dem::LeftParticle>& left, const std::vector<double>& sizes_mm) {
  json a = json::array();
  for (const dem::LeftParticle& p : left) {
    a.push_back({{"id", p.id},
                 {"class_mm", sizes_mm.at(static_cast<std::size_t>(p.class_index))},
                 {"cutter_frame_mm", {p.local[0] * 1e3, p.local[1] * 1e3, p.local[2] * 1e3}},
                 {"place", dem::CutterPlaceName(p.place)},
                 {"speed_m_per_s", p.speed_m_per_s},
                 {"slow_s", p.slow_s},
                 {"resting", p.resting}});
  }
  return a;
}

// "4 (chute 3, lip 1; 2.5 mm 4)": how many of `left` are resting (or in flight), where, and
// of which classes, over all the draws.
std::string LeftSummary(const EngineSummary& e, bool resting, const std::vector<double>& sizes_mm) {
  std::map<std::string, int> places;
  std::vector<int> classes(sizes_mm.size(), 0);
  int n = 0;
  for (const EngineDraw& d : e.draws) {
    for (const dem::LeftParticle& p : d.left) {
      if (p.resting != resting) continue;
      ++n;
      ++places[dem::CutterPlaceName(p.place)];
      ++classes.at(static_cast<std::size_t>(p.class_index));
    }
  }
  std::string o = std::to_string(n);
  if (n == 0) return o;
  std::string sep = " (";
  for (const auto& [place, k] : places) {
    o += sep + place + " " + std::to_string(k);
    sep = ", ";
  }
  sep = "; ";
  for (std::size_t c = 0; c < classes.size(); ++c) {
    if (classes[c] == 0) continue;
    o += sep + ClassLabel(sizes_mm[c]) + " " + std::to_string(classes[c]);
    sep = ", ";
  }
  return o + ")";
}

json Engine(const EngineSummary& e, const std::vector<double>& sizes_mm) {
  json classes = json::array();
  for (const auto& s : e.extraction) classes.push_back(s ? Stats(*s) : json(nullptr));
  json draws = json::array();
  for (const EngineDraw& d : e.draws) {
    draws.push_back({{"fed_kg", d.fed_kg},
                     {"sample_kg", d.sample_kg},
                     {"blade_top_kg", d.resting_kg},
                     {"particles", d.particles},
                     {"wall_s", d.wall_s},
                     {"cpu_s", d.cpu_s},
                     {"particle_steps", d.particle_steps},
                     {"simulated_s", d.simulated_s},
                     {"time_step_s", d.time_step_s},
                     {"left", Left(d.left, sizes_mm)}});
  }
  return {{"extraction_pct", classes},
          {"sample_share", Stats(e.sample_share)},
          {"blade_top_kg", Stats(e.blade_top_kg)},
          {"wall_s", Stats(e.wall_s)},
          {"cpu_s", Stats(e.cpu_s)},
          {"particle_steps_per_s", Stats(e.particle_steps_per_s)},
          {"simulated_s_per_wall_s", Stats(e.simulated_s_per_wall_s)},
          {"draws", draws}};
}

}  // namespace

void WriteComparePassJson(const ComparePassResult& r, const std::filesystem::path& file) {
  json variants = json::array();
  for (const VariantComparison& v : r.variants) {
    json p = json::array();
    for (const auto& x : v.p_value) p.push_back(x ? json(*x) : json(nullptr));
    variants.push_back({{"label", v.variant.label},
                        {"aperture_mm", v.variant.aperture_m * 1e3},
                        {"edge_angle_deg", v.variant.edge_angle_rad * 180.0 / M_PI},
                        {"speed_cm_per_s", v.variant.speed_m_per_s * 100.0},
                        {"ideal_share", v.ideal_share},
                        {"bullet", Engine(v.bullet, r.class_sizes_mm)},
                        {"liggghts", Engine(v.liggghts, r.class_sizes_mm)},
                        {"welch_p", p},
                        {"wall_ratio_bullet_over_liggghts", v.wall_ratio},
                        {"cpu_ratio_bullet_over_liggghts", v.cpu_ratio}});
  }
  WriteFileAtomically(file, json({{"scenario", r.scenario},
                                  {"class_sizes_mm", r.class_sizes_mm},
                                  {"draws", r.draws},
                                  {"seed", r.seed},
                                  {"passes", variants}})
                                    .dump(1) +
                                "\n");
}

std::string ComparePassMarkdown(const ComparePassResult& r) {
  std::ostringstream o;
  o << "Per-class extraction (%, mean ± 95 % half-width over " << r.draws
    << " draws; same particles in both engines), sample share of the mass fed in the window "
       "(ideal: the sector's share of the window, in each p row), mass on the blade tops after the "
       "pass, and cost (one core each: wall "
       "and CPU seconds "
       "per pass, rates per wall second). "
       "p: Welch's t-test of the two engines' extractions.\n\n";
  o << "| pass | engine |";
  for (double d : r.class_sizes_mm) o << " " << ClassLabel(d) << " |";
  o << " sample share | blade top (g) | wall (s) | CPU (s) | particle-steps/s | sim s / wall s "
       "|\n|---|---|";
  for (std::size_t i = 0; i < r.class_sizes_mm.size(); ++i) o << "---|";
  o << "---|---|---|---|---|---|\n";
  for (const VariantComparison& v : r.variants) {
    const std::string pass = v.variant.label + " (A " + Fixed(v.variant.aperture_m * 1e3, 0) +
                             " mm, " + Fixed(v.variant.edge_angle_rad * 180.0 / M_PI, 0) +
                             " deg, " + Fixed(v.variant.speed_m_per_s * 100.0, 0) + " cm/s)";
    for (const auto* e : {&v.bullet, &v.liggghts}) {
      o << "| " << (e == &v.bullet ? pass : "") << " | " << (e == &v.bullet ? "Bullet" : "LIGGGHTS")
        << " |";
      for (const auto& s : e->extraction) o << " " << Interval(s, 1) << " |";
      o << " " << Interval(e->sample_share, 3) << " |"
        << " " << Fixed(e->blade_top_kg.mean * 1e3, 2) << " |"
        << " " << Fixed(e->wall_s.mean, 2) << " |"
        << " " << Fixed(e->cpu_s.mean, 2) << " |"
        << " " << Sci(e->particle_steps_per_s.mean) << " |"
        << " " << Sci(e->simulated_s_per_wall_s.mean) << " |\n";
    }
    o << "| | p (ideal share " << Fixed(v.ideal_share, 3) << ", Bullet/LIGGGHTS wall "
      << Fixed(v.wall_ratio, 3) << ", CPU " << Fixed(v.cpu_ratio, 3) << ") |";
    for (const auto& p : v.p_value) o << " " << (p ? Fixed(*p, 2) : std::string("-")) << " |";
    o << " | | | | | |\n";
  }
  // Where the blade-top mass is (dem/pass_leftovers.h), and what still moved at the end.
  o << "\nLeft on or in the cutter at the end of the pass, particles over all draws, by place "
       "(cutter frame) and class: resting (the blade-top column) and in flight.\n\n"
       "| pass | engine | resting | in flight |\n|---|---|---|---|\n";
  for (const VariantComparison& v : r.variants) {
    for (const auto* e : {&v.bullet, &v.liggghts}) {
      o << "| " << (e == &v.bullet ? v.variant.label : "") << " | "
        << (e == &v.bullet ? "Bullet" : "LIGGGHTS") << " | "
        << LeftSummary(*e, true, r.class_sizes_mm) << " | "
        << LeftSummary(*e, false, r.class_sizes_mm) << " |\n";
    }
  }
  return o.str();
}

void WriteComparePassSvg(const ComparePassResult& r, const std::filesystem::path& file) {
  // One panel per pass: extraction per class, both engines side by side with their 95 %
  // intervals, the 100 % target dashed.
  const double pw = 260, ph = 220, left = 45, top = 30, gap = 20;
  const std::size_t nv = r.variants.size(), nc = r.class_sizes_mm.size();
  double y_max = 150.0;
  for (const auto& v : r.variants) {
    for (const auto* e : {&v.bullet, &v.liggghts}) {
      for (const auto& s : e->extraction) {
        if (s) y_max = std::max(y_max, s->high().value_or(s->mean));
      }
    }
  }
  y_max = std::ceil(y_max / 50.0) * 50.0;
  const double width = left + static_cast<double>(nv) * (pw + gap), height = top + ph + 60;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o << "<text x=\"" << left
    << "\" y=\"16\">Extraction per class (%), mean and 95 % interval: "
       "<tspan fill=\"#1f77b4\">Bullet</tspan>, <tspan fill=\"#d62728\">LIGGGHTS</tspan></text>\n";
  for (std::size_t k = 0; k < nv; ++k) {
    const VariantComparison& v = r.variants[k];
    const double x0 = left + static_cast<double>(k) * (pw + gap);
    auto y = [&](double pct) { return top + ph * (1.0 - std::clamp(pct, 0.0, y_max) / y_max); };
    o << "<rect x=\"" << x0 << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#888\"/>\n";
    o << "<text x=\"" << x0 + 4 << "\" y=\"" << top + 14 << "\">" << v.variant.label << "</text>\n";
    o << "<line x1=\"" << x0 << "\" x2=\"" << x0 + pw << "\" y1=\"" << y(100) << "\" y2=\""
      << y(100) << "\" stroke=\"#444\" stroke-dasharray=\"4 3\"/>\n";
    if (k == 0) {
      for (double t = 0; t <= y_max; t += 50) {
        o << "<text x=\"" << x0 - 4 << "\" y=\"" << y(t) + 4 << "\" text-anchor=\"end\">" << t
          << "</text>\n";
      }
    }
    for (std::size_t c = 0; c < nc; ++c) {
      const double xc = x0 + pw * (static_cast<double>(c) + 0.5) / static_cast<double>(nc);
      o << "<text x=\"" << xc << "\" y=\"" << top + ph + 14 << "\" text-anchor=\"middle\">"
        << ClassLabel(r.class_sizes_mm[c]) << "</text>\n";
      int side = 0;
      for (const auto* e : {&v.bullet, &v.liggghts}) {
        const auto& s = e->extraction[c];
        const double xe = xc + (side == 0 ? -7.0 : 7.0);
        const char* colour = side++ == 0 ? "#1f77b4" : "#d62728";
        if (!s) continue;
        if (s->half_width) {
          o << "<line x1=\"" << xe << "\" x2=\"" << xe << "\" y1=\"" << y(*s->low()) << "\" y2=\""
            << y(*s->high()) << "\" stroke=\"" << colour << "\"/>\n";
        }
        o << "<circle cx=\"" << xe << "\" cy=\"" << y(s->mean) << "\" r=\"3\" fill=\"" << colour
          << "\"/>\n";
      }
    }
  }
  o << "</svg>\n";
  WriteFileAtomically(file, o.str());
}

}  // namespace sampleline::twin
