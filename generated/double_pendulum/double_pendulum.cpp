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
// source hash: 5013a70866079560

#include <cmath>

#include "kanegen/model_abi.h"

namespace {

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

// solve M x = b in place (x (nu) holds b), unrolled Cholesky; 1 when M is not positive definite
int solve_mass_matrix(const double* kg_M, double* kg_x) {
  // 2 x 2 in minimum-degree order, 1 of 1 entries below the diagonal non-zero after fill-in
  const double d0 = kg_M[0];
  if (!(d0 > 0.0)) return 1;
  const double v0 = 1.0/std::sqrt(d0);
  const double l1_0 = (kg_M[2])*v0;
  const double d1 = kg_M[3] - l1_0*l1_0;
  if (!(d1 > 0.0)) return 1;
  const double v1 = 1.0/std::sqrt(d1);
  const double y0 = (kg_x[0])*v0;
  const double y1 = (kg_x[1] - l1_0*y0)*v1;
  const double w1 = (y1)*v1;
  const double w0 = (y0 - l1_0*w1)*v0;
  kg_x[0] = w0;
  kg_x[1] = w1;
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
    KANEGEN_MODEL_ABI_VERSION, "double_pendulum", "models/double_pendulum/double_pendulum.toml", "5013a70866079560",
    2, 2, 0, 5, 7,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 0,
    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,
    0, nullptr,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_double_pendulum(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
