// Mechanical checks by integration: energy with zero damping, momentum without external forces.
#include <gtest/gtest.h>

#include "double_pendulum.h"
#include "kanegen/integrate.h"
#include "reference/chain_models.h"
#include "reference/euler_rigid_body.h"
#include "reference/planar_chain.h"
#include "rigid_body_3d.h"
#include "support.h"

namespace kanegen {
namespace {

IntegratorOptions tight() {
  IntegratorOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-12;
  return o;
}

TEST(Conservation, DoublePendulumEnergyOverOneSecond) {
  Model m(kanegen_model_double_pendulum());
  Data d(m);
  const int energy = m.output_index("energy");
  ASSERT_GE(energy, 0);
  auto p = m.default_parameters();
  double e0 = 0, worst = 0;
  auto sample = [&](double t, const double* q, const double* u) {
    EXPECT_TRUE(compute_outputs(m, d, t, q, u, nullptr, p.data()));
    if (t == 0) e0 = d.y[energy];
    worst = std::max(worst, std::fabs(d.y[energy] - e0) / std::fabs(e0));
    return true;
  };
  integrate(m, {1.2, -0.8}, {0.5, 2.0}, p, 0, 1.0, 0.01, tight(), sample);
  std::printf("double pendulum: relative energy drift over 1 s %.2e\n", worst);
  EXPECT_LE(worst, 1e-8);
}

TEST(Conservation, TorqueFreeRigidBodyEnergyAndAngularMomentum) {
  Model m(kanegen_model_rigid_body_3d());
  Data d(m);
  auto p = m.default_parameters();
  Eigen::Vector3d I(p[m.parameter_index("I1")], p[m.parameter_index("I2")], p[m.parameter_index("I3")]);
  double e0 = 0, worst_e = 0, worst_h = 0;
  Eigen::Vector3d h0;
  auto sample = [&](double t, const double* q, const double* u) {
    Eigen::Vector3d qq(q[0], q[1], q[2]), uu(u[0], u[1], u[2]);
    // independent formulas (reference) and the model's own outputs
    double e = reference::rigid_body_kinetic_energy(I, uu);
    Eigen::Vector3d h = reference::rigid_body_angular_momentum(I, qq, uu);
    EXPECT_TRUE(compute_outputs(m, d, t, q, u, nullptr, p.data()));
    EXPECT_NEAR(d.y[m.output_index("kinetic_energy")], e, 1e-12 * e);
    EXPECT_NEAR(d.y[m.output_index("H_x")], h[0], 1e-12 * h.norm());
    if (t == 0) {
      e0 = e;
      h0 = h;
    }
    worst_e = std::max(worst_e, std::fabs(e - e0) / e0);
    worst_h = std::max(worst_h, (h - h0).norm() / h0.norm());
    return true;
  };
  // near the intermediate axis: the motion tumbles (the tennis-racket effect), a hard case
  integrate(m, {0.1, 0.2, 0.3}, {0.05, 2.0, 0.05}, p, 0, 1.0, 0.01, tight(), sample);
  std::printf("rigid body: relative drift over 1 s, energy %.2e, angular momentum %.2e\n", worst_e, worst_h);
  EXPECT_LE(worst_e, 1e-8);
  EXPECT_LE(worst_h, 1e-8);
}

TEST(Conservation, FloatingChainWithoutExternalForces) {
  // 27-DOF floating compliant chain, zero gravity, undamped springs: momentum and energy conserved
  reference::PlanarChain chain = reference::default_planar_chain(13);
  chain.g = 0;
  auto joints = reference::floating_compliant_joints(13, 2, 2000.0, 0.0);
  auto jm = testing::jit_model(reference::planar_chain_toml(chain, joints, "chain_free"), "chain_free");
  const Model& m = *jm.model;
  auto p = m.default_parameters();
  p[m.parameter_index("g")] = 0;
  for (int i = 0; i < 13; ++i)
    if (joints.compliant[i]) p[m.parameter_index("b" + std::to_string(i + 1))] = 0;
  std::mt19937 rng(5);
  auto q0 = testing::random_vector(rng, m.nq(), -0.5, 0.5), u0 = testing::random_vector(rng, m.nu(), -1, 1);
  for (int i = 0; i < 13; ++i)  // small spring stretches
    if (joints.compliant[i]) {
      // translation coordinates are named dx<j>, dy<j>
      q0[m.q_index("dx" + std::to_string(i + 1))] *= 0.01;
      q0[m.q_index("dy" + std::to_string(i + 1))] *= 0.01;
    }
  Eigen::Vector2d p0;
  double h0 = 0, e0 = 0, worst_p = 0, worst_h = 0, worst_e = 0;
  auto sample = [&](double t, const double* q, const double* u) {
    Eigen::Map<const Eigen::VectorXd> qq(q, m.nq()), uu(u, m.nu());
    Eigen::Vector2d lin = reference::planar_chain_linear_momentum(chain, joints, qq, uu);
    double ang = reference::planar_chain_angular_momentum(chain, joints, qq, uu);
    double e = reference::planar_chain_kinetic_energy(chain, joints, qq, uu) +
               reference::planar_chain_spring_energy(chain, joints, qq);
    if (t == 0) {
      p0 = lin;
      h0 = ang;
      e0 = e;
    }
    worst_p = std::max(worst_p, (lin - p0).norm() / std::max(p0.norm(), 1e-3));
    worst_h = std::max(worst_h, std::fabs(ang - h0) / std::max(std::fabs(h0), 1e-3));
    worst_e = std::max(worst_e, std::fabs(e - e0) / e0);
    return true;
  };
  integrate(m, q0, u0, p, 0, 1.0, 0.01, tight(), sample);
  std::printf("floating chain, no external force: drift over 1 s, linear momentum %.2e, angular momentum %.2e, "
              "energy %.2e\n", worst_p, worst_h, worst_e);
  EXPECT_LE(worst_p, 1e-8);
  EXPECT_LE(worst_h, 1e-8);
  EXPECT_LE(worst_e, 1e-8);
}

}  // namespace
}  // namespace kanegen
