#include "twin/segregation_fit_plot.h"

#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>
#include <cstdio>

#include "dem/svg_plot.h"

namespace sampleline::twin {
namespace {

// Mass of run `r` in bin b, class c (0 beyond its last bin).
double Cell(const plant::DischargeCurves& run, std::size_t b, std::size_t c) {
  return b < run.mass_kg.size() ? run.mass_kg[b][c] : 0.0;
}

}  // namespace

SpreadComparison CompareWithSpread(const plant::DischargeRuns& data,
                                   const plant::DischargeCurves& model) {
  SpreadComparison out;
  out.runs = static_cast<int>(data.runs.size());
  if (data.runs.empty() || model.mass_kg.empty()) return out;
  const double n = static_cast<double>(data.runs.size());
  double misfit2 = 0.0, sd2 = 0.0;
  int within_sd = 0, within_se = 0;
  const std::size_t classes = model.mass_kg.front().size();
  std::vector<double> class_misfit2(classes, 0.0), class_sd2(classes, 0.0);
  std::vector<int> class_cells(classes, 0);
  for (std::size_t b = 0; b < model.mass_kg.size(); ++b) {
    for (std::size_t c = 0; c < model.mass_kg[b].size(); ++c) {
      double mean = 0.0;
      for (const auto& run : data.runs) mean += Cell(run, b, c) / n;
      double var = 0.0;
      for (const auto& run : data.runs) var += std::pow(Cell(run, b, c) - mean, 2);
      const double sd = n > 1 ? std::sqrt(var / (n - 1)) : 0.0;
      if (mean <= 0.0 && model.mass_kg[b][c] <= 0.0) continue;  // nothing there in either
      const double miss = std::fabs(mean - model.mass_kg[b][c]);
      misfit2 += miss * miss;
      sd2 += sd * sd;
      class_misfit2[c] += miss * miss;
      class_sd2[c] += sd * sd;
      ++class_cells[c];
      within_sd += miss <= sd ? 1 : 0;
      within_se += miss <= 2.0 * sd / std::sqrt(n) ? 1 : 0;
      ++out.cells;
    }
  }
  if (out.cells == 0) return out;
  out.rms_misfit_kg = std::sqrt(misfit2 / out.cells);
  out.rms_sd_kg = std::sqrt(sd2 / out.cells);
  out.share_within_sd = static_cast<double>(within_sd) / out.cells;
  out.share_within_2se = static_cast<double>(within_se) / out.cells;
  for (std::size_t c = 0; c < classes; ++c) {
    const bool spread = n > 1 && class_sd2[c] > 0.0;
    const double ratio = spread ? class_misfit2[c] / (class_sd2[c] / n) : std::nan("");
    out.class_variance_ratio.push_back(ratio);
    double p = std::nan("");
    if (spread) {
      const boost::math::fisher_f f(class_cells[c], class_cells[c] * (n - 1.0));
      p = boost::math::cdf(boost::math::complement(f, ratio));
    }
    out.class_p_value.push_back(p);
  }
  if (n > 1 && sd2 > 0.0) {
    out.variance_ratio = misfit2 / (sd2 / n);
    const boost::math::fisher_f f(out.cells, out.cells * (n - 1.0));
    out.p_value = boost::math::cdf(boost::math::complement(f, out.variance_ratio));
  }
  return out;
}

bool SpreadComparison::WithinSpread() const {
  if (runs < 2 || !(p_value >= 0.05)) return false;
  for (double p : class_p_value) {
    if (!std::isnan(p) && p < 0.01) return false;
  }
  return true;
}

std::string SegregationFitSvg(const plant::SegregationExperiment& experiment,
                              const plant::DischargeCurves& model) {
  const plant::DischargeRuns& data = experiment.data;
  const double bin = model.bin_s;
  std::vector<dem::PlotPanel> panels;
  for (std::size_t c = 0; c < experiment.trip.material.classes.size(); ++c) {
    dem::PlotPanel p;
    char title[96];
    std::snprintf(title, sizeof title, "%s: %.1f mm", experiment.name.c_str(),
                  experiment.trip.material.classes[c].diameter_m * 1e3);
    p.title = title;
    p.x_label = "time from the first mass at the pulley (s)";
    p.y_label = "flow (g/s)";
    for (const auto& run : data.runs) {
      dem::PlotSeries s{"", "#bbbbbb", {}, {}, true};
      for (std::size_t b = 0; b < model.mass_kg.size(); ++b) {
        s.x.push_back((static_cast<double>(b) + 0.5) * bin);
        s.y.push_back(Cell(run, b, c) / bin * 1e3);
      }
      p.series.push_back(std::move(s));
    }
    p.series.front().label = "runs";
    dem::PlotSeries mean{"mean of runs", "#000000", {}, {}, false};
    dem::PlotSeries fit{"model", "#d62728", {}, {}, true};
    for (std::size_t b = 0; b < model.mass_kg.size(); ++b) {
      double m = 0.0;
      for (const auto& run : data.runs)
        m += Cell(run, b, c) / static_cast<double>(data.runs.size());
      const double t = (static_cast<double>(b) + 0.5) * bin;
      mean.x.push_back(t);
      mean.y.push_back(m / bin * 1e3);
      fit.x.push_back(t);
      fit.y.push_back(model.mass_kg[b][c] / bin * 1e3);
    }
    p.series.push_back(std::move(mean));
    p.series.push_back(std::move(fit));
    panels.push_back(std::move(p));
  }
  return dem::SvgPanels(panels);
}

}  // namespace sampleline::twin
