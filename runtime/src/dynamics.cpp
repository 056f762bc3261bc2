#include "kanegen/dynamics.h"

#include <stdexcept>

#include <fmt/format.h>

namespace kanegen {

bool forward_dynamics(const Model& model, Data& d, double t, const double* q, const double* u, const double* r,
                      const double* p) noexcept {
  const kanegen_model_abi& abi = model.abi();
  // M and F share their intermediate quantities
  abi.mass_matrix_forcing(t, q, u, r, p, d.M.data(), d.F.data());
  abi.kinematics(t, q, u, p, d.qdot.data());
  // solve M u' = F: the model's own unrolled sparse Cholesky, else Eigen's dense one
  d.udot = d.F;
  if (abi.solve_mass_matrix) return abi.solve_mass_matrix(d.M.data(), d.udot.data()) == 0;
  d.M_col = d.M;  // M is symmetric: the row-major buffer is its own transpose
  d.llt.compute(d.M_col);
  if (d.llt.info() != Eigen::Success) return false;
  d.llt.solveInPlace(d.udot);
  return true;
}

bool compute_outputs(const Model& model, Data& d, double t, const double* q, const double* u, const double* r,
                     const double* p) noexcept {
  const kanegen_model_abi& abi = model.abi();
  if (abi.ny == 0) return true;
  if (abi.outputs_need_udot && !forward_dynamics(model, d, t, q, u, r, p)) return false;
  abi.outputs(t, q, u, d.udot.data(), r, p, d.y.data());
  return true;
}

bool equation_derivatives(const Model& model, Data& d, double t, const double* q, const double* u, const double* r,
                          const double* p) noexcept {
  const kanegen_model_abi& abi = model.abi();
  if (!abi.forcing_jacobian || !abi.kinematics_jacobian) return false;
  abi.forcing_jacobian(t, q, u, d.udot.data(), r, p, d.dR_dq.data(), d.dF_du.data(), d.dF_dr.data());
  abi.kinematics_jacobian(t, q, u, p, d.dG_dq.data(), d.dG_du.data());
  return true;
}

bool factorize_mass_matrix(Data& d) noexcept {
  d.M_col = d.M;  // M is symmetric: the row-major buffer is its own transpose
  d.llt.compute(d.M_col);
  return d.llt.info() == Eigen::Success;
}

void forward_dynamics_checked(const Model& model, Data& data, double t, const std::vector<double>& q,
                              const std::vector<double>& u, const std::vector<double>& r,
                              const std::vector<double>& p) {
  auto check = [&](const char* what, size_t got, int want) {
    if (got != static_cast<size_t>(want))
      throw std::invalid_argument(fmt::format("forward_dynamics: {} has {} values, model '{}' needs {}", what, got,
                                              model.name(), want));
  };
  check("q", q.size(), model.nq());
  check("u", u.size(), model.nu());
  check("r", r.size(), model.nr());
  check("p", p.size(), model.np());
  if (data.F.size() != model.nu()) throw std::invalid_argument("forward_dynamics: Data was made for another model");
  if (!forward_dynamics(model, data, t, q.data(), u.data(), r.data(), p.data()))
    throw std::runtime_error(fmt::format("forward_dynamics: the mass matrix of '{}' is not positive definite at t = {}",
                                         model.name(), t));
}

}  // namespace kanegen
