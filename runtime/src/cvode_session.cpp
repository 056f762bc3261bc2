#include "kanegen/cvode_session.h"

#include <stdexcept>

#include <fmt/format.h>

namespace kanegen {

void cvode_check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(fmt::format("CVODE: {} failed (flag {})", what, flag));
}

CvodeSession::CvodeSession(int n) : n_(n) {
  cvode_check(SUNContext_Create(nullptr, &sun_), "SUNContext_Create");
  y_ = N_VNew_Serial(n, sun_);
  if (!y_) throw std::runtime_error("CVODE: cannot allocate the state vector");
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
                         double max_step) {
  mem_ = CVodeCreate(lmm, sun_);
  if (!mem_) throw std::runtime_error("CVODE: CVodeCreate failed");
  cvode_check(CVodeInit(mem_, f, t0, y_), "CVodeInit");
  cvode_check(CVodeSetUserData(mem_, user), "CVodeSetUserData");
  cvode_check(CVodeSStolerances(mem_, rtol, atol), "CVodeSStolerances");
  cvode_check(CVodeSetMaxNumSteps(mem_, max_steps), "CVodeSetMaxNumSteps");
  if (max_step > 0) cvode_check(CVodeSetMaxStep(mem_, max_step), "CVodeSetMaxStep");
  A_ = SUNDenseMatrix(n_, n_, sun_);
  LS_ = SUNLinSol_Dense(y_, A_, sun_);
  if (!A_ || !LS_) throw std::runtime_error("CVODE: cannot allocate the dense linear solver");
  cvode_check(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver");
}

}  // namespace kanegen
