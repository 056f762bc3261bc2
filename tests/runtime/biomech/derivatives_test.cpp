// the laws' derivatives (biomech/derivatives.h) against central differences of the laws themselves
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kanegen/biomech/derivatives.h"
#include "support/central_differences.h"

using namespace kanegen::biomech;
using kanegen::testing::central_differences;
using kanegen::testing::relative_difference;

namespace {

constexpr double kTolerance = 1e-6;

// Table 7.10
const ContactVertical kToe{2.9e4, 1.7e5, 3.8e6};
const ContactHorizontal kHor{19, 3623, 1.1e5};

Eigen::MatrixXd matrix(const double* a, int rows, int cols) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(a, rows, cols);
}

void expect_contact_derivative(const ContactOptions& opt, const PointState& s, const char* what) {
  const ContactAnchor anchor{true, 0.02};
  const ContactForceDerivative d = ground_contact_mcerlain_naylor2017_derivative(kToe, kHor, opt, s, anchor);
  const ContactForce f = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, s, anchor);
  EXPECT_EQ(d.f.fy, f.fy);
  EXPECT_EQ(d.f.fz, f.fz);
  auto law = [&](const std::vector<double>& x) {
    const ContactForce g = ground_contact_mcerlain_naylor2017(kToe, kHor, opt, {x[0], x[1], x[2], x[3]}, anchor);
    return Eigen::Vector2d(g.fy, g.fz);
  };
  Eigen::Matrix<double, 2, 4> a;
  for (int k = 0; k < 4; ++k) a(0, k) = d.dfy[k], a(1, k) = d.dfz[k];
  EXPECT_LE(relative_difference(a, central_differences(law, {s.y, s.z, s.ydot, s.zdot}, 1e-8)), kTolerance) << what;
}

TEST(LawDerivatives, ContactInCompressionAndRecovery) {
  ContactOptions opt;
  expect_contact_derivative(opt, {0.025, -0.005, 0.01, -0.5}, "compression");
  expect_contact_derivative(opt, {0.015, -0.003, -0.02, 0.001}, "recovery, behind the anchor");
  opt.nonlinear = NonlinearTerm::x_cubed;
  opt.damping = DampingSign::listing;
  expect_contact_derivative(opt, {0.025, -0.005, 0.01, -0.5}, "listing's terms");
  opt = ContactOptions{};
  opt.clamp_smoothing_N = 1e6;
  expect_contact_derivative(opt, {0.025, -0.005, 0.01, -0.5}, "on the clamp's ramp");
  // above ground: no force, no derivative
  const ContactForceDerivative d = ground_contact_mcerlain_naylor2017_derivative(kToe, kHor, ContactOptions{},
                                                                                 {0, 0.01, 0, -1}, {true, 0});
  for (int k = 0; k < 4; ++k) EXPECT_EQ(d.dfz[k], 0.0);
}

// two joints; a monoarticular generator at joint 0 and a biarticular one across both
GeneratorSet two_generators() {
  GeneratorSet set;
  set.bilateral_factor = 2;
  TorqueGenerator mono;
  mono.kind = GeneratorKind::monoarticular_king2006;
  mono.f = make_torque_generator_king2006({99.17, 71.36, 13.34, 4.65, 0.79, 0.67, 0.60}, {1.95, 2.40}, "mono");
  mono.inverse = make_tetanic_inverse(mono.f.tv);
  mono.primary = {0, 3.0, -1.0, "mono"};
  mono.sec_stiffness = 400;
  TorqueGenerator bi = mono;
  bi.kind = GeneratorKind::biarticular_lewis2011;
  bi.f = make_torque_generator_king2006({254.38, 184.24, 15.14, 2.28, 0.99, 0.87, 1.05}, {1.42, 5.36}, "bi");
  bi.inverse = make_tetanic_inverse(bi.f.tv);
  bi.primary = {1, 1.2, 1.0, "bi"};
  bi.secondary = {0, 0.4, 1.0, "bi secondary"};
  bi.r = 0.6;
  bi.secondary_torque = true;
  set.generators = {mono, bi};
  return set;
}

TEST(LawDerivatives, DirectGeneratorsByJointAnglesAndRates) {
  const GeneratorSet set = two_generators();
  const double act[2] = {0.7, 0.4};
  const std::vector<double> x0 = {0.9, 0.3, 1.5, -2.0};  // q (2), u (2)
  double dq[4] = {}, du[4] = {};
  net_joint_torques_direct_derivative(set, act, x0.data(), x0.data() + 2, 2, dq, du);
  auto tau = [&](const std::vector<double>& x) {
    double t[2] = {};
    net_joint_torques_direct(set, act, x.data(), x.data() + 2, t, nullptr);
    return Eigen::Vector2d(t[0], t[1]);
  };
  Eigen::MatrixXd a(2, 4);
  a << matrix(dq, 2, 2), matrix(du, 2, 2);
  EXPECT_LE(relative_difference(a, central_differences(tau, x0)), kTolerance);
}

TEST(LawDerivatives, SecGeneratorsByJointsAndContractileStates) {
  const GeneratorSet set = two_generators();
  const double act[2] = {0.7, 0.4};
  const std::vector<double> x0 = {0.9, 0.3, 1.5, -2.0, 0.2, 1.1};  // q (2), u (2), theta_cc (2)
  double dq[4] = {}, du[4] = {}, dcc[4] = {}, rq[4] = {}, ru[4] = {}, rcc[2] = {};
  net_joint_torques_sec_derivative(set, act, x0.data(), x0.data() + 2, x0.data() + 4, 2, dq, du, dcc, rq, ru, rcc);
  auto f = [&](const std::vector<double>& x) {
    double t[2] = {}, rate[2] = {};
    net_joint_torques_sec(set, act, x.data(), x.data() + 2, x.data() + 4, t, rate, nullptr);
    Eigen::VectorXd v(4);
    v << t[0], t[1], rate[0], rate[1];
    return v;
  };
  Eigen::MatrixXd a(4, 6);
  a << matrix(dq, 2, 2), matrix(du, 2, 2), matrix(dcc, 2, 2), matrix(rq, 2, 2), matrix(ru, 2, 2),
      Eigen::Vector2d(rcc[0], rcc[1]).asDiagonal().toDenseMatrix();
  EXPECT_LE(relative_difference(a, central_differences(f, x0)), kTolerance);
}

TEST(LawDerivatives, PassiveMoments) {
  const std::vector<double> x0 = {0.2, 0.6, 0.4};
  double m[3], dm[9];
  passive_moments_riener_edrich1999_derivative(x0[0], x0[1], x0[2], m, dm);
  auto f = [&](const std::vector<double>& x) {
    double v[3];
    passive_moments_riener_edrich1999(x[0], x[1], x[2], v);
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  EXPECT_LE(relative_difference(matrix(dm, 3, 3), central_differences(f, x0)), kTolerance);
  for (MtpPassiveSide side : {MtpPassiveSide::inferior, MtpPassiveSide::superior}) {
    auto g = [&](const std::vector<double>& x) { return Eigen::VectorXd::Constant(1, passive_mtp_moment_allen2010(x[0], side)); };
    Eigen::MatrixXd a(1, 1);
    a(0, 0) = passive_mtp_moment_allen2010_slope(-0.3, side);
    EXPECT_LE(relative_difference(a, central_differences(g, {-0.3})), kTolerance);
  }
}

}  // namespace
