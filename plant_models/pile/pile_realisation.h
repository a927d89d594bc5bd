#pragma once

// One replicate's pile as whole particles (issue 14 item 4).
//
// The segregation model (segregation.h) gives the pile's MEAN field: the expected mass of
// each class in each cell. A real pile is a finite number of particles, so each cycle's
// pile is one realisation around that mean, and a replicate's increments differ from
// another's by it. For class j with total mass M_j and particle mass m_j the pile holds
// N_j = floor(M_j / m_j) whole particles; they are spread over the cells with the mean
// field's probabilities p_c = m_cj / M_j, and the sub-particle remainder
// R_j = M_j - N_j m_j goes to the cells deterministically in the same proportions, so each
// class's mass is the model's exactly (the last rounding put into the class's largest
// cell).
//
// The spread is set by the overdispersion factor phi: the variance of a cell's particle
// count over the multinomial's, Var(n_c) = phi N p_c (1 - p_c).
//   phi = 1: independent particles, n ~ Multinomial(N, p) (pure discreteness).
//   phi > 1: clustered particles, Dirichlet-multinomial: weights w ~ Dirichlet(alpha p)
//            with alpha = (N - phi) / (phi - 1), then n ~ Multinomial(N, w); phi >= N puts
//            the whole class in one cell (drawn with p), the largest variance there is.
//   0 < phi < 1: more even than independent (packing excludes): round(phi N) particles are
//            drawn multinomially and the rest of the mass is laid as the mean field.
//   phi = 0: no draw: the mean field itself.
// Both forms aggregate: a group of cells (a column, a time bin at the pulley) has the same
// phi as a cell (the Dirichlet's aggregation property), so phi measured on discharge bins
// applies to the cells. EstimateOverdispersion (tests/plant_models/pile_overdispersion.h)
// measures it from particle runs.

#include <vector>

#include "kernel/random.h"
#include "plant_models/config.h"

namespace sampleline::plant {

/// A pile's field: cells[i][k][j] is the mass (kg) of class j in column i (front first),
/// layer k (0 on the belt).
using PileCells = std::vector<std::vector<PerClass>>;

/// A realisation of `mean` (see above), drawn from `rng`.
/// @throws std::invalid_argument on a negative or non-finite phi, a ragged field, a
///         negative cell mass or a non-positive particle mass.
PileCells RealisePile(const PileCells& mean, const std::vector<double>& particle_mass_kg,
                      double overdispersion, kernel::RandomEngine& rng);

}  // namespace sampleline::plant
