#include "twin/analysis/segregation_fit_plot.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "dem/lab/svg_plot.h"

namespace sampleline::twin {
namespace {

// Mass of run `r` in bin b, class c (0 beyond its last bin).
double Cell(const plant::DischargeCurves& run, std::size_t b, std::size_t c) {
  return b < run.mass_kg.size() ? run.mass_kg[b][c] : 0.0;
}

}  // namespace

namespace {

// Sums over the cells (bins x classes with mass in the runs' mean or the model) of one set of
// runs against the model: cell(r, b, c) is run r's mass in bin b, class c.
struct SpreadSums {
  double misfit2 = 0.0, sd2 = 0.0;
  int cells = 0, within_sd = 0, within_se = 0;
  std::vector<double> class_misfit2, class_sd2;
  std::vector<int> class_cells;
};

template <typename CellOf>
SpreadSums Sum(const plant::DischargeCurves& model, std::size_t runs, const CellOf& cell) {
  SpreadSums out;
  const std::size_t classes = model.mass_kg.front().size();
  out.class_misfit2.assign(classes, 0.0);
  out.class_sd2.assign(classes, 0.0);
  out.class_cells.assign(classes, 0);
  const double n = static_cast<double>(runs);
  for (std::size_t b = 0; b < model.mass_kg.size(); ++b) {
    for (std::size_t c = 0; c < classes; ++c) {
      double mean = 0.0;
      for (std::size_t r = 0; r < runs; ++r) mean += cell(r, b, c) / n;
      double var = 0.0;
      for (std::size_t r = 0; r < runs; ++r) var += std::pow(cell(r, b, c) - mean, 2);
      const double sd = runs > 1 ? std::sqrt(var / (n - 1)) : 0.0;
      if (mean <= 0.0 && model.mass_kg[b][c] <= 0.0) continue;  // nothing there in either
      const double miss = std::fabs(mean - model.mass_kg[b][c]);
      out.misfit2 += miss * miss;
      out.sd2 += sd * sd;
      out.class_misfit2[c] += miss * miss;
      out.class_sd2[c] += sd * sd;
      ++out.class_cells[c];
      out.within_sd += miss <= sd ? 1 : 0;
      out.within_se += miss <= 2.0 * sd / std::sqrt(n) ? 1 : 0;
      ++out.cells;
    }
  }
  return out;
}

double Ratio(double misfit2, double sd2, double runs) {
  return sd2 > 0.0 ? misfit2 / (sd2 / runs) : HUGE_VAL;
}

}  // namespace

SpreadComparison CompareWithSpread(const plant::DischargeRuns& data,
                                   const plant::DischargeCurves& model,
                                   const plant::PerClass& particle_kg, int draws,
                                   std::uint64_t seed) {
  SpreadComparison out;
  out.runs = static_cast<int>(data.runs.size());
  if (data.runs.empty() || model.mass_kg.empty()) return out;
  const std::size_t runs = data.runs.size();
  const double n = static_cast<double>(runs);
  const std::size_t classes = model.mass_kg.front().size();
  const SpreadSums obs = Sum(model, runs, [&](std::size_t r, std::size_t b, std::size_t c) {
    return Cell(data.runs[r], b, c);
  });
  if (obs.cells == 0) return out;
  out.cells = obs.cells;
  out.rms_misfit_kg = std::sqrt(obs.misfit2 / obs.cells);
  out.rms_sd_kg = std::sqrt(obs.sd2 / obs.cells);
  out.share_within_sd = static_cast<double>(obs.within_sd) / obs.cells;
  out.share_within_2se = static_cast<double>(obs.within_se) / obs.cells;
  out.variance_ratio = Ratio(obs.misfit2, obs.sd2, n);
  for (std::size_t c = 0; c < classes; ++c) {
    out.class_variance_ratio.push_back(
        obs.class_sd2[c] > 0.0 ? Ratio(obs.class_misfit2[c], obs.class_sd2[c], n) : std::nan(""));
  }
  out.class_p_value.assign(classes, std::nan(""));
  if (runs < 2 || draws <= 0 || particle_kg.size() != classes) return out;
  // The null: runs of whole particles, Poisson around the model in every cell.
  std::mt19937_64 rng(seed);
  const std::size_t bins = model.mass_kg.size();
  std::vector<double> synthetic(runs * bins * classes);
  int pooled_beyond = 0;
  std::vector<int> class_beyond(classes, 0);
  for (int k = 0; k < draws; ++k) {
    for (std::size_t r = 0; r < runs; ++r) {
      for (std::size_t b = 0; b < bins; ++b) {
        for (std::size_t c = 0; c < classes; ++c) {
          const double mean = model.mass_kg[b][c] / particle_kg[c];
          double count = 0.0;
          if (mean > 0.0) count = static_cast<double>(std::poisson_distribution<long>(mean)(rng));
          synthetic[(r * bins + b) * classes + c] = count * particle_kg[c];
        }
      }
    }
    const SpreadSums null = Sum(model, runs, [&](std::size_t r, std::size_t b, std::size_t c) {
      return synthetic[(r * bins + b) * classes + c];
    });
    pooled_beyond += Ratio(null.misfit2, null.sd2, n) >= out.variance_ratio ? 1 : 0;
    for (std::size_t c = 0; c < classes; ++c) {
      if (!std::isnan(out.class_variance_ratio[c])) {
        class_beyond[c] +=
            Ratio(null.class_misfit2[c], null.class_sd2[c], n) >= out.class_variance_ratio[c] ? 1
                                                                                              : 0;
      }
    }
  }
  out.p_value = (1.0 + pooled_beyond) / (1.0 + draws);
  for (std::size_t c = 0; c < classes; ++c) {
    if (!std::isnan(out.class_variance_ratio[c])) {
      out.class_p_value[c] = (1.0 + class_beyond[c]) / (1.0 + draws);
    }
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
