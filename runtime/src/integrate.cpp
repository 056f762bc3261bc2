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
  std::string rhs_failure;  // why the right-hand side failed, in the model's terms (its last failure)
};

// why forward dynamics failed at t: the mass matrix, or the first derivative that is not finite
std::string rhs_failure(const RhsContext& c, double t, const double* ydot, bool factorised) {
  const Model& m = *c.model;
  if (!factorised) return fmt::format("the mass matrix is not positive definite at t = {:.9g} (a body without mass?)", t);
  for (int i = 0; i < m.nq() + m.nu(); ++i)
    if (!std::isfinite(ydot[i])) {
      const std::string name = i < m.nq() ? m.q_names()[i] : m.u_names()[i - m.nq()];
      return fmt::format("{}' is not finite at t = {:.9g} (an input, a parameter or the state is not finite)", name, t);
    }
  return "";
}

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
  const bool factorised = forward_dynamics(*c->model, *c->data, t, q, u, c->r.data(), c->p->data());
  for (int i = 0; i < nq; ++i) out[i] = c->data->qdot[i];
  for (int i = 0; i < nu; ++i) out[nq + i] = c->data->udot[i];
  bool finite = factorised;
  for (int i = 0; i < nq + nu && finite; ++i) finite = std::isfinite(out[i]);
  if (finite) return 0;
  c->rhs_failure = rhs_failure(*c, t, out, factorised);
  return 1;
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
  RhsContext ctx{&model, &data, &p, &inputs, std::vector<double>(model.nr(), 0.0), nullptr, {}};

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
    void on_failure(double t, int flag) override {
      if (ctx->error) std::rethrow_exception(ctx->error);
      if ((flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR || flag == CV_UNREC_RHSFUNC_ERR) &&
          !ctx->rhs_failure.empty())
        throw std::runtime_error(fmt::format("the simulation stopped at t = {:.9g}: {}", t, ctx->rhs_failure));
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
  lo.state_name = [&model](int i) { return i < model.nq() ? model.q_names()[i] : model.u_names()[i - model.nq()]; };
  const EventLoopStats ls = run_event_loop(s, 0, lo, sampler);
  stats.t_final = ls.t_final;
  stats.steps = ls.steps;
  CVodeGetNumRhsEvals(s.mem(), &stats.rhs_evaluations);
  stats.jacobian_rhs_evaluations = ls.lin_rhs_evaluations + s.jacobian_rhs_evaluations();  // with the second-order solver's own
  return stats;
}

}  // namespace kanegen
