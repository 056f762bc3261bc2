// kanegen biomech: the laws' derivatives by forward-mode automatic differentiation (laws.h on
// Eigen's AutoDiffScalar with a fixed-size gradient: no allocation)
#include "kanegen/biomech/derivatives.h"

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "laws.h"

namespace kanegen::biomech {
namespace {

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;

// x as the k-th of the independent variables
Dual variable(double x, int k) { return Dual(x, 4, k); }
Dual constant(double x) { return Dual(x, Eigen::Matrix<double, 4, 1>::Zero()); }

// one generator's component angle and velocity as duals of (q_primary, q_secondary, u_primary,
// u_secondary) — directions 0..3 — and the chain back to the joints
struct GeneratorDual {
  Dual theta, omega;
};
GeneratorDual generator_dual(const TorqueGenerator& g, const double* q, const double* u) {
  // generator_kinematics on duals: theta = offset + gain q_p (+ r (offset_s + gain_s q_s))
  Dual th = g.primary.offset + g.primary.gain * variable(q[g.primary.joint], 0);
  Dual om = -g.primary.gain * variable(u[g.primary.joint], 2);
  if (g.kind == GeneratorKind::biarticular_lewis2011) {
    th = th + g.r * (g.secondary.offset + g.secondary.gain * variable(q[g.secondary.joint], 1));
    om = om + g.r * (-g.secondary.gain * variable(u[g.secondary.joint], 3));
  }
  return {th, om};
}

// accumulate d(scale * x)/d(q, u) of a dual x of (q_p, q_s, u_p, u_s) into row `row` of dq, du
void add_joint_row(const TorqueGenerator& g, const Dual& x, double scale, std::size_t row, std::size_t nj, double* dq,
                   double* du) {
  dq[row * nj + g.primary.joint] += scale * x.derivatives()[0];
  du[row * nj + g.primary.joint] += scale * x.derivatives()[2];
  if (g.kind == GeneratorKind::biarticular_lewis2011) {
    dq[row * nj + g.secondary.joint] += scale * x.derivatives()[1];
    du[row * nj + g.secondary.joint] += scale * x.derivatives()[3];
  }
}

// a generator torque T (a dual of (q_p, q_s, u_p, u_s)) into the joint torques' rows, as add_joint_torques
void add_torque_rows(const GeneratorSet& set, const TorqueGenerator& g, const Dual& torque, std::size_t nj,
                     double* dtau_dq, double* dtau_du) {
  const double f = set.bilateral_factor;
  add_joint_row(g, torque, -g.primary.gain * f, g.primary.joint, nj, dtau_dq, dtau_du);
  if (g.kind == GeneratorKind::biarticular_lewis2011 && g.secondary_torque)
    add_joint_row(g, torque, -g.secondary.gain * g.r * f, g.secondary.joint, nj, dtau_dq, dtau_du);
}

// the joint-torque columns of a generator's dT/d theta_cc (a plain number)
void add_torque_cc(const GeneratorSet& set, const TorqueGenerator& g, double dT, std::size_t i, std::size_t n,
                   double* dtau_dcc) {
  const double f = set.bilateral_factor;
  dtau_dcc[g.primary.joint * n + i] += -g.primary.gain * f * dT;
  if (g.kind == GeneratorKind::biarticular_lewis2011 && g.secondary_torque)
    dtau_dcc[g.secondary.joint * n + i] += -g.secondary.gain * g.r * f * dT;
}

}  // namespace

ContactForceDerivative ground_contact_mcerlain_naylor2017_derivative(const ContactVertical& v,
                                                                     const ContactHorizontal& h,
                                                                     const ContactOptions& opt, const PointState& s,
                                                                     const ContactAnchor& anchor) noexcept {
  Dual fy, fz;
  laws::ground_contact(v, h, opt, variable(s.y, 0), variable(s.z, 1), variable(s.ydot, 2), variable(s.zdot, 3), anchor,
                       fy, fz);
  ContactForceDerivative d;
  d.f = {fy.value(), fz.value()};
  for (int k = 0; k < 4; ++k) {
    d.dfy[k] = fy.derivatives().size() ? fy.derivatives()[k] : 0.0;
    d.dfz[k] = fz.derivatives().size() ? fz.derivatives()[k] : 0.0;
  }
  return d;
}

void net_joint_torques_direct_derivative(const GeneratorSet& set, const double* act, const double* q, const double* u,
                                         std::size_t nj, double* dtau_dq, double* dtau_du) noexcept {
  for (std::size_t i = 0; i < set.generators.size(); ++i) {
    const TorqueGenerator& g = set.generators[i];
    const GeneratorDual x = generator_dual(g, q, u);
    const Dual torque = act[i] * laws::generator_max_torque(g, x.theta, x.omega);
    add_torque_rows(set, g, torque, nj, dtau_dq, dtau_du);
  }
}

void net_joint_torques_sec_derivative(const GeneratorSet& set, const double* act, const double* q, const double* u,
                                      const double* theta_cc, std::size_t nj, double* dtau_dq, double* dtau_du,
                                      double* dtau_dcc, double* drate_dq, double* drate_du,
                                      double* drate_dcc) noexcept {
  const std::size_t n = set.generators.size();
  for (std::size_t i = 0; i < n; ++i) {
    const TorqueGenerator& g = set.generators[i];
    const GeneratorDual x = generator_dual(g, q, u);
    // T = K (theta - theta_cc): by (q, u), and dT/d theta_cc = -K
    const Dual torque = g.sec_stiffness * (x.theta - theta_cc[i]);
    add_torque_rows(set, g, torque, nj, dtau_dq, dtau_du);
    add_torque_cc(set, g, -g.sec_stiffness, i, n, dtau_dcc);
    // rate = -omega_cc(act, T_theta(theta), a(omega), T): by (q, u) through all three
    const Dual rate = -laws::cc_velocity(g.inverse, act[i], laws::generator_torque_angle(g, x.theta),
                                         laws::differential_activation(g.f.tv.p, x.omega), torque);
    add_joint_row(g, rate, 1.0, i, nj, drate_dq, drate_du);
    // and by theta_cc through T alone
    const Dual rate_cc = -laws::cc_velocity(g.inverse, act[i], constant(laws::generator_torque_angle(g, x.theta.value())),
                                            constant(laws::differential_activation(g.f.tv.p, x.omega.value())),
                                            Dual(g.sec_stiffness * (x.theta.value() - theta_cc[i]), 4, 0));
    drate_dcc[i] = -g.sec_stiffness * rate_cc.derivatives()[0];
  }
}

void passive_moments_riener_edrich1999_derivative(double ankle_pf_rad, double knee_flex_rad, double hip_flex_rad,
                                                  double* moment, double* dmoment) noexcept {
  constexpr double deg = 180.0 / laws::kPi;
  const Dual a = deg * variable(ankle_pf_rad, 0), k = deg * variable(knee_flex_rad, 1),
             h = deg * variable(hip_flex_rad, 2);
  const Dual m[3] = {laws::passive_ankle(a, k), laws::passive_knee(a, k, h), laws::passive_hip(k, h)};
  for (int i = 0; i < 3; ++i) {
    moment[i] = m[i].value();
    for (int j = 0; j < 3; ++j) dmoment[3 * i + j] = m[i].derivatives()[j];
  }
}

double passive_mtp_moment_allen2010_slope(double d, MtpPassiveSide side) noexcept {
  // inferior: M = P(pi - d), dM/dd = -P'(pi - d); superior: M = -P(pi + d), dM/dd = -P'(pi + d)
  const double theta = side == MtpPassiveSide::inferior ? laws::kPi - d : laws::kPi + d;
  return -laws::passive_mtp(variable(theta, 0)).derivatives()[0];
}

}  // namespace kanegen::biomech
