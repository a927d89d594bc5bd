#include "kernel/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "kernel/serial_vector_ops.h"

namespace sampleline::kernel {

void CvodeIntegrator::ContextDeleter::operator()(_SUNContext* c) const {
  SUNContext ctx = c;
  SUNContext_Free(&ctx);
}
void CvodeIntegrator::VectorDeleter::operator()(_generic_N_Vector* v) const { N_VDestroy(v); }
void CvodeIntegrator::MatrixDeleter::operator()(_generic_SUNMatrix* m) const { SUNMatDestroy(m); }
void CvodeIntegrator::SolverDeleter::operator()(_generic_SUNLinearSolver* s) const {
  SUNLinSolFree(s);
}
void CvodeIntegrator::NonlinearSolverDeleter::operator()(_generic_SUNNonlinearSolver* s) const {
  SUNNonlinSolFree(s);
}
void CvodeIntegrator::CvodeDeleter::operator()(void* mem) const { CVodeFree(&mem); }

void CvodeIntegrator::Check(int flag, const char* function) const {
  if (flag < 0) {
    const char* name = CVodeGetReturnFlagName(flag);
    std::string message = std::string(function) + " failed for subsystem '" + system_.name() +
                          "' at t = " + std::to_string(t_s_) + " s: " + (name ? name : "?") + " (" +
                          std::to_string(flag) + ")";
    // CVodeGetReturnFlagName returns malloc'ed memory.
    std::free(const_cast<char*>(name));  // NOLINT(cppcoreguidelines-no-malloc)
    throw IntegrationError(message);
  }
}

int CvodeIntegrator::RightHandSide(double t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  const auto n = static_cast<std::size_t>(N_VGetLength(y));
  try {
    self->system_.Derivatives(t, std::span<const double>(N_VGetArrayPointer(y), n),
                              std::span<double>(N_VGetArrayPointer(ydot), n));
    return 0;
  } catch (...) {
    // No exception may unwind through CVODE's C frames: keep it, tell CVODE to stop.
    self->callback_error_ = std::current_exception();
    return -1;
  }
}

int CvodeIntegrator::RootFunction(double t, N_Vector y, double* g, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  const auto n = static_cast<std::size_t>(N_VGetLength(y));
  try {
    self->system_.Witnesses(t, std::span<const double>(N_VGetArrayPointer(y), n),
                            std::span<double>(g, static_cast<std::size_t>(self->witness_count_)));
    return 0;
  } catch (...) {
    self->callback_error_ = std::current_exception();
    return -1;
  }
}

void CvodeIntegrator::ErrorHandler(int /*error_code*/, const char* /*module*/, const char* function,
                                   char* message, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  self->last_message_ = std::string(function ? function : "") + ": " + (message ? message : "");
}

void CvodeIntegrator::RethrowCallbackError() {
  if (callback_error_) {
    std::exception_ptr e = callback_error_;
    callback_error_ = nullptr;
    std::rethrow_exception(e);
  }
}

CvodeIntegrator::CvodeIntegrator(const ContinuousSystem& system, double t0_s,
                                 std::span<const double> x0)
    : system_(system), x_(x0.begin(), x0.end()), t_s_(t0_s) {
  const int n = system_.state_size();
  if (n <= 0 || static_cast<std::size_t>(n) != x_.size()) {
    throw std::invalid_argument("CvodeIntegrator: subsystem '" + system_.name() + "' has " +
                                std::to_string(n) + " states but " + std::to_string(x_.size()) +
                                " initial values were given");
  }
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw IntegrationError("SUNContext_Create failed");
  context_.reset(ctx);

  // The N_Vector is a view on x_: x_ owns the data, so no copy in or out is needed.
  x_view_.reset(N_VMake_Serial(n, x_.data(), ctx));
  if (!x_view_) throw IntegrationError("N_VMake_Serial failed");
  // Before CVodeInit: CVODE's work vectors are clones and inherit these operations.
  UseCompiledSerialOps(x_view_.get());

  const IntegratorSettings s = system_.settings();
  const int method = s.method == IntegratorSettings::Method::kAdams ? CV_ADAMS : CV_BDF;
  cvode_.reset(CVodeCreate(method, ctx));
  if (!cvode_) throw IntegrationError("CVodeCreate failed");
  void* mem = cvode_.get();
  Check(CVodeInit(mem, &CvodeIntegrator::RightHandSide, t0_s, x_view_.get()), "CVodeInit");
  Check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  // CVODE's own messages go into the exception we throw, not to stderr.
  Check(CVodeSetErrHandlerFn(mem, &CvodeIntegrator::ErrorHandler, this), "CVodeSetErrHandlerFn");
  Check(CVodeSStolerances(mem, s.relative_tolerance, s.absolute_tolerance), "CVodeSStolerances");
  Check(CVodeSetMaxNumSteps(mem, s.max_steps), "CVodeSetMaxNumSteps");
  if (s.max_step_s > 0.0) Check(CVodeSetMaxStep(mem, s.max_step_s), "CVodeSetMaxStep");
  // A witness still exactly zero at a restart is not a new crossing: no warnings for it.
  Check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");

  switch (s.linear_solver) {
    case IntegratorSettings::LinearSolver::kNone:
      nonlinear_solver_.reset(SUNNonlinSol_FixedPoint(x_view_.get(), 0, ctx));
      if (!nonlinear_solver_) throw IntegrationError("SUNNonlinSol_FixedPoint failed");
      Check(CVodeSetNonlinearSolver(mem, nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
      break;
    case IntegratorSettings::LinearSolver::kDense:
      matrix_.reset(SUNDenseMatrix(n, n, ctx));
      if (!matrix_) throw IntegrationError("SUNDenseMatrix failed");
      linear_solver_.reset(SUNLinSol_Dense(x_view_.get(), matrix_.get(), ctx));
      if (!linear_solver_) throw IntegrationError("SUNLinSol_Dense failed");
      Check(CVodeSetLinearSolver(mem, linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
      break;
    case IntegratorSettings::LinearSolver::kBand:
      matrix_.reset(SUNBandMatrix(n, s.band_upper, s.band_lower, ctx));
      if (!matrix_) throw IntegrationError("SUNBandMatrix failed");
      linear_solver_.reset(SUNLinSol_Band(x_view_.get(), matrix_.get(), ctx));
      if (!linear_solver_) throw IntegrationError("SUNLinSol_Band failed");
      Check(CVodeSetLinearSolver(mem, linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
      break;
  }

  const std::vector<Witness> witnesses = system_.witnesses();
  witness_count_ = static_cast<int>(witnesses.size());
  if (witness_count_ > 0) {
    Check(CVodeRootInit(mem, witness_count_, &CvodeIntegrator::RootFunction), "CVodeRootInit");
    std::vector<int> directions;
    directions.reserve(witnesses.size());
    for (const Witness& w : witnesses) directions.push_back(static_cast<int>(w.direction));
    Check(CVodeSetRootDirection(mem, directions.data()), "CVodeSetRootDirection");
    root_info_.assign(witnesses.size(), 0);
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

AdvanceResult CvodeIntegrator::Advance(double t_stop_s) {
  AdvanceResult result;
  if (t_stop_s < t_s_) {
    throw std::invalid_argument("CvodeIntegrator::Advance: stop time " + std::to_string(t_stop_s) +
                                " s is before the state time " + std::to_string(t_s_) + " s");
  }
  if (t_stop_s == t_s_) {
    result.t_s = t_s_;
    return result;
  }
  void* mem = cvode_.get();
  Check(CVodeSetStopTime(mem, t_stop_s), "CVodeSetStopTime");
  double t_reached = t_s_;
  const int flag = CVode(mem, t_stop_s, x_view_.get(), &t_reached, CV_NORMAL);
  RethrowCallbackError();
  Check(flag, "CVode");
  long steps = 0;
  Check(CVodeGetNumSteps(mem, &steps), "CVodeGetNumSteps");
  total_steps_ = steps_before_reinit_ + steps;
  t_s_ = t_reached;
  result.t_s = t_reached;
  if (flag == CV_ROOT_RETURN) {
    Check(CVodeGetRootInfo(mem, root_info_.data()), "CVodeGetRootInfo");
    // CVODE located the root by interpolation inside a step that already went past it:
    // its internal time is beyond t_reached, so a later stop time between the two (an
    // event scheduled just after the crossing) would be rejected as behind. Restart at
    // the located root, so that the integration continues from exactly there.
    steps_before_reinit_ += steps;
    Check(CVodeReInit(mem, t_reached, x_view_.get()), "CVodeReInit");
    result.root_found = true;
    for (int i = 0; i < witness_count_; ++i) {
      if (root_info_[static_cast<std::size_t>(i)] != 0) {
        result.roots.push_back(i);
        result.root_signs.push_back(root_info_[static_cast<std::size_t>(i)]);
      }
    }
  } else {
    // CV_TSTOP_RETURN lands exactly on the stop time; make that bit-exact.
    t_s_ = t_stop_s;
    result.t_s = t_stop_s;
  }
  return result;
}

void CvodeIntegrator::Reset(double t_s, std::span<const double> x) {
  if (x.size() != x_.size()) {
    throw std::invalid_argument("CvodeIntegrator::Reset: wrong state size for '" + system_.name() +
                                "'");
  }
  std::copy(x.begin(), x.end(), x_.begin());
  t_s_ = t_s;
  steps_before_reinit_ = total_steps_;
  Check(CVodeReInit(cvode_.get(), t_s, x_view_.get()), "CVodeReInit");
}

}  // namespace sampleline::kernel
