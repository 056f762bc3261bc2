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

// the first derivatives of the equations at (t, q (nq), u (nu), r (nr), p (np)) and u' = data.udot
// (forward_dynamics first, so that du'/dq = M^-1 dR/dq): data.dR_dq, dF_du, dF_dr, dG_dq, dG_du.
// Returns false when the model has none (kanegen_model_abi::forcing_jacobian null).
bool equation_derivatives(const Model& model, Data& data, double t, const double* q, const double* u,
                          const double* r, const double* p) noexcept;

// data.llt: the factor of data.M (forward_dynamics first), to solve M X = B for many columns.
// Returns false when M is not positive definite.
bool factorize_mass_matrix(Data& data) noexcept;

// checked entry point: sizes of q (nq), u (nu), r (nr), p (np) are verified; throws
// std::invalid_argument on a size mismatch and std::runtime_error when M is singular
void forward_dynamics_checked(const Model& model, Data& data, double t, const std::vector<double>& q,
                              const std::vector<double>& u, const std::vector<double>& r,
                              const std::vector<double>& p);

}  // namespace kanegen
