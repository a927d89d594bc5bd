#pragma once

// Measuring the pile's overdispersion factor (pile_realisation.h) from replicate runs:
// the particle stage's runs of the belt transfer (or plant data) give each seed's
// per-bin class masses; their seed-to-seed spread over the multinomial's is the factor.

#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

/// The overdispersion factor measured from replicate runs, with its interval.
struct OverdispersionEstimate {
  double factor = 0.0;  // Pearson X^2 / degrees of freedom
  double lower = 0.0;   // the interval at `confidence`
  double upper = 0.0;
  double confidence = 0.95;
  double chi_square = 0.0;
  long degrees_of_freedom = 0;
  int seeds = 0;
  int bins = 0;
  int classes_used = 0;   // classes with particles in at least two bins
  long sparse_cells = 0;  // (seed, bin, class) cells expecting fewer than 5 particles
};

/// phi from per-seed, per-bin class masses: mass_kg[s][b][j] is class j's mass in bin b
/// (a column, or a time bin of the discharge) of seed s's run of the same configuration.
/// Counts n = mass / m_j; for each class the seeds x bins table is tested for homogeneity
/// (Pearson, expected counts N_s p_b with the pooled p_b): under the model above
/// E[X^2] = phi (S - 1)(B_j - 1), so phi = sum X^2 / sum df, and the interval is
/// [X^2 / q_hi, X^2 / q_lo] with q the chi-square quantiles of sum df (X^2 / phi ~ chi^2).
/// The interval assumes >= 5 expected particles per cell; merge bins where it is not
/// (`sparse_cells` counts them; merging keeps phi, see above).
/// @throws std::invalid_argument with fewer than 2 seeds, ragged data, negative masses,
///         a non-positive particle mass, a confidence outside (0, 1), or no class with
///         particles in two bins.
OverdispersionEstimate EstimateOverdispersion(const std::vector<std::vector<PerClass>>& mass_kg,
                                              const std::vector<double>& particle_mass_kg,
                                              double confidence = 0.95);

}  // namespace sampleline::plant
