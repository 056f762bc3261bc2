// Textbook systems against closed forms (tests/reference), at seeded random states, <= 1e-12.
#include <gtest/gtest.h>

#include <random>

#include "double_pendulum.h"
#include "mass_spring_damper.h"
#include "reference/double_pendulum.h"
#include "reference/euler_rigid_body.h"
#include "pendulum.h"
#include "rigid_body_3d.h"
#include "support.h"

namespace kanegen {
namespace {

using testing::relative_difference;
constexpr double kTol = 1e-12;

TEST(Pendulum, ClosedForm) {
  Model m(kanegen_model_pendulum());
  Data d(m);
  std::mt19937 rng(1);
  reference::PendulumParameters ref;
  std::vector<double> p = {ref.m, ref.l, ref.g};
  ASSERT_EQ(m.parameter_names(), (std::vector<std::string>{"m", "l", "g"}));
  for (int k = 0; k < 20; ++k) {
    auto q = testing::random_vector(rng, 1, -3, 3), u = testing::random_vector(rng, 1, -5, 5);
    ASSERT_TRUE(forward_dynamics(m, d, 0, q.data(), u.data(), nullptr, p.data()));
    double M, F;
    reference::pendulum_mass_matrix_forcing(ref, q[0], u[0], M, F);
    EXPECT_NEAR(d.M(0, 0), M, kTol * std::fabs(M));
    EXPECT_NEAR(d.F[0], F, kTol * std::max(1.0, std::fabs(F)));
  }
}

TEST(DoublePendulum, ClosedFormAbsoluteAngles) {
  Model m(kanegen_model_double_pendulum());
  ASSERT_EQ(m.q_names(), (std::vector<std::string>{"q1", "q2"}));
  ASSERT_EQ(m.u_names(), (std::vector<std::string>{"u1", "u2"}));
  ASSERT_EQ(m.parameter_names(), (std::vector<std::string>{"m1", "m2", "l1", "l2", "g"}));
  Data d(m);
  std::mt19937 rng(2);
  double worst_M = 0, worst_F = 0;
  for (int k = 0; k < 50; ++k) {
    reference::DoublePendulumParameters ref;
    auto pv = testing::random_vector(rng, 5, 0.3, 3.0);
    ref.m1 = pv[0], ref.m2 = pv[1], ref.l1 = pv[2], ref.l2 = pv[3], ref.g = 3 * pv[4];
    std::vector<double> p = {ref.m1, ref.m2, ref.l1, ref.l2, ref.g};
    auto q = testing::random_vector(rng, 2, -3, 3), u = testing::random_vector(rng, 2, -5, 5);
    ASSERT_TRUE(forward_dynamics(m, d, 0, q.data(), u.data(), nullptr, p.data()));
    Eigen::Matrix2d M;
    Eigen::Vector2d F;
    reference::double_pendulum_mass_matrix_forcing(ref, Eigen::Vector2d(q[0], q[1]), Eigen::Vector2d(u[0], u[1]), M, F);
    worst_M = std::max(worst_M, relative_difference(testing::mass_matrix(d), M));
    worst_F = std::max(worst_F, relative_difference(d.F, F));
  }
  EXPECT_LE(worst_M, kTol);
  EXPECT_LE(worst_F, kTol);
  RecordProperty("worst_relative_M", std::to_string(worst_M));
  RecordProperty("worst_relative_F", std::to_string(worst_F));
  std::printf("double pendulum: worst relative difference M %.2e, F %.2e\n", worst_M, worst_F);
}

TEST(MassSpringDamper, ClosedForm) {
  Model m(kanegen_model_mass_spring_damper());
  Data d(m);
  std::mt19937 rng(3);
  ASSERT_EQ(m.nr(), 1);
  for (int k = 0; k < 20; ++k) {
    auto p = m.default_parameters();
    const double mass = p[m.parameter_index("m")], K = p[m.parameter_index("k")], c = p[m.parameter_index("c")];
    auto q = testing::random_vector(rng, 1, -1, 1), u = testing::random_vector(rng, 1, -2, 2);
    auto r = testing::random_vector(rng, 1, -10, 10);
    ASSERT_TRUE(forward_dynamics(m, d, 0, q.data(), u.data(), r.data(), p.data()));
    // m x'' = -k x - c x' + F_ext
    const double F = -K * q[0] - c * u[0] + r[0];
    EXPECT_NEAR(d.M(0, 0), mass, kTol * mass);
    EXPECT_NEAR(d.F[0], F, kTol * std::max(1.0, std::fabs(F)));
    EXPECT_NEAR(d.udot[0], F / mass, kTol * std::max(1.0, std::fabs(F / mass)));
  }
}

TEST(RigidBody3d, EulerEquationsAndKinematics) {
  Model m(kanegen_model_rigid_body_3d());
  Data d(m);
  std::mt19937 rng(4);
  auto p = m.default_parameters();
  Eigen::Vector3d I(p[m.parameter_index("I1")], p[m.parameter_index("I2")], p[m.parameter_index("I3")]);
  double worst = 0;
  for (int k = 0; k < 50; ++k) {
    auto q = testing::random_vector(rng, 3, -1.2, 1.2), u = testing::random_vector(rng, 3, -3, 3);
    ASSERT_TRUE(forward_dynamics(m, d, 0, q.data(), u.data(), nullptr, p.data()));
    Eigen::Matrix3d M;
    Eigen::Vector3d F;
    Eigen::Vector3d uq(u[0], u[1], u[2]), qq(q[0], q[1], q[2]);
    reference::euler_mass_matrix_forcing(I, uq, M, F);
    worst = std::max({worst, relative_difference(testing::mass_matrix(d), M), relative_difference(d.F, F),
                      relative_difference(d.qdot, reference::kinematics_xyz(qq, uq))});
  }
  EXPECT_LE(worst, kTol);
  std::printf("rigid body: worst relative difference (M, F, q') %.2e\n", worst);
}

}  // namespace
}  // namespace kanegen
