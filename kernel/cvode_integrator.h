#pragma once

#include <exception>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/continuous.h"

// SUNDIALS types are kept out of this header; only opaque handles appear.
struct _generic_N_Vector;
struct _generic_SUNMatrix;
struct _generic_SUNLinearSolver;
struct _generic_SUNNonlinearSolver;
struct _SUNContext;

namespace sampleline::kernel {

/// Thrown when CVODE reports a failure, with the CVODE function and its return code.
class IntegrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Result of one Advance call.
struct AdvanceResult {
  double t_s = 0.0;             // where the state now is
  bool root_found = false;      // stopped early at a witness crossing
  std::vector<int> roots;       // with root_found: indices of the witnesses that crossed
  std::vector<int> root_signs;  // +1 rising, -1 falling, per entry of `roots`
};

/// Owns one CVODE integration of a ContinuousSystem (RAII over every SUNDIALS handle).
///
/// Storage follows AMICI: the state is a std::vector that owns the data and the N_Vector
/// is a view on it; the SUNContext is declared first so that it is destroyed last; every
/// SUNDIALS return code is checked. C callbacks never let an exception cross into CVODE
/// (Cantera's boundary): they record it, return a failure code, and Advance rethrows.
class CvodeIntegrator {
 public:
  /// @pre `system` outlives the integrator. @throws IntegrationError.
  CvodeIntegrator(const ContinuousSystem& system, double t0_s, std::span<const double> x0);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  const ContinuousSystem& system() const { return system_; }
  double time_s() const { return t_s_; }
  std::span<const double> state() const { return x_; }

  /// Integrates towards `t_stop_s` without stepping past it (CVodeSetStopTime); stops
  /// early at the first witness crossing in its allowed direction.
  /// @pre t_stop_s >= time_s(). @throws IntegrationError, or what the system threw.
  AdvanceResult Advance(double t_stop_s);

  /// Replaces the state after a discrete jump and restarts CVODE from it (CVodeReInit).
  void Reset(double t_s, std::span<const double> x);

  long steps_taken() const { return total_steps_; }

 private:
  struct ContextDeleter {
    void operator()(_SUNContext* c) const;
  };
  struct VectorDeleter {
    void operator()(_generic_N_Vector* v) const;
  };
  struct MatrixDeleter {
    void operator()(_generic_SUNMatrix* m) const;
  };
  struct SolverDeleter {
    void operator()(_generic_SUNLinearSolver* s) const;
  };
  struct NonlinearSolverDeleter {
    void operator()(_generic_SUNNonlinearSolver* s) const;
  };
  struct CvodeDeleter {
    void operator()(void* mem) const;
  };

  static int RightHandSide(double t, _generic_N_Vector* y, _generic_N_Vector* ydot,
                           void* user_data);
  static void ErrorHandler(int error_code, const char* module, const char* function, char* message,
                           void* user_data);
  static int RootFunction(double t, _generic_N_Vector* y, double* g, void* user_data);
  void Check(int flag, const char* function) const;
  void RethrowCallbackError();

  // Declaration order is destruction order reversed: the context must die last.
  std::unique_ptr<_SUNContext, ContextDeleter> context_;
  const ContinuousSystem& system_;
  std::vector<double> x_;
  std::unique_ptr<_generic_N_Vector, VectorDeleter> x_view_;
  std::unique_ptr<_generic_SUNMatrix, MatrixDeleter> matrix_;
  std::unique_ptr<_generic_SUNLinearSolver, SolverDeleter> linear_solver_;
  std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter> nonlinear_solver_;
  std::unique_ptr<void, CvodeDeleter> cvode_;
  int witness_count_ = 0;
  std::vector<int> root_info_;
  double t_s_ = 0.0;
  long total_steps_ = 0;
  long steps_before_reinit_ = 0;  // CVodeGetNumSteps restarts at 0 after CVodeReInit
  std::exception_ptr callback_error_;
  std::string last_message_;  // CVODE's latest error text
};

}  // namespace sampleline::kernel
