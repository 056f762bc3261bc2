// kanegen runtime: forward dynamics of a generated model, M u' = F solved numerically.
#pragma once

#include <vector>

#include "kanegen/model.h"

namespace kanegen {

// data.M, data.F, data.qdot and data.udot at (t, q (nq), u (nu), r (nr), p (np)).
// Solves M u' = F by Cholesky (M is symmetric positive definite for a well-posed model).
// Never allocates or throws; returns false when M is not positive definite.
bool forward_dynamics(const Model& model, Data& data, double t, const double* q, const double* u,
                      const double* r, const double* p) noexcept;

// data.y (ny) at the same arguments; computes u' first when an output needs it.
// Returns false when that solve fails.
bool compute_outputs(const Model& model, Data& data, double t, const double* q, const double* u,
                     const double* r, const double* p) noexcept;

// checked entry point: sizes of q (nq), u (nu), r (nr), p (np) are verified; throws
// std::invalid_argument on a size mismatch and std::runtime_error when M is singular
void forward_dynamics_checked(const Model& model, Data& data, double t, const std::vector<double>& q,
                              const std::vector<double>& u, const std::vector<double>& r,
                              const std::vector<double>& p);

}  // namespace kanegen
