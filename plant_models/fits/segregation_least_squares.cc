#include "plant_models/fits/segregation_least_squares.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "plant_models/statistics.h"

namespace sampleline::plant {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> ToStd(const VectorXd& v) { return {v.data(), v.data() + v.size()}; }

bool AllFinite(const VectorXd& v) { return v.allFinite(); }

struct Evaluator {
  const ResidualFunction& f;
  Eigen::Index n = -1;
  int calls = 0;

  VectorXd operator()(const VectorXd& u) {
    const std::vector<double> r = f(ToStd(u));
    ++calls;
    if (n < 0) n = static_cast<Eigen::Index>(r.size());
    if (static_cast<Eigen::Index>(r.size()) != n) {
      throw std::invalid_argument("least squares: the residual count changed between calls (" +
                                  std::to_string(n) + " then " + std::to_string(r.size()) + ")");
    }
    return ToVector(r);
  }

  MatrixXd Jacobian(const VectorXd& u, double step) {
    MatrixXd j(n, u.size());
    for (Eigen::Index k = 0; k < u.size(); ++k) {
      const double h = step * (1.0 + std::fabs(u[k]));
      VectorXd up = u, down = u;
      up[k] += h;
      down[k] -= h;
      j.col(k) = ((*this)(up) - (*this)(down)) / (2.0 * h);
    }
    return j;
  }
};

}  // namespace

// One Levenberg-Marquardt loop and the covariance at its minimum: the textbook algorithm
// reads better whole than split across its damping, step and acceptance (a listed
// exception to the size rule, docs/architecture.md).
// NOLINTNEXTLINE(readability-function-size)
LeastSquaresResult LevenbergMarquardt(const ResidualFunction& residuals,
                                      const std::vector<double>& start,
                                      const LeastSquaresOptions& options) {
  if (start.empty()) throw std::invalid_argument("least squares: no parameters");
  Evaluator eval{residuals};
  VectorXd u = ToVector(start);
  VectorXd r = eval(u);
  const Eigen::Index n = r.size(), p = u.size();
  if (n <= p) {
    throw std::invalid_argument("least squares: " + std::to_string(n) + " residuals for " +
                                std::to_string(p) + " parameters (need more residuals)");
  }
  if (!AllFinite(r))
    throw std::invalid_argument("least squares: a residual is not finite at the start");
  double cost = r.squaredNorm();
  double mu = options.initial_damping;
  LeastSquaresResult out;
  MatrixXd j = eval.Jacobian(u, options.difference_step);
  for (out.iterations = 0; out.iterations < options.max_iterations;) {
    const MatrixXd jtj = j.transpose() * j;
    const VectorXd gradient = j.transpose() * r;
    bool accepted = false;
    bool small_step = false;
    double new_cost = cost;
    VectorXd delta;
    for (int tries = 0; tries < 30 && !accepted; ++tries) {
      MatrixXd a = jtj;
      for (Eigen::Index k = 0; k < p; ++k) a(k, k) += mu * std::max(jtj(k, k), 1e-300);
      delta = a.ldlt().solve(-gradient);
      double largest = 0.0;
      for (Eigen::Index k = 0; k < p; ++k) largest = std::max(largest, std::fabs(delta[k]));
      if (largest > options.max_step) delta *= options.max_step / largest;
      small_step = true;
      for (Eigen::Index k = 0; k < p; ++k)
        small_step =
            small_step && std::fabs(delta[k]) < options.step_tolerance * (1.0 + std::fabs(u[k]));
      if (small_step) break;
      const VectorXd trial_u = u + delta;
      const VectorXd trial_r = eval(trial_u);
      new_cost = AllFinite(trial_r) ? trial_r.squaredNorm() : HUGE_VAL;
      if (new_cost < cost) {
        accepted = true;
        u = trial_u;
        r = trial_r;
        mu = std::max(mu / 3.0, 1e-12);
      } else {
        mu *= 4.0;
      }
    }
    ++out.iterations;
    if (small_step) {
      out.converged = true;
      out.stop_reason = "step below the step tolerance";
      break;
    }
    if (!accepted) {
      // No damping found a lower cost: at the minimum to the residuals' resolution.
      out.converged = true;
      out.stop_reason = "no step lowers the cost (minimum to the residuals' resolution)";
      break;
    }
    const double drop = cost - new_cost;
    cost = new_cost;
    j = eval.Jacobian(u, options.difference_step);
    if (drop < options.relative_cost_tolerance * cost) {
      out.converged = true;
      out.stop_reason = "cost change below the relative tolerance";
      break;
    }
  }
  if (!out.converged) out.stop_reason = "iteration limit";

  // Covariance from the SVD of J (J = U S V^T, so (J^T J)^-1 = V S^-2 V^T): better
  // conditioned than inverting J^T J, whose condition number is J's squared.
  const Eigen::JacobiSVD<MatrixXd> svd(j, Eigen::ComputeThinV);
  const VectorXd& sv = svd.singularValues();  // descending, p of them
  const std::vector<double> values = ToStd(sv);
  const double condition = values.back() / values.front();
  if (!(condition > 1e-10)) {
    throw std::runtime_error(
        "least squares: the Jacobian is singular at the minimum (smallest / largest singular "
        "value " +
        std::to_string(condition) + "): a parameter the data do not determine");
  }
  const double dof = static_cast<double>(n - p);
  out.cost = cost;
  out.residual_variance = cost / dof;
  const MatrixXd& v = svd.matrixV();
  const MatrixXd cov =
      out.residual_variance * v * sv.cwiseInverse().cwiseAbs2().asDiagonal() * v.transpose();
  const double t = StudentTQuantile(0.975, dof);
  out.u = ToStd(u);
  out.residuals = ToStd(r);
  out.covariance.assign(cov.data(), cov.data() + cov.size());  // symmetric: order immaterial
  for (Eigen::Index k = 0; k < p; ++k) out.half_width_95.push_back(t * std::sqrt(cov(k, k)));
  out.evaluations = eval.calls;
  return out;
}

}  // namespace sampleline::plant
