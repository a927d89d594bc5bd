#pragma once

// Nonlinear least squares by Levenberg-Marquardt, with a Jacobian by central finite
// differences and the parameters' covariance from the residual variance; the engine of the
// segregation fit (segregation_fit.h, docs/segregation.md "Fitting the model").
//
// Minimises S(u) = sum_i r_i(u)^2 over u in R^p. Each iteration solves
//     (J^T J + mu diag(J^T J)) delta = -J^T r
// (Marquardt's scaling: invariant to the parameters' units), scales delta down to at most
// `max_step` in every component, accepts the step if S falls
// (then mu /= 3) and otherwise raises mu (x 4) and retries. At the minimum, with n
// residuals and the residual variance s^2 = S / (n - p), the covariance of u is
//     C = s^2 (J^T J)^-1
// (the Gauss-Newton approximation of the inverse Hessian: exact for a model linear near
// the optimum with independent residuals of equal variance), and the two-sided 95 %
// interval of u_j is u_j -+ t(0.975, n - p) sqrt(C_jj).

#include <functional>
#include <string>
#include <vector>

namespace sampleline::plant {

struct LeastSquaresOptions {
  int max_iterations = 50;
  /// Stop when an accepted step lowers S by less than this fraction of S.
  double relative_cost_tolerance = 1e-10;
  /// Stop when every |delta_j| < this * (1 + |u_j|).
  double step_tolerance = 1e-8;
  /// Central-difference step for u_j: this * (1 + |u_j|). The residuals of an ODE model
  /// carry the integrator's error (~ its tolerance): the step must keep that error, divided
  /// by the step, small against the derivative.
  double difference_step = 1e-3;
  double initial_damping = 1e-3;
  /// Largest |delta_j| of one step (the step is scaled down to it): keeps a step taken
  /// where the model is nearly flat in one direction from leaving the region where the
  /// model is defined (for ln parameters, 1 is a factor e per step).
  double max_step = 1.0;
};

struct LeastSquaresResult {
  std::vector<double> u;           // the minimiser
  std::vector<double> residuals;   // r(u)
  double cost = 0.0;               // S(u)
  double residual_variance = 0.0;  // S / (n - p)
  /// Covariance of u (p x p, row-major) and the 95 % half-widths t(0.975, n - p) sqrt(C_jj).
  std::vector<double> covariance;
  std::vector<double> half_width_95;
  int iterations = 0;
  int evaluations = 0;  // calls of the residual function, including the Jacobians'
  bool converged = false;
  std::string stop_reason;
};

using ResidualFunction = std::function<std::vector<double>(const std::vector<double>&)>;

/// @throws std::invalid_argument if there are no more residuals than parameters, if the
/// residual count changes between calls, or a residual is not finite at the start;
/// std::runtime_error if J is singular at the minimum (a parameter the data do not
/// determine).
LeastSquaresResult LevenbergMarquardt(const ResidualFunction& residuals,
                                      const std::vector<double>& start,
                                      const LeastSquaresOptions& options = {});

}  // namespace sampleline::plant
