// kanegen runtime: the SUNDIALS objects of one CVODE integration (context, state vector, dense
// matrix and linear solver, integrator memory), created and checked together and freed together.
#pragma once

#include <string>
#include <vector>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace kanegen {

// throws std::runtime_error "CVODE: <what> failed (flag f)" when flag < 0
void cvode_check(int flag, const char* what);

class CvodeSession {
 public:
  // a zeroed state of size n; fill y() before start()
  explicit CvodeSession(int n);
  ~CvodeSession();
  CvodeSession(const CvodeSession&) = delete;
  CvodeSession& operator=(const CvodeSession&) = delete;

  double* y() { return N_VGetArrayPointer(y_); }
  N_Vector vector() { return y_; }
  // CVODE's memory, for CVodeGet*/CVodeSet* calls. CVODE's user data is the session itself: register
  // callbacks through start() and root_init(), never directly on mem()
  void* mem() { return mem_; }
  // CVODE's last error message (CVODE's own printing to stderr is switched off)
  const std::string& last_error() const { return last_error_; }

  // CVODE with `lmm` (CV_BDF or CV_ADAMS), right-hand side f(t, y, ydot, user) from (t0, y()),
  // scalar tolerances, a dense direct linear solver (difference-quotient Jacobian unless
  // set_jacobian gives one). second_order_nq
  // > 0: y = [q (nq); u (>= nq) ...] with q' = u, and the Newton systems are solved through their
  // Schur complement of size n - nq (checked at every factorisation; the full matrix otherwise)
  // (the Jacobian then by the session's own difference quotients, CVODE's increments)
  void start(int lmm, CVRhsFn f, void* user, double t0, double rtol, double atol, long max_steps, double max_step,
             int second_order_nq = 0);
  // root functions g(t, y, gout, user) (nroots of them), after start()
  void root_init(int nroots, CVRootFn g);
  // states (indices into y) that no right-hand side component depends on: their Jacobian columns
  // are zero without evaluation (second-order solver only)
  void set_inert_states(const std::vector<int>& states);
  // right-hand side evaluations for difference-quotient Jacobians made by the session (CVODE's own
  // counters do not see them)
  long jacobian_rhs_evaluations() const { return jacobian_rhs_evaluations_; }
  // the Jacobian J = df/dy (n x n, column-major) at (t, y), computed by the caller instead of by
  // difference quotients: j(t, y, J, user) returns 0, or non-zero as a recoverable failure. After
  // start(); null goes back to difference quotients
  using JacobianFn = int (*)(double t, const double* y, double* J, void* user);
  void set_jacobian(JacobianFn j);

 private:
  int n_;
  SUNContext sun_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  void* mem_ = nullptr;
  std::string last_error_;
  CVRhsFn f_ = nullptr;
  CVRootFn g_ = nullptr;
  JacobianFn jac_ = nullptr;
  void* user_ = nullptr;
  bool second_order_ = false;
  long jacobian_rhs_evaluations_ = 0;
  static int rhs_thunk(sunrealtype t, N_Vector y, N_Vector ydot, void* data);
  static int root_thunk(sunrealtype t, N_Vector y, sunrealtype* g, void* data);
  static int jac_thunk(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector tmp1,
                       N_Vector tmp2, N_Vector tmp3);
  static int linsys_thunk(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix A, sunbooleantype jok,
                          sunbooleantype* jcur, sunrealtype gamma, void* data, N_Vector tmp1, N_Vector tmp2,
                          N_Vector tmp3);
};

}  // namespace kanegen
