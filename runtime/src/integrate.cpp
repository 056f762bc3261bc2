#include "kanegen/integrate.h"

#include <cmath>
#include <exception>
#include <stdexcept>

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "kanegen/dynamics.h"

namespace kanegen {
namespace {

struct RhsContext {
  const Model* model;
  Data* data;
  const std::vector<double>* p;
  const InputFunction* inputs;
  std::vector<double> r;
  std::exception_ptr error;
};

// CVODE right-hand side: y' = [G(q, u); M^-1 F]
int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* c = static_cast<RhsContext*>(user);
  const int nq = c->model->nq(), nu = c->model->nu();
  const double* q = N_VGetArrayPointer(y);
  const double* u = q + nq;
  double* out = N_VGetArrayPointer(ydot);
  if (c->inputs && *c->inputs) {
    try {
      (*c->inputs)(t, q, u, c->r.data());
    } catch (...) {
      c->error = std::current_exception();
      return -1;
    }
  }
  if (!forward_dynamics(*c->model, *c->data, t, q, u, c->r.data(), c->p->data())) return 1;
  for (int i = 0; i < nq; ++i) out[i] = c->data->qdot[i];
  for (int i = 0; i < nu; ++i) out[nq + i] = c->data->udot[i];
  for (int i = 0; i < nq + nu; ++i)
    if (!std::isfinite(out[i])) return 1;
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(fmt::format("CVODE: {} failed (flag {})", what, flag));
}

}  // namespace

IntegrationStats integrate(const Model& model, const std::vector<double>& q0, const std::vector<double>& u0,
                           const std::vector<double>& p, double t0, double t_end, double dt_out,
                           const IntegratorOptions& opt, const SampleFunction& sample, const InputFunction& inputs) {
  const int nq = model.nq(), nu = model.nu(), n = nq + nu;
  if (q0.size() != static_cast<size_t>(nq) || u0.size() != static_cast<size_t>(nu) ||
      p.size() != static_cast<size_t>(model.np()))
    throw std::invalid_argument(fmt::format("integrate: model '{}' needs q ({}), u ({}), p ({}); got {}, {}, {}",
                                            model.name(), nq, nu, model.np(), q0.size(), u0.size(), p.size()));
  if (!(dt_out > 0)) throw std::invalid_argument("integrate: the output interval must be positive");
  if (!(t_end >= t0)) throw std::invalid_argument("integrate: t_end is before t0");

  Data data(model);
  RhsContext ctx{&model, &data, &p, &inputs, std::vector<double>(model.nr(), 0.0), nullptr};

  // sundials objects, freed on every path
  struct Sundials {
    SUNContext sun = nullptr;
    N_Vector y = nullptr;
    SUNMatrix A = nullptr;
    SUNLinearSolver LS = nullptr;
    void* mem = nullptr;
    ~Sundials() {
      if (mem) CVodeFree(&mem);
      if (LS) SUNLinSolFree(LS);
      if (A) SUNMatDestroy(A);
      if (y) N_VDestroy(y);
      if (sun) SUNContext_Free(&sun);
    }
  } s;
  check(SUNContext_Create(nullptr, &s.sun), "SUNContext_Create");
  s.y = N_VNew_Serial(n, s.sun);
  if (!s.y) throw std::runtime_error("CVODE: cannot allocate the state vector");
  double* y = N_VGetArrayPointer(s.y);
  for (int i = 0; i < nq; ++i) y[i] = q0[i];
  for (int i = 0; i < nu; ++i) y[nq + i] = u0[i];

  s.mem = CVodeCreate(opt.method == IntegratorOptions::Method::bdf ? CV_BDF : CV_ADAMS, s.sun);
  if (!s.mem) throw std::runtime_error("CVODE: CVodeCreate failed");
  check(CVodeInit(s.mem, rhs, t0, s.y), "CVodeInit");
  check(CVodeSetUserData(s.mem, &ctx), "CVodeSetUserData");
  check(CVodeSStolerances(s.mem, opt.rtol, opt.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(s.mem, opt.max_steps), "CVodeSetMaxNumSteps");
  if (opt.max_step > 0) check(CVodeSetMaxStep(s.mem, opt.max_step), "CVodeSetMaxStep");
  s.A = SUNDenseMatrix(n, n, s.sun);
  s.LS = SUNLinSol_Dense(s.y, s.A, s.sun);
  if (!s.A || !s.LS) throw std::runtime_error("CVODE: cannot allocate the dense linear solver");
  check(CVodeSetLinearSolver(s.mem, s.LS, s.A), "CVodeSetLinearSolver");

  IntegrationStats stats;
  stats.t_final = t0;
  bool go = !sample || sample(t0, y, y + nq);
  // output times as t0 + k*dt_out, so that they do not drift
  for (long k = 1; go; ++k) {
    double tout = std::min(t0 + k * dt_out, t_end);
    double t = t0;
    int flag = CVode(s.mem, tout, s.y, &t, CV_NORMAL);
    if (flag < 0) {
      if (ctx.error) std::rethrow_exception(ctx.error);
      throw std::runtime_error(fmt::format("CVODE failed at t = {:.9g} (flag {}: {})", t, flag, CVodeGetReturnFlagName(flag)));
    }
    stats.t_final = t;
    if (sample) go = sample(t, y, y + nq);
    if (tout >= t_end) break;
  }
  CVodeGetNumSteps(s.mem, &stats.steps);
  CVodeGetNumRhsEvals(s.mem, &stats.rhs_evaluations);
  CVodeGetNumLinRhsEvals(s.mem, &stats.jacobian_rhs_evaluations);
  return stats;
}

}  // namespace kanegen
