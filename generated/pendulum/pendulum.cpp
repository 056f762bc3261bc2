// generated from models/pendulum/pendulum.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/pendulum/pendulum.toml -o DIR (the build does this when the model changes).
//
// model pendulum: point mass m on a massless rod of length l, pinned at N's origin about z
//   M(q, p) u' = F(t, q, u, r, p),  q' = G(q, u, t, p)
//   q (1): q1
//   u (1): u1
//   r (0):
//   p (3): m l g
//   y (5): bob_x bob_y kinetic_energy gravity_energy energy
// source hash: c05f2ad7fd6e1701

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
  const double u1 = kg_u[0];
  const double m = kg_p[0];
  const double l = kg_p[1];
  const double g = kg_p[2];
  const double z0 = std::sin(q1);
  const double z1 = z0*l;
  const double z2 = std::cos(q1);
  const double z3 = l*z2;
  kg_M[0] = (z1*z1 + z3*z3)*m;
  kg_F[0] = z3*((z0*u1*u1*l)*m) - (g*m + (u1*u1*l*z2)*m)*z1;
}

// M (nu*nu, row-major): mass_matrix_forcing at u = 0, r = 0, F discarded
void mass_matrix(double t, const double* kg_q, const double* kg_p, double* kg_M) {
  const double kg_zero[1] = {0.0};
  double kg_F[1];
  mass_matrix_forcing(t, kg_q, kg_zero, kg_zero, kg_p, kg_M, kg_F);
}

// qdot (nq) = G(q, u, t, p)
void kinematics(double t, const double* kg_q, const double* kg_u, const double* kg_p, double* kg_qdot) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_p;
  const double u1 = kg_u[0];
  kg_qdot[0] = u1;
}

// solve M x = b in place (x (nu) holds b), unrolled L D L^T; 1 when M is not positive definite
int solve_mass_matrix(const double* kg_M, double* kg_x) {
  // 1 x 1 in minimum-degree order, 0 of 0 entries below the diagonal non-zero after fill-in
  const double d0 = kg_M[0];
  if (!(d0 > 0.0)) return 1;
  const double v0 = 1.0/d0;
  const double y0 = kg_x[0];
  const double x0 = y0*v0;
  kg_x[0] = x0;
  return 0;
}

// y (ny)
void outputs(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
             const double* kg_p, double* kg_y) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p;
  const double q1 = kg_q[0];
  const double u1 = kg_u[0];
  const double m = kg_p[0];
  const double l = kg_p[1];
  const double g = kg_p[2];
  const double z0 = std::sin(q1);
  kg_y[0] = z0*l;
  const double z1 = std::cos(q1);
  const double z2 = l*z1;
  kg_y[1] = -z2;
  const double z3 = u1*l*z1;
  const double z4 = z0*u1*l;
  const double z5 = (z3*z3 + z4*z4)*m;
  kg_y[2] = 0.5*z5;
  const double z6 = g*z2*m;
  kg_y[3] = -z6;
  kg_y[4] = 0.5*(z5 - 2.0*z6);
}

// dR_dq: columns 0 to 0
void forcing_jacobian_0(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  const double q1 = kg_q[0];
  const double u1 = kg_u[0];
  const double u1_dot = kg_udot[0];
  const double m = kg_p[0];
  const double l = kg_p[1];
  const double g = kg_p[2];
  const double z0 = std::sin(q1);
  const double z1 = u1*u1*l;
  const double z2 = z0*l;
  const double z3 = std::cos(q1);
  const double z4 = l*z3;
  kg_dR_dq[0] = ((z0*z1)*m)*z2 - z2*((z0*u1*u1*l)*m) - (g*m + (u1*u1*l*z3)*m)*z4 + z4*((z1*z3)*m) + 2.0*((z4*m)*z2 - (z2*m)*z4)*u1_dot;
}

// dF_du: columns 0 to 0
void forcing_jacobian_1(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  const double q1 = kg_q[0];
  const double u1 = kg_u[0];
  const double m = kg_p[0];
  const double l = kg_p[1];
  const double z0 = std::sin(q1);
  const double z1 = std::cos(q1);
  kg_dF_du[0] = 2.0*(((z0*u1*l)*m)*(l*z1) - ((u1*l*z1)*m)*(z0*l));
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
  kg_dG_du[0] = 1.0;
}

const char* const q_names[] = {"q1"};
const char* const u_names[] = {"u1"};
const char* const* const input_names = nullptr;
const char* const parameter_names[] = {"m", "l", "g"};
const char* const parameter_units[] = {"kg", "m", "m/s^2"};
const char* const output_names[] = {"bob_x", "bob_y", "kinetic_energy", "gravity_energy", "energy"};
const double parameter_defaults[] = {1, 1, 9.8100000000000005};
const double q_initial[] = {0.5};
const double u_initial[] = {0};

const kanegen_model_abi model_abi = {
    KANEGEN_MODEL_ABI_VERSION, "pendulum", "models/pendulum/pendulum.toml", "c05f2ad7fd6e1701",
    1, 1, 0, 3, 5,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 0,
    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,
    0, nullptr,
    forcing_jacobian, kinematics_jacobian,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_pendulum(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
