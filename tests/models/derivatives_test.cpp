// The generated first derivatives (forcing_jacobian, kinematics_jacobian, output-group Jacobians)
// of every model in models/ and of a constrained one (the Whipple bicycle) against central
// differences of the generated values, at random states.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "double_pendulum.h"
#include "drop_jump_compliant.h"
#include "drop_jump_pin.h"
#include "drop_jump_pin_knee.h"
#include "hopper.h"
#include "kanegen/dynamics.h"
#include "kanegen/model.h"
#include "mass_spring_damper.h"
#include "models/support.h"
#include "support/central_differences.h"
#include "pendulum.h"
#include "rigid_body_3d.h"

namespace kanegen {
namespace {

using testing::central_differences;
using testing::Differences;
using testing::random_vector;
using testing::relative_difference;

constexpr double kTolerance = 1e-6;

struct State {
  std::vector<double> q, u, r, udot, p;
};

class Derivatives : public ::testing::TestWithParam<const kanegen_model_abi* (*)()> {
 protected:
  Derivatives() : m(GetParam()()), d(m) {}

  State random_state(std::mt19937& rng) const {
    return {random_vector(rng, m.nq(), -0.5, 0.5), random_vector(rng, m.nu(), -2, 2), random_vector(rng, m.nr(), -50, 50),
            random_vector(rng, m.nu(), -5, 5), m.default_parameters()};
  }
  // R = F - M u' at the state with q, u or r replaced
  Eigen::VectorXd residual(const State& s) {
    m.abi().mass_matrix_forcing(0.3, s.q.data(), s.u.data(), s.r.data(), s.p.data(), d.M.data(), d.F.data());
    return d.F - d.M * Eigen::Map<const Eigen::VectorXd>(s.udot.data(), m.nu());
  }
  Eigen::VectorXd kinematics(const State& s) {
    m.abi().kinematics(0.3, s.q.data(), s.u.data(), s.p.data(), d.qdot.data());
    return d.qdot;
  }
  void analytic(const State& s) {
    d.udot = Eigen::Map<const Eigen::VectorXd>(s.udot.data(), m.nu());
    ASSERT_TRUE(equation_derivatives(m, d, 0.3, s.q.data(), s.u.data(), s.r.data(), s.p.data()));
  }

  Model m;
  Data d;
};

TEST_P(Derivatives, ForcingAndKinematicsMatchCentralDifferences) {
  std::mt19937 rng(20261218);
  for (int trial = 0; trial < 3; ++trial) {
    const State s0 = random_state(rng);
    analytic(s0);
    const Data a = d;  // the analytic derivatives, before the differences overwrite d
    auto by_q = [&](auto f) {
      return central_differences([&](const std::vector<double>& q) { State s = s0; s.q = q; return f(s); }, s0.q);
    };
    auto by_u = [&](auto f) {
      return central_differences([&](const std::vector<double>& u) { State s = s0; s.u = u; return f(s); }, s0.u);
    };
    auto R = [&](const State& s) { return residual(s); };
    auto G = [&](const State& s) { return kinematics(s); };
    EXPECT_LE(relative_difference(a.dR_dq, by_q(R)), kTolerance) << m.name() << " dR/dq, trial " << trial;
    EXPECT_LE(relative_difference(a.dF_du, by_u(R)), kTolerance) << m.name() << " dF/du, trial " << trial;
    EXPECT_LE(relative_difference(a.dG_dq, by_q(G)), kTolerance)
        << m.name() << " dG/dq";
    EXPECT_LE(relative_difference(a.dG_du, by_u(G)), kTolerance) << m.name() << " dG/du";
    if (m.nr() > 0) {
      // F is affine in r for these models: a larger step keeps the round-off of F's large terms down
      const Differences fd = central_differences(
          [&](const std::vector<double>& r) { State s = s0; s.r = r; return residual(s); }, s0.r, 1e-3);
      EXPECT_LE(relative_difference(a.dF_dr, fd), kTolerance) << m.name() << " dF/dr, trial " << trial;
    }
  }
}

TEST_P(Derivatives, OutputGroupsMatchCentralDifferences) {
  std::mt19937 rng(7);
  const State s0 = random_state(rng);
  for (int g = 0; g < m.abi().n_output_groups; ++g) {
    const kanegen_output_group& grp = m.output_group(g);
    if (!grp.jacobian) continue;
    RowMatrix dq(grp.n, m.nq()), du(grp.n, m.nu());
    grp.jacobian(0.3, s0.q.data(), s0.u.data(), s0.p.data(), dq.data(), du.data());
    auto y = [&](const State& s) {
      Eigen::VectorXd out(grp.n);
      grp.evaluate(0.3, s.q.data(), s.u.data(), s.udot.data(), s.r.data(), s.p.data(), out.data());
      return out;
    };
    const Differences fq =
        central_differences([&](const std::vector<double>& q) { State s = s0; s.q = q; return y(s); }, s0.q);
    const Differences fu =
        central_differences([&](const std::vector<double>& u) { State s = s0; s.u = u; return y(s); }, s0.u);
    EXPECT_LE(relative_difference(dq, fq), kTolerance) << m.name() << " group " << grp.name << " dy/dq";
    EXPECT_LE(relative_difference(du, fu), kTolerance) << m.name() << " group " << grp.name << " dy/du";
  }
}

// a constrained model (the Whipple bicycle: two rolling contacts, 8 coordinates, 3 independent
// speeds): the derivatives of its reduced equations, through the dependent speeds' intermediates
TEST(DerivativesConstrained, WhippleBicycleMatchesCentralDifferences) {
  const gen::GeneratedModel g = gen::generate_model(std::string(KANEGEN_SOURCE_DIR) + "/examples/bicycle/whipple.toml");
  const auto lib = cli::compile_and_load(g.code.source, g.system.name);
  const Model m(lib->abi());
  Data d(m);
  std::mt19937 rng(3);
  const std::vector<double> q0 = random_vector(rng, m.nq(), -0.3, 0.3), u0 = random_vector(rng, m.nu(), -1, 1),
                            a = random_vector(rng, m.nu(), -1, 1), r = random_vector(rng, m.nr(), -1, 1),
                            p = m.default_parameters();
  d.udot = Eigen::Map<const Eigen::VectorXd>(a.data(), m.nu());
  ASSERT_TRUE(equation_derivatives(m, d, 0, q0.data(), u0.data(), r.data(), p.data()));
  const Data an = d;
  auto R = [&](const std::vector<double>& q, const std::vector<double>& u) {
    m.abi().mass_matrix_forcing(0, q.data(), u.data(), r.data(), p.data(), d.M.data(), d.F.data());
    return Eigen::VectorXd(d.F - d.M * Eigen::Map<const Eigen::VectorXd>(a.data(), m.nu()));
  };
  auto G = [&](const std::vector<double>& q, const std::vector<double>& u) {
    m.abi().kinematics(0, q.data(), u.data(), p.data(), d.qdot.data());
    return Eigen::VectorXd(d.qdot);
  };
  EXPECT_LE(relative_difference(an.dR_dq, central_differences([&](const std::vector<double>& q) { return R(q, u0); }, q0)),
            kTolerance);
  EXPECT_LE(relative_difference(an.dF_du, central_differences([&](const std::vector<double>& u) { return R(q0, u); }, u0)),
            kTolerance);
  EXPECT_LE(relative_difference(an.dG_dq, central_differences([&](const std::vector<double>& q) { return G(q, u0); }, q0)),
            kTolerance);
  EXPECT_LE(relative_difference(an.dG_du, central_differences([&](const std::vector<double>& u) { return G(q0, u); }, u0)),
            kTolerance);
}

TEST(DerivativesLeftOut, NullInTheInterfaceAndNoneComputed) {
  const gen::GeneratedModel g = gen::generate_model_from_spec(
      gen::load_model_spec(std::string(KANEGEN_SOURCE_DIR) + "/models/pendulum/pendulum.toml"), "pendulum.toml", false);
  EXPECT_TRUE(g.derivatives.intermediates.empty());
  const auto lib = cli::compile_and_load(g.code.source, "pendulum_without_derivatives");
  const Model m(lib->abi());
  EXPECT_EQ(m.abi().forcing_jacobian, nullptr);
  EXPECT_EQ(m.abi().kinematics_jacobian, nullptr);
  Data d(m);
  const std::vector<double> q{0.3}, u{0.1}, p = m.default_parameters();
  EXPECT_FALSE(equation_derivatives(m, d, 0, q.data(), u.data(), nullptr, p.data()));
}

INSTANTIATE_TEST_SUITE_P(EveryModel, Derivatives,
                         ::testing::Values(kanegen_model_pendulum, kanegen_model_double_pendulum,
                                           kanegen_model_mass_spring_damper, kanegen_model_rigid_body_3d,
                                           kanegen_model_drop_jump_compliant, kanegen_model_drop_jump_pin,
                                           kanegen_model_drop_jump_pin_knee, kanegen_model_hopper),
                         [](const auto& info) { return std::string(info.param()->name); });

}  // namespace
}  // namespace kanegen
