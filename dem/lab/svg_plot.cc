#include "dem/lab/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace sampleline::dem {
namespace {

constexpr double kW = 360.0;
constexpr double kH = 280.0;
constexpr double kLeft = 56.0;
constexpr double kRight = 12.0;
constexpr double kTop = 28.0;
constexpr double kBottom = 44.0;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

void Range(double* lo, double* hi) {
  if (!(*hi > *lo)) {
    const double pad = std::max(1e-9, std::fabs(*lo) * 0.1 + 1e-3);
    *lo -= pad;
    *hi += pad;
  }
  const double pad = 0.08 * (*hi - *lo);
  *lo -= pad;
  *hi += pad;
}

void Panel(std::ostringstream& o, const PlotPanel& p, double x0) {
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const auto& s : p.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xlo = std::min(xlo, s.x[i]);
      xhi = std::max(xhi, s.x[i]);
      ylo = std::min(ylo, s.y[i]);
      yhi = std::max(yhi, s.y[i]);
    }
  }
  for (const auto& b : p.bands) {
    ylo = std::min(ylo, b.y - b.half_width);
    yhi = std::max(yhi, b.y + b.half_width);
  }
  if (!std::isfinite(xlo)) xlo = 0, xhi = 1;
  if (!std::isfinite(ylo)) ylo = 0, yhi = 1;
  Range(&xlo, &xhi);
  Range(&ylo, &yhi);
  const double pw = kW - kLeft - kRight;
  const double ph = kH - kTop - kBottom;
  const auto px = [&](double x) { return x0 + kLeft + (x - xlo) / (xhi - xlo) * pw; };
  const auto py = [&](double y) { return kTop + (yhi - y) / (yhi - ylo) * ph; };
  o << "<text x='" << Num(x0 + kW / 2) << "' y='16' text-anchor='middle' font-size='13'>"
    << Escape(p.title) << "</text>\n";
  o << "<rect x='" << Num(x0 + kLeft) << "' y='" << kTop << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='#444'/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double xv = xlo + (xhi - xlo) * i / 4.0;
    const double yv = ylo + (yhi - ylo) * i / 4.0;
    o << "<text x='" << Num(px(xv)) << "' y='" << Num(kTop + ph + 14)
      << "' text-anchor='middle' font-size='10'>" << Num(xv) << "</text>\n";
    o << "<text x='" << Num(x0 + kLeft - 4) << "' y='" << Num(py(yv) + 3)
      << "' text-anchor='end' font-size='10'>" << Num(yv) << "</text>\n";
  }
  o << "<text x='" << Num(x0 + kLeft + pw / 2) << "' y='" << Num(kH - 8)
    << "' text-anchor='middle' font-size='11'>" << Escape(p.x_label) << "</text>\n";
  o << "<text transform='translate(" << Num(x0 + 14) << "," << Num(kTop + ph / 2)
    << ") rotate(-90)' text-anchor='middle' font-size='11'>" << Escape(p.y_label) << "</text>\n";
  for (const auto& b : p.bands) {
    if (b.half_width > 0.0) {
      o << "<rect x='" << Num(x0 + kLeft) << "' y='" << Num(py(b.y + b.half_width)) << "' width='"
        << pw << "' height='" << Num(py(b.y - b.half_width) - py(b.y + b.half_width))
        << "' fill='#2ca02c' fill-opacity='0.12'/>\n";
    }
    o << "<line x1='" << Num(x0 + kLeft) << "' x2='" << Num(x0 + kLeft + pw) << "' y1='"
      << Num(py(b.y)) << "' y2='" << Num(py(b.y))
      << "' stroke='#2ca02c' stroke-dasharray='5,3'/>\n";
    o << "<text x='" << Num(x0 + kLeft + pw - 2) << "' y='" << Num(py(b.y) - 3)
      << "' text-anchor='end' font-size='10' fill='#2ca02c'>" << Escape(b.label) << "</text>\n";
  }
  double legend_y = kTop + 12;
  for (const auto& s : p.series) {
    if (s.lines && s.x.size() > 1) {
      o << "<polyline fill='none' stroke='" << s.colour << "' points='";
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        o << Num(px(s.x[i])) << "," << Num(py(s.y[i])) << " ";
      }
      o << "'/>\n";
    }
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      o << "<circle cx='" << Num(px(s.x[i])) << "' cy='" << Num(py(s.y[i])) << "' r='3' fill='"
        << s.colour << "'/>\n";
    }
    if (!s.label.empty()) {
      o << "<text x='" << Num(x0 + kLeft + 6) << "' y='" << Num(legend_y)
        << "' font-size='10' fill='" << s.colour << "'>" << Escape(s.label) << "</text>\n";
      legend_y += 12;
    }
  }
}

}  // namespace

std::string SvgPanels(const std::vector<PlotPanel>& panels) {
  std::ostringstream o;
  const double width = kW * static_cast<double>(std::max<std::size_t>(1, panels.size()));
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << kH
    << "' viewBox='0 0 " << width << " " << kH << "' font-family='sans-serif'>\n";
  o << "<rect width='100%' height='100%' fill='white'/>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) Panel(o, panels[i], kW * static_cast<double>(i));
  o << "</svg>\n";
  return o.str();
}

}  // namespace sampleline::dem
