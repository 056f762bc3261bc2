// kanegen runtime: a generated model (Model) and its workspace (Data), as Pinocchio's Model/Data.
//
// Model wraps the C ABI description of a generated model (kanegen/model_abi.h) with name lookup;
// Data holds every buffer the dynamics needs, sized once from a Model, so that nothing allocates
// while integrating.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "kanegen/model_abi.h"

namespace kanegen {

class Model {
 public:
  // abi: the generated model's description (outlives the Model); throws on an incompatible ABI
  explicit Model(const kanegen_model_abi* abi);

  const kanegen_model_abi& abi() const { return *abi_; }
  const std::string& name() const { return name_; }
  int nq() const { return abi_->nq; }
  int nu() const { return abi_->nu; }
  int nr() const { return abi_->nr; }
  int np() const { return abi_->np; }
  int ny() const { return abi_->ny; }

  const std::vector<std::string>& q_names() const { return q_names_; }
  const std::vector<std::string>& u_names() const { return u_names_; }
  const std::vector<std::string>& input_names() const { return input_names_; }
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }
  const std::vector<std::string>& output_names() const { return output_names_; }

  const std::vector<double>& default_parameters() const { return p_defaults_; }  // (np)
  const std::vector<double>& initial_q() const { return q_initial_; }             // (nq)
  const std::vector<double>& initial_u() const { return u_initial_; }             // (nu)
  // the model file's values where they differ from those compiled in (a model compiled once for
  // all values): default_parameters (np), initial_q (nq), initial_u (nu); throws on wrong sizes
  void set_values(std::vector<double> default_parameters, std::vector<double> initial_q, std::vector<double> initial_u);

  // index of a name in its table, or -1
  int q_index(const std::string& n) const { return find(q_names_, n); }
  int u_index(const std::string& n) const { return find(u_names_, n); }
  int input_index(const std::string& n) const { return find(input_names_, n); }
  int parameter_index(const std::string& n) const { return find(parameter_names_, n); }
  int output_index(const std::string& n) const { return find(output_names_, n); }

  // output groups ([[output_group]] in the model file): index by name or -1, and the group
  int output_group_index(const std::string& n) const;
  const kanegen_output_group& output_group(int g) const { return abi_->output_groups[g]; }

 private:
  static int find(const std::vector<std::string>& v, const std::string& n);
  const kanegen_model_abi* abi_;
  std::string name_;
  std::vector<std::string> q_names_, u_names_, input_names_, parameter_names_, output_names_;
  std::vector<double> p_defaults_, q_initial_, u_initial_;
};

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// workspace for one thread
struct Data {
  explicit Data(const Model& model);

  RowMatrix M;           // (nu x nu)
  Eigen::VectorXd F;     // (nu)
  Eigen::VectorXd qdot;  // (nq)
  Eigen::VectorXd udot;  // (nu)
  Eigen::VectorXd y;     // (ny)
  Eigen::LLT<Eigen::MatrixXd> llt;  // factor of M
  Eigen::MatrixXd M_col;            // column-major copy for the factorisation (nu x nu)
  // first derivatives (equation_derivatives, dynamics.h), with R = F - M u'
  RowMatrix dR_dq;  // (nu x nq)
  RowMatrix dF_du;  // (nu x nu)
  RowMatrix dF_dr;  // (nu x nr)
  RowMatrix dG_dq;  // (nq x nq)
  RowMatrix dG_du;  // (nq x nu)
};

}  // namespace kanegen
