#include "twin/analysis/landing_kernel_report.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace sampleline::twin {
namespace {

std::string Mm(double m, int digits = 4) {
  std::ostringstream s;
  s << std::setprecision(digits) << m * 1e3;
  return s.str();
}

std::string Plain(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string Law(const plant::LandingLaw& law) {
  return "chi^2 " + Plain(law.chi2) + " on " + std::to_string(law.dof) + " dof";
}

}  // namespace

std::string LandingKernelReport(
    const std::vector<std::pair<std::string, plant::LandingKernelFit>>& kernels,
    const plant::SegregationConfig& config) {
  std::ostringstream md;
  md << "\n## The transfer's landing kernel\n\n";
  if (kernels.empty()) {
    md << "From the first scenario (no --landings): "
       << (config.landing_laplace
               ? "asymmetric Laplace (asymmetry " + Plain(config.landing_asymmetry) + ")"
               : "normal")
       << ", shift " << Mm(config.landing_shift_m) << " mm + "
       << Mm(config.landing_shift_per_ln_d_m) << " mm ln(d / d_ref), spread "
       << Mm(config.landing_spread_m) << " mm (d / d_ref)^" << Plain(config.landing_spread_exponent)
       << ".\n";
    return md.str();
  }
  const plant::LandingKernelFit& all = kernels.front().second;
  md << "Displacement along belt 2 from the rigid stream's place, grains that stayed in the pile ("
     << kernels.front().first << "; + towards the head):\n\n"
     << "| class | grains | runs | mean (mm) | se | sd (mm) | se | kurtosis |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < all.classes.size(); ++c) {
    const plant::LandingClassStats& s = all.classes[c];
    md << "| " << c << " | " << s.grains << " | " << s.runs << " | " << Mm(s.mean_m) << " | "
       << Mm(s.mean_se_m, 3) << " | " << Mm(s.sd_m) << " | " << Mm(s.sd_se_m, 3) << " | "
       << Plain(s.kurtosis) << " |\n";
  }
  const plant::LandingLaw& sh = all.shift;
  const plant::LandingLaw& sp = all.spread;
  md << "\nLaws (95 % intervals; x = ln(d / d_ref)):\n\n"
     << "- mean = " << Mm(sh.a) << " mm (" << Mm(sh.a_lo) << " .. " << Mm(sh.a_hi) << ")"
     << (sh.slope_fitted ? " + " + Mm(sh.b) + " mm (" + Mm(sh.b_lo) + " .. " + Mm(sh.b_hi) + ") x"
                         : "")
     << "; " << Law(sh) << "\n"
     << "- sd = " << Mm(std::exp(sp.a)) << " mm (" << Mm(std::exp(sp.a_lo)) << " .. "
     << Mm(std::exp(sp.a_hi)) << ")"
     << (sp.slope_fitted
             ? " (d / d_ref)^" + Plain(sp.b) + " (" + Plain(sp.b_lo) + " .. " + Plain(sp.b_hi) + ")"
             : "")
     << "; " << Law(sp) << "\n"
     << "- family: log-likelihood of the grains " << Plain(all.normal_log_likelihood, 6)
     << " normal, " << Plain(all.symmetric_laplace_log_likelihood, 6) << " symmetric Laplace, "
     << Plain(all.laplace_log_likelihood, 6) << " asymmetric Laplace at the asymmetry (tail "
     << "scale behind / ahead) " << Plain(all.kernel.asymmetry) << " (" << Plain(all.asymmetry_lo)
     << " .. " << Plain(all.asymmetry_hi) << "): "
     << (all.kernel.family == plant::LandingFamily::kLaplace ? "asymmetric Laplace" : "normal")
     << "\n\n"
     << "| landings | grains | shift (mm) | per ln d (mm) | spread (mm) | exponent | asymmetry |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const auto& [name, fit] : kernels) {
    int grains = 0;
    for (const plant::LandingClassStats& s : fit.classes) grains += s.grains;
    md << "| " << name << " | " << grains << " | " << Mm(fit.kernel.shift_m) << " | "
       << Mm(fit.kernel.shift_per_ln_d_m) << " | " << Mm(fit.kernel.spread_m) << " | "
       << Plain(fit.kernel.spread_exponent) << " | " << Plain(fit.kernel.asymmetry) << " |\n";
  }
  md << "\nThe fit below runs with the first row's kernel.\n";
  return md.str();
}

}  // namespace sampleline::twin
