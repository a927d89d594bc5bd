#pragma once

// Calibrating the geometric pass model's edge rebound against particle passes (issue 12:
// "the geometric model uses the same opening definition and the same geometry";
// docs/plant_model.md, "Edge rebound"; `sampleline calibrate edge-rebound`).
//
// The geometric model's `edge_rebound_fraction` f (geometric_pass.h) says what share of the
// particles whose centre falls within d/2 of a knife edge bounce away from the opening.
// The particle stage resolves those impacts, so f is measured on it: the same passes (the
// plant's vezin at several apertures, the same stream) in both models, and f chosen by
// weighted least squares on the per-class extraction:
//
//     chi2(f) = sum over apertures a and classes j of
//               ( E_particles(a, j) - E_geometric(a, j; f) )^2 / se(a, j)^2
//
// E_particles is pooled over the draws (sample and fed mass summed per class, then the
// extraction formula of extraction.h), its standard error by the jackknife over draws (a
// ratio of sums has no closed-form variance; the jackknife's delete-one estimate is
// consistent for it). The geometric model has no draws: its stream is the mean. The
// interval is the profile's chi2 <= min + 3.84 (one parameter, 95 %); the fit's p-value
// is chi2's upper tail at (cells - 1) degrees of freedom and says whether one f describes
// every aperture and class at once. Classes within one aperture share the sample mass, so
// their errors are correlated; the fit treats them as independent (stated in the report).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

/// One class's pooled extraction over draws (percent) with its jackknife standard error.
struct PooledEstimate {
  double value_pct = 0.0;
  double se_pct = 0.0;
  int draws = 0;  // draws that fed the class
};

/// Per class: the extraction of the summed sample over the summed fed mass of `draws`
/// draws, and its jackknife standard error (nullopt where no draw fed the class, the
/// summed sample is empty, or fewer than 2 draws remain).
/// @throws std::invalid_argument when the draws' vectors differ in size.
std::vector<std::optional<PooledEstimate>> PooledExtraction(const std::vector<PerClass>& fed_kg,
                                                            const std::vector<PerClass>& sample_kg);

/// The particle runs at one aperture: per draw, per class.
struct ApertureRuns {
  double aperture_m = 0.0;
  std::vector<PerClass> fed_kg;
  std::vector<PerClass> sample_kg;
};

/// Per class, percent (nullopt: no extraction), the geometric model's at aperture index i
/// with edge rebound fraction f.
using GeometricExtraction =
    std::function<std::vector<std::optional<double>>(std::size_t aperture, double f)>;

struct EdgeReboundCell {
  double aperture_m = 0.0;
  std::size_t cls = 0;
  double particles_pct = 0.0, se_pct = 0.0;
  double geometric_at_zero_pct = 0.0, geometric_at_fit_pct = 0.0;
  bool measured = false;  // the particle runs give the class an extraction here
  bool used = false;      // in chi2
  std::string excluded;   // why not, when !used
};

struct EdgeReboundFit {
  double f = 0.0;
  double low = 0.0, high = 0.0;  // the 95 % profile interval, clipped to [0, 1]
  bool low_at_bound = false, high_at_bound = false;
  double chi2 = 0.0;
  int dof = 0;
  double p_value = 0.0;  // of chi2 at dof: does one f describe every cell?
  std::vector<double> profile_f, profile_chi2;
  std::vector<EdgeReboundCell> cells;
};

/// Fits f in [0, 1] (a grid of `grid` steps, refined by golden section around its best
/// point; the interval's ends by bisection).
/// @throws std::invalid_argument with fewer than 2 usable cells or grid < 10.
EdgeReboundFit FitEdgeRebound(const std::vector<ApertureRuns>& runs,
                              const GeometricExtraction& geometric, int grid = 200);

/// Batch means: f fitted on each of `blocks` consecutive blocks of the draws alone. Their
/// spread is an error of f that needs no assumption about correlations between cells (the
/// classes of one aperture share its sample) or between draws (one cutter carries its
/// remainder from draw to draw), which the profile interval above ignores.
struct EdgeReboundBlocks {
  std::vector<double> f;  // per block
  double mean = 0.0;
  double se = 0.0;               // sd(f) / sqrt(blocks)
  double low = 0.0, high = 0.0;  // mean -+ t(0.975, blocks - 1) se, clipped to [0, 1]
};

/// @throws std::invalid_argument with fewer than 2 blocks or fewer than 2 draws per block.
EdgeReboundBlocks FitEdgeReboundBlocks(const std::vector<ApertureRuns>& runs,
                                       const GeometricExtraction& geometric, int blocks);

}  // namespace sampleline::plant
