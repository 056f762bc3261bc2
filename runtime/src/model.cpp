#include "kanegen/model.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace kanegen {
namespace {
std::vector<std::string> names(const char* const* v, int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.emplace_back(v[i]);
  return out;
}
std::vector<double> values(const double* v, int n) { return n ? std::vector<double>(v, v + n) : std::vector<double>(); }
}  // namespace

Model::Model(const kanegen_model_abi* abi) : abi_(abi) {
  if (!abi) throw std::invalid_argument("Model: null model description");
  if (abi->abi_version != KANEGEN_MODEL_ABI_VERSION)
    throw std::invalid_argument(fmt::format("Model: model '{}' was generated for ABI version {}, this runtime has {}",
                                            abi->name ? abi->name : "?", abi->abi_version, KANEGEN_MODEL_ABI_VERSION));
  name_ = abi->name;
  q_names_ = names(abi->q_names, abi->nq);
  u_names_ = names(abi->u_names, abi->nu);
  input_names_ = names(abi->input_names, abi->nr);
  parameter_names_ = names(abi->parameter_names, abi->np);
  output_names_ = names(abi->output_names, abi->ny);
  p_defaults_ = values(abi->parameter_defaults, abi->np);
  q_initial_ = values(abi->q_initial, abi->nq);
  u_initial_ = values(abi->u_initial, abi->nu);
  if (abi->n_output_groups < 0 || (abi->n_output_groups > 0 && !abi->output_groups))
    throw std::invalid_argument(fmt::format("Model: model '{}' has a broken output-group table", name_));
  for (int g = 0; g < abi->n_output_groups; ++g)
    for (int k = 0; k < abi->output_groups[g].n; ++k)
      if (abi->output_groups[g].outputs[k] < 0 || abi->output_groups[g].outputs[k] >= abi->ny)
        throw std::invalid_argument(fmt::format("Model: output group '{}' of '{}' names output {} of {}",
                                                abi->output_groups[g].name, name_, abi->output_groups[g].outputs[k],
                                                abi->ny));
}

int Model::output_group_index(const std::string& n) const {
  for (int g = 0; g < abi_->n_output_groups; ++g)
    if (n == abi_->output_groups[g].name) return g;
  return -1;
}

void Model::set_values(std::vector<double> default_parameters, std::vector<double> initial_q,
                       std::vector<double> initial_u) {
  if (default_parameters.size() != p_defaults_.size() || initial_q.size() != q_initial_.size() ||
      initial_u.size() != u_initial_.size())
    throw std::invalid_argument(fmt::format("Model::set_values: model '{}' has {} parameters, {} q and {} u", name_,
                                            p_defaults_.size(), q_initial_.size(), u_initial_.size()));
  p_defaults_ = std::move(default_parameters);
  q_initial_ = std::move(initial_q);
  u_initial_ = std::move(initial_u);
}

int Model::find(const std::vector<std::string>& v, const std::string& n) {
  auto it = std::find(v.begin(), v.end(), n);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

Data::Data(const Model& m)
    : M(m.nu(), m.nu()), F(m.nu()), qdot(m.nq()), udot(m.nu()), y(m.ny()), llt(m.nu()), M_col(m.nu(), m.nu()),
      dR_dq(m.nu(), m.nq()), dF_du(m.nu(), m.nu()), dF_dr(m.nu(), m.nr()), dG_dq(m.nq(), m.nq()),
      dG_du(m.nq(), m.nu()) {
  M.setZero();
  F.setZero();
  qdot.setZero();
  udot.setZero();
  y.setZero();
}

}  // namespace kanegen
