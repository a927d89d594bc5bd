#pragma once

// A small self-contained SVG chart (points, lines, horizontal reference bands) for the
// calibration report: a file anyone can open in a browser, no plotting stack needed.

#include <string>
#include <vector>

namespace sampleline::dem {

struct PlotSeries {
  std::string label;
  std::string colour = "#1f77b4";
  std::vector<double> x;
  std::vector<double> y;
  bool lines = false;  // join the points in order
};

struct PlotBand {
  std::string label;
  double y = 0.0;           // centre (a dashed line)
  double half_width = 0.0;  // shaded +- this (0: the line only)
};

struct PlotPanel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotBand> bands;
};

/// Panels side by side, each 360 x 280 px, as one SVG document.
std::string SvgPanels(const std::vector<PlotPanel>& panels);

}  // namespace sampleline::dem
