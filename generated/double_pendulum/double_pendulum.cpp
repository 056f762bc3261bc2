// generated from models/double_pendulum/double_pendulum.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/double_pendulum/double_pendulum.toml -o DIR (the build does this when the model changes).
//
// model double_pendulum: two point masses on massless rods, absolute angles from the downward vertical
//   M(q, p) u' = F(t, q, u, r, p),  q' = G(q, u, t, p)
//   q (2): q1 q2
//   u (2): u1 u2
//   r (0):
//   p (5): m1 m2 l1 l2 g
//   y (7): bob1_x bob1_y bob2_x bob2_y kinetic_energy gravity_energy energy
// source hash: 4e882680519d7ef5

#include <cmath>

#include "kanegen/model_abi.h"

namespace {

// sign(x): the derivative of |x|
[[maybe_unused]] inline double kg_sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }

// M (nu*nu, row-major) and F (nu)
void mass_matrix_forcing(double t, const double* kg_q, const double* kg_u, const double* kg_r,
                         const double* kg_p, double* kg_M, double* kg_F) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_r; (void)kg_p;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double m1 = kg_p[0];
  const double m2 = kg_p[1];
  const double l1 = kg_p[2];
  const double l2 = kg_p[3];
  const double g = kg_p[4];
  const double z0 = std::sin(q1);
  const double z1 = z0*l1;
  const double z2 = std::cos(q1);
  const double z3 = l1*z2;
  kg_M[0] = (z1*z1 + z3*z3)*m1 + z3*(z3*m2) + (z1*m2)*z1;
  const double z4 = q1 - q2;
  const double z5 = std::cos(-z4);
  const double z6 = std::sin(-z4);
  const double z7 = z0*z5 + z6*z2;
  const double z8 = z7*l2;
  const double z9 = z6*z0 - z5*z2;
  const double z10 = z9*l2;
  kg_M[2] = (z8*m2)*z1 - (z10*m2)*z3;
  kg_M[3] = (z8*z8 + z10*z10)*m2;
  const double z11 = u1*u1*l1*z2;
  const double z12 = g*m2 - m2*(z9*u2*u2*l2 - z11);
  const double z13 = z0*u1*u1*l1;
  const double z14 = (z13 + z7*u2*u2*l2)*m2;
  kg_F[0] = -(z1*(g*m1 + m1*z11) + z1*z12 - (m1*z13)*z3 - z3*z14);
  kg_F[1] = z12*(z1 - (z8 + z1)) + (z3 - z10 - z3)*z14;
  kg_M[1] = kg_M[2];
}

// M (nu*nu, row-major): mass_matrix_forcing at u = 0, r = 0, F discarded
void mass_matrix(double t, const double* kg_q, const double* kg_p, double* kg_M) {
  const double kg_zero[2] = {0.0};
  double kg_F[2];
  mass_matrix_forcing(t, kg_q, kg_zero, kg_zero, kg_p, kg_M, kg_F);
}

// qdot (nq) = G(q, u, t, p)
void kinematics(double t, const double* kg_q, const double* kg_u, const double* kg_p, double* kg_qdot) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_p;
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  kg_qdot[0] = u1;
  kg_qdot[1] = u2;
}

// solve M x = b in place (x (nu) holds b), unrolled L D L^T; 1 when M is not positive definite
int solve_mass_matrix(const double* kg_M, double* kg_x) {
  // 2 x 2 in minimum-degree order, 1 of 1 entries below the diagonal non-zero after fill-in
  const double d0 = kg_M[0];
  if (!(d0 > 0.0)) return 1;
  const double v0 = 1.0/d0;
  const double w1_0 = kg_M[2];
  const double l1_0 = w1_0*v0;
  const double d1 = kg_M[3] - w1_0*l1_0;
  if (!(d1 > 0.0)) return 1;
  const double v1 = 1.0/d1;
  const double y0 = kg_x[0];
  const double y1 = kg_x[1] - l1_0*y0;
  const double x1 = y1*v1;
  const double x0 = y0*v0 - l1_0*x1;
  kg_x[0] = x0;
  kg_x[1] = x1;
  return 0;
}

// y (ny)
void outputs(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
             const double* kg_p, double* kg_y) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double m1 = kg_p[0];
  const double m2 = kg_p[1];
  const double l1 = kg_p[2];
  const double l2 = kg_p[3];
  const double g = kg_p[4];
  const double z0 = std::sin(q1);
  const double z1 = z0*l1;
  kg_y[0] = z1;
  const double z2 = std::cos(q1);
  const double z3 = l1*z2;
  kg_y[1] = -z3;
  const double z4 = q1 - q2;
  const double z5 = std::cos(-z4);
  const double z6 = std::sin(-z4);
  const double z7 = z0*z5 + z6*z2;
  kg_y[2] = z7*l2 + z1;
  const double z8 = z6*z0 - z5*z2;
  const double z9 = z3 - z8*l2;
  kg_y[3] = -z9;
  const double z10 = u1*l1*z2;
  const double z11 = z0*u1*l1;
  const double z12 = z11 + z7*u2*l2;
  const double z13 = z10 - z8*u2*l2;
  const double z14 = m1*(z10*z10 + z11*z11) + (z12*z12 + z13*z13)*m2;
  kg_y[4] = 0.5*z14;
  const double z15 = z3*g*m1 + z9*g*m2;
  kg_y[5] = -z15;
  kg_y[6] = 0.5*(z14 - 2.0*z15);
}

// dR_dq: columns 0 to 1
void forcing_jacobian_0(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u1_dot = kg_udot[0];
  const double u2_dot = kg_udot[1];
  const double m1 = kg_p[0];
  const double m2 = kg_p[1];
  const double l1 = kg_p[2];
  const double l2 = kg_p[3];
  const double g = kg_p[4];
  const double z0 = q1 - q2;
  const double z1 = std::sin(-z0);
  const double z2 = std::sin(q1);
  const double z3 = std::cos(-z0);
  const double z4 = std::cos(q1);
  const double z5 = z1*z2 - z3*z4;
  const double z6 = z5*l2;
  const double z7 = z6*m2;
  const double z8 = z2*l1;
  const double z9 = z2*z3 + z1*z4;
  const double z10 = z9*l2;
  const double z11 = z10*m2;
  const double z12 = l1*z4;
  const double z13 = z7*z8 + z11*z12;
  const double z14 = z13*u2_dot;
  const double z15 = u1*u1*l1;
  const double z16 = z2*z15;
  const double z17 = z2*u1*u1*l1;
  const double z18 = u1*u1*l1*z4;
  const double z19 = z15*z4;
  const double z20 = m2*z19;
  const double z21 = z16*m2;
  const double z22 = g*m2 - m2*(z5*u2*u2*l2 - z18);
  const double z23 = (z17 + z9*u2*u2*l2)*m2;
  kg_dR_dq[0] = -(z14 - (z16*m1)*z8 + (m1*z17)*z8 + z12*(g*m1 + m1*z18) + 2.0*((z8*m1)*z12 - z8*(z12*m1))*u1_dot - z20*z12 - z8*z21 + z12*z22 + z8*z23 - z12*(m1*z19));
  const double z24 = u2*u2*l2;
  const double z25 = (z5*z24)*m2;
  const double z26 = (z9*z24)*m2;
  kg_dR_dq[1] = z14 - z12*z25 + z26*z8;
  const double z27 = z12 - z6 - z12;
  const double z28 = z8 - (z10 + z8);
  const double z29 = z13*u1_dot;
  kg_dR_dq[2] = z20*z27 - z21*z28 - z29;
  kg_dR_dq[3] = -2.0*((z7*z10 - z11*z6)*u2_dot - 0.5*z29 - 0.5*(z6*z22 - z26*z28 - z10*z23 - z27*z25));
}

// dF_du: columns 0 to 1
void forcing_jacobian_1(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double m1 = kg_p[0];
  const double m2 = kg_p[1];
  const double l1 = kg_p[2];
  const double l2 = kg_p[3];
  const double z0 = std::sin(q1);
  const double z1 = z0*l1;
  const double z2 = std::cos(q1);
  const double z3 = u1*l1*z2;
  const double z4 = z3*m2;
  const double z5 = z0*u1*l1;
  const double z6 = z5*m2;
  const double z7 = l1*z2;
  kg_dF_du[0] = -2.0*(z1*(z3*m1) + z1*z4 - z6*z7 - z7*(z5*m1));
  const double z8 = q1 - q2;
  const double z9 = std::sin(-z8);
  const double z10 = std::cos(-z8);
  const double z11 = z9*z0 - z10*z2;
  const double z12 = m2*(z11*u2*l2);
  const double z13 = z0*z10 + z9*z2;
  const double z14 = (z13*u2*l2)*m2;
  kg_dF_du[1] = 2.0*(z1*z12 + z14*z7);
  const double z15 = z1 - (z13*l2 + z1);
  const double z16 = z7 - z11*l2 - z7;
  kg_dF_du[2] = 2.0*(z4*z15 + z6*z16);
  kg_dF_du[3] = -2.0*(z12*z15 - z14*z16);
}

// with R = F - M u': dR/dq (nu*nq), dF/du (nu*nu), dF/dr (nu*nr), row-major
void forcing_jacobian(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  forcing_jacobian_0(t, kg_q, kg_u, kg_udot, kg_r, kg_p, kg_dR_dq, kg_dF_du, kg_dF_dr);
  forcing_jacobian_1(t, kg_q, kg_u, kg_udot, kg_r, kg_p, kg_dR_dq, kg_dF_du, kg_dF_dr);
}

// dG/dq (nq*nq), dG/du (nq*nu), row-major
void kinematics_jacobian(double t, const double* kg_q, const double* kg_u, const double* kg_p,
                         double* kg_dG_dq, double* kg_dG_du) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_p; (void)kg_dG_dq; (void)kg_dG_du;
  kg_dG_dq[0] = 0.0;
  kg_dG_dq[1] = 0.0;
  kg_dG_dq[2] = 0.0;
  kg_dG_dq[3] = 0.0;
  kg_dG_du[0] = 1.0;
  kg_dG_du[1] = 0.0;
  kg_dG_du[2] = 0.0;
  kg_dG_du[3] = 1.0;
}

const char* const q_names[] = {"q1", "q2"};
const char* const u_names[] = {"u1", "u2"};
const char* const* const input_names = nullptr;
const char* const parameter_names[] = {"m1", "m2", "l1", "l2", "g"};
const char* const parameter_units[] = {"kg", "kg", "m", "m", "m/s^2"};
const char* const output_names[] = {"bob1_x", "bob1_y", "bob2_x", "bob2_y", "kinetic_energy", "gravity_energy", "energy"};
const double parameter_defaults[] = {1, 0.80000000000000004, 1, 0.69999999999999996, 9.8100000000000005};
const double q_initial[] = {0.5, -0.29999999999999999};
const double u_initial[] = {0, 0};

const kanegen_model_abi model_abi = {
    KANEGEN_MODEL_ABI_VERSION, "double_pendulum", "models/double_pendulum/double_pendulum.toml", "4e882680519d7ef5",
    2, 2, 0, 5, 7,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 0,
    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,
    0, nullptr,
    forcing_jacobian, kinematics_jacobian,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_double_pendulum(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
