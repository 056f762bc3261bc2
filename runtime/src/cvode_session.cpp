#include "kanegen/cvode_session.h"

#include "serial_vector_ops.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

namespace kanegen {

void cvode_check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(fmt::format("CVODE: {} failed (flag {})", what, flag));
}

namespace {

// The Newton matrix of y = [q (nq); w (n - nq)] with q' = (the first nq entries of w) is
//   N = I - gamma J = [[I, D 0], [A21, A22]],   D = -gamma diag(dq'/du)
// (the q columns of the q' rows are zero, so the top-left block is exactly I). Then
//   N [x; z] = [a; b]  <=>  S z = b - A21 a,  x = a - [D 0] z,  S = A22 - A21 [D 0],
// one LU of size n - nq instead of n. Where J does not have that form (q' = G(q, u) otherwise),
// the whole N is factorised. The Jacobian J is kept here (CVodeSetLinSysFn), so CVODE neither
// copies nor scales an n x n matrix at each Newton-matrix update; columns of states that no
// right-hand side component reads (CvodeSession::set_inert_states) are zero without evaluation.
struct SecondOrderSolver {
  int n, nq;
  bool structured = false, have_jacobian = false;
  Eigen::MatrixXd J;                // n x n, the last difference-quotient Jacobian
  Eigen::MatrixXd S;                // n - nq (or n when not structured)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd d, rhs, product;  // D's diagonal (nq); scratch (n), (n)
  Eigen::MatrixXd A21;              // (n - nq) x nq
  std::vector<char> inert;          // (n) 1: no right-hand side component reads this state
  SecondOrderSolver(int n_, int nq_)
      : n(n_), nq(nq_), J(n_, n_), S(n_, n_), lu(n_), d(nq_), rhs(n_), product(n_), A21(n_ - nq_, nq_), inert(n_, 0) {}

  // x = N^-1 b through the factorisation, in place and without temporaries: P, then L and U as
  // Eigen's PartialPivLU::solve does them (the same arithmetic)
  template <class Out, class In>
  void lu_solve(Out&& x, const In& b) const {
    x.noalias() = lu.permutationP() * b;
    lu.matrixLU().template triangularView<Eigen::UnitLower>().solveInPlace(x);
    lu.matrixLU().template triangularView<Eigen::Upper>().solveInPlace(x);
  }

  // the structure of J: q rows zero in the q columns and in every w column but their own u
  bool second_order() const {
    if (nq <= 0 || n - nq < nq) return false;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < nq; ++i)
        if (j != nq + i && J(i, j) != 0.0) return false;
    return true;
  }

  // N = I - gamma J in the Schur form (or whole)
  void newton_matrix(double gamma) {
    const int m = n - nq;
    structured = second_order();
    if (structured) {
      for (int i = 0; i < nq; ++i) d[i] = -gamma * J(i, nq + i);
      A21.noalias() = -gamma * J.block(nq, 0, m, nq);
      S.resize(m, m);
      S.noalias() = -gamma * J.block(nq, nq, m, m);
      S.diagonal().array() += 1.0;
      S.leftCols(nq) -= A21 * d.asDiagonal();
    } else {
      S.noalias() = -gamma * J;
      S.diagonal().array() += 1.0;
    }
  }
};

SecondOrderSolver* solver(SUNLinearSolver s) { return static_cast<SecondOrderSolver*>(s->content); }

SUNLinearSolver_Type so_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID so_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int so_initialize(SUNLinearSolver) { return SUNLS_SUCCESS; }

// the factorisation of the Newton matrix the linear-system function prepared (A is not used)
int so_setup(SUNLinearSolver s, SUNMatrix) {
  SecondOrderSolver& c = *solver(s);
  c.lu.compute(c.S);
  // a zero pivot: the recoverable failure CVODE expects from a singular Newton matrix
  const auto& f = c.lu.matrixLU();
  for (int i = 0; i < f.rows(); ++i)
    if (f(i, i) == 0.0) return SUNLS_LUFACT_FAIL;
  return SUNLS_SUCCESS;
}

int so_solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  SecondOrderSolver& c = *solver(s);
  const int n = c.n, nq = c.nq, m = n - nq;
  Eigen::Map<const Eigen::VectorXd> bb(N_VGetArrayPointer(b), n);
  Eigen::Map<Eigen::VectorXd> xx(N_VGetArrayPointer(x), n);
  if (!c.structured) {
    c.rhs = bb;
    c.lu_solve(xx, c.rhs);
    return SUNLS_SUCCESS;
  }
  // z = S^-1 (b_w - A21 a), x_q = a - D z_u
  auto product = c.product.head(m);
  product.noalias() = c.A21 * bb.head(nq);
  c.rhs.head(m) = bb.tail(m) - product;
  c.lu_solve(xx.tail(m), c.rhs.head(m));
  xx.head(nq) = bb.head(nq) - c.d.cwiseProduct(xx.segment(nq, nq));
  return SUNLS_SUCCESS;
}

int so_free(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete solver(s);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

SUNLinearSolver second_order_solver(int n, int nq, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  s->ops->gettype = so_type;
  s->ops->getid = so_id;
  s->ops->initialize = so_initialize;
  s->ops->setup = so_setup;
  s->ops->solve = so_solve;
  s->ops->free = so_free;
  s->content = new (std::nothrow) SecondOrderSolver(n, nq);
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  return s;
}

}  // namespace

// CVODE's user data is the session's thunk; these forward to the caller's functions
int CvodeSession::rhs_thunk(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* self = static_cast<CvodeSession*>(data);
  return self->f_(t, y, ydot, self->user_);
}

int CvodeSession::root_thunk(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
  auto* self = static_cast<CvodeSession*>(data);
  return self->g_(t, y, g, self->user_);
}

// the Newton matrix I - gamma J, J fresh when CVODE asks for it (jok false): the caller's
// (set_jacobian), or by difference quotients as CVODE's own cvLsDenseDQJac (increment
// max(sqrt(uround) |y_j|, min_inc / ewt_j))
int CvodeSession::linsys_thunk(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix, sunbooleantype jok,
                               sunbooleantype* jcur, sunrealtype gamma, void* data, N_Vector tmp1, N_Vector tmp2,
                               N_Vector) {
  auto* self = static_cast<CvodeSession*>(data);
  SecondOrderSolver& c = *solver(self->LS_);
  if (!jok || !c.have_jacobian) {
    // J is rebuilt from here on: a failing right-hand side below leaves no half-old J behind
    c.have_jacobian = false;
    *jcur = SUNTRUE;
    if (self->jac_) {
      const int rc = self->jac_(t, N_VGetArrayPointer(y), c.J.data(), self->user_);
      if (rc != 0) return rc;
      for (int j = 0; j < c.n; ++j)
        if (c.inert[j]) c.J.col(j).setZero();
      c.have_jacobian = true;
      c.newton_matrix(gamma);
      return 0;
    }
    const int n = c.n;
    double* yy = N_VGetArrayPointer(y);
    const double* f0 = N_VGetArrayPointer(fy);
    const double* f1 = N_VGetArrayPointer(tmp1);
    const double* ewt = N_VGetArrayPointer(tmp2);
    if (CVodeGetErrWeights(self->mem_, tmp2) < 0) return -1;
    double h = 0;
    CVodeGetCurrentStep(self->mem_, &h);
    const double uround = std::numeric_limits<double>::epsilon(), srur = std::sqrt(uround);
    const double fnorm = N_VWrmsNorm(fy, tmp2);
    const double min_inc = fnorm != 0.0 ? 1000.0 * std::fabs(h) * uround * n * fnorm : 1.0;
    for (int j = 0; j < n; ++j) {
      if (c.inert[j]) {
        c.J.col(j).setZero();
        continue;
      }
      const double yj = yy[j], inc = std::max(srur * std::fabs(yj), min_inc / ewt[j]);
      yy[j] = yj + inc;
      ++self->jacobian_rhs_evaluations_;
      const int rc = self->f_(t, y, tmp1, self->user_);
      yy[j] = yj;
      if (rc != 0) return rc;
      for (int i = 0; i < n; ++i) c.J(i, j) = (f1[i] - f0[i]) / inc;
    }
    c.have_jacobian = true;
  } else {
    *jcur = SUNFALSE;
  }
  c.newton_matrix(gamma);
  return 0;
}

// the caller's Jacobian into CVODE's dense matrix (the session's plain dense solver)
int CvodeSession::jac_thunk(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector,
                            N_Vector) {
  auto* self = static_cast<CvodeSession*>(data);
  return self->jac_(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J), self->user_);
}

void CvodeSession::set_jacobian(JacobianFn j) {
  if (!mem_) throw std::logic_error("CvodeSession::set_jacobian before start");
  jac_ = j;
  // the second-order solver calls it from its linear-system function; CVODE's dense one from its own
  if (!second_order_) cvode_check(CVodeSetJacFn(mem_, j ? jac_thunk : nullptr), "CVodeSetJacFn");
}

void CvodeSession::set_inert_states(const std::vector<int>& states) {
  if (!LS_ || !second_order_) throw std::logic_error("CvodeSession::set_inert_states: needs start(..., second_order_nq > 0)");
  SecondOrderSolver& c = *solver(LS_);
  for (int j : states) {
    if (j < 0 || j >= n_) throw std::out_of_range("CvodeSession::set_inert_states: state index out of range");
    c.inert[j] = 1;
  }
}

CvodeSession::CvodeSession(int n) : n_(n) {
  cvode_check(SUNContext_Create(nullptr, &sun_), "SUNContext_Create");
  y_ = N_VNew_Serial(n, sun_);
  if (!y_) throw std::runtime_error("CVODE: cannot allocate the state vector");
  // KANEGEN_SUNDIALS_VECTOR_OPS=1 keeps SUNDIALS' own (the bench's baseline)
  const char* library_ops = std::getenv("KANEGEN_SUNDIALS_VECTOR_OPS");
  if (!library_ops || std::string(library_ops) != "1") detail::use_compiled_serial_ops(y_);
  N_VConst(0.0, y_);
}

CvodeSession::~CvodeSession() {
  if (mem_) CVodeFree(&mem_);
  if (LS_) SUNLinSolFree(LS_);
  if (A_) SUNMatDestroy(A_);
  if (y_) N_VDestroy(y_);
  if (sun_) SUNContext_Free(&sun_);
}

void CvodeSession::start(int lmm, CVRhsFn f, void* user, double t0, double rtol, double atol, long max_steps,
                         double max_step, int second_order_nq) {
  mem_ = CVodeCreate(lmm, sun_);
  if (!mem_) throw std::runtime_error("CVODE: CVodeCreate failed");
  f_ = f;
  user_ = user;
  cvode_check(CVodeInit(mem_, rhs_thunk, t0, y_), "CVodeInit");
  cvode_check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
  cvode_check(CVodeSetErrHandlerFn(
                  mem_,
                  [](int, const char*, const char*, char* msg, void* self) {
                    static_cast<CvodeSession*>(self)->last_error_ = msg ? msg : "";
                  },
                  this),
              "CVodeSetErrHandlerFn");
  cvode_check(CVodeSStolerances(mem_, rtol, atol), "CVodeSStolerances");
  cvode_check(CVodeSetMaxNumSteps(mem_, max_steps), "CVodeSetMaxNumSteps");
  if (max_step > 0) cvode_check(CVodeSetMaxStep(mem_, max_step), "CVodeSetMaxStep");
  A_ = SUNDenseMatrix(n_, n_, sun_);
  LS_ = second_order_nq > 0 ? second_order_solver(n_, second_order_nq, sun_) : SUNLinSol_Dense(y_, A_, sun_);
  if (!A_ || !LS_) throw std::runtime_error("CVODE: cannot allocate the dense linear solver");
  cvode_check(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver");
  second_order_ = second_order_nq > 0;
  if (second_order_) cvode_check(CVodeSetLinSysFn(mem_, linsys_thunk), "CVodeSetLinSysFn");
}

void CvodeSession::root_init(int nroots, CVRootFn g) {
  if (!mem_) throw std::logic_error("CvodeSession::root_init before start");
  g_ = g;
  cvode_check(CVodeRootInit(mem_, nroots, root_thunk), "CVodeRootInit");
}

}  // namespace kanegen
