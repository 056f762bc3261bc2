// kanegen runtime: integrate a generated model with SUNDIALS CVODE.
//
// State y = [q (nq); u (nu)]. The right-hand side never throws: a failed solve is reported to
// CVODE as recoverable (> 0) and an exception from the input callback as fatal (< 0).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "kanegen/model.h"

namespace kanegen {

struct IntegratorOptions {
  enum class Method { bdf, adams } method = Method::bdf;
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 1000000;  // per output interval
  double max_step = 0;       // 0: no limit
};

// inputs r (nr) at (t, q (nq), u (nu)); may throw (the integration then stops with that error)
using InputFunction = std::function<void(double t, const double* q, const double* u, double* r)>;

// called at t0 and every output time with the state (q (nq), u (nu)); return false to stop
using SampleFunction = std::function<bool(double t, const double* q, const double* u)>;

struct IntegrationStats {
  long steps = 0, rhs_evaluations = 0, jacobian_rhs_evaluations = 0;
  double t_final = 0;
};

// integrate from (t0, q0, u0) to t_end with parameters p (np), calling `sample` every dt_out.
// Throws std::invalid_argument on wrong sizes and std::runtime_error when CVODE fails.
IntegrationStats integrate(const Model& model, const std::vector<double>& q0, const std::vector<double>& u0,
                           const std::vector<double>& p, double t0, double t_end, double dt_out,
                           const IntegratorOptions& options, const SampleFunction& sample,
                           const InputFunction& inputs = nullptr);

}  // namespace kanegen
