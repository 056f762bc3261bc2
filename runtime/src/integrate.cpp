#include "kanegen/integrate.h"

#include <cmath>
#include <string>
#include <exception>
#include <stdexcept>

#include <fmt/format.h>

#include "kanegen/cvode_session.h"
#include "kanegen/dynamics.h"
#include "kanegen/event_loop.h"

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

  CvodeSession s(n);
  double* y = s.y();
  for (int i = 0; i < nq; ++i) y[i] = q0[i];
  for (int i = 0; i < nu; ++i) y[nq + i] = u0[i];
  // Newton systems through the q' = u Schur complement where the model has that form (checked)
  s.start(opt.method == IntegratorOptions::Method::bdf ? CV_BDF : CV_ADAMS, rhs, &ctx, t0, opt.rtol, opt.atol,
          opt.max_steps, opt.max_step, nq == nu ? nq : 0);

  // the event loop without events: samples at the output times (interpolated, no stop times)
  struct Sampler : EventHandler {
    const SampleFunction* sample;
    RhsContext* ctx;
    const double* y;
    int nq;
    bool on_output(double t) override { return *sample && !(*sample)(t, y, y + nq); }
    void on_failure(double) override {
      if (ctx->error) std::rethrow_exception(ctx->error);
    }
  } sampler;
  sampler.sample = &sample;
  sampler.ctx = &ctx;
  sampler.y = y;
  sampler.nq = nq;
  IntegrationStats stats;
  stats.t_final = t0;
  if (sample && !sample(t0, y, y + nq)) return stats;
  EventLoopOptions lo;
  lo.t0 = t0;
  lo.t_end = t_end;
  lo.dt_out = dt_out;
  const EventLoopStats ls = run_event_loop(s, 0, lo, sampler);
  stats.t_final = ls.t_final;
  stats.steps = ls.steps;
  CVodeGetNumRhsEvals(s.mem(), &stats.rhs_evaluations);
  stats.jacobian_rhs_evaluations = ls.lin_rhs_evaluations + s.jacobian_rhs_evaluations();  // with the second-order solver's own
  return stats;
}

}  // namespace kanegen
