// generated from models/mass_spring_damper/mass_spring_damper.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/mass_spring_damper/mass_spring_damper.toml -o DIR (the build does this when the model changes).
//
// model mass_spring_damper: block on a frictionless rail along x, linear spring-damper to N's origin, external force
//   M(q, p) u' = F(t, q, u, r, p),  q' = G(q, u, t, p)
//   q (1): x
//   u (1): v
//   r (1): F_ext
//   p (4): m k c g
//   y (6): block_x acceleration kinetic_energy gravity_energy spring_energy energy
// source hash: 30aee9ac32d417b1

#include <cmath>

#include "kanegen/model_abi.h"

namespace {

// sign(x): the derivative of |x|
[[maybe_unused]] inline double kg_sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }

// M (nu*nu, row-major) and F (nu)
void mass_matrix_forcing(double t, const double* kg_q, const double* kg_u, const double* kg_r,
                         const double* kg_p, double* kg_M, double* kg_F) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_r; (void)kg_p;
  const double x = kg_q[0];
  const double v = kg_u[0];
  const double F_ext = kg_r[0];
  const double m = kg_p[0];
  const double k = kg_p[1];
  const double c = kg_p[2];
  kg_M[0] = m;
  kg_F[0] = -(x*k + v*c - F_ext);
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
  const double v = kg_u[0];
  kg_qdot[0] = v;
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
  const double x = kg_q[0];
  const double v = kg_u[0];
  const double v_dot = kg_udot[0];
  const double m = kg_p[0];
  const double k = kg_p[1];
  kg_y[0] = x;
  kg_y[1] = v_dot;
  const double z0 = v*v*m;
  kg_y[2] = 0.5*z0;
  kg_y[3] = 0.0;
  const double z1 = x*x*k;
  kg_y[4] = 0.5*z1;
  kg_y[5] = 0.5*(z1 + z0);
}

// dR_dq: columns 0 to 0
void forcing_jacobian_0(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  const double k = kg_p[1];
  kg_dR_dq[0] = -k;
}

// dF_du: columns 0 to 0
void forcing_jacobian_1(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  const double c = kg_p[2];
  kg_dF_du[0] = -c;
}

// dF_dr: columns 0 to 0
void forcing_jacobian_2(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  kg_dF_dr[0] = 1.0;
}

// with R = F - M u': dR/dq (nu*nq), dF/du (nu*nu), dF/dr (nu*nr), row-major
void forcing_jacobian(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  forcing_jacobian_0(t, kg_q, kg_u, kg_udot, kg_r, kg_p, kg_dR_dq, kg_dF_du, kg_dF_dr);
  forcing_jacobian_1(t, kg_q, kg_u, kg_udot, kg_r, kg_p, kg_dR_dq, kg_dF_du, kg_dF_dr);
  forcing_jacobian_2(t, kg_q, kg_u, kg_udot, kg_r, kg_p, kg_dR_dq, kg_dF_du, kg_dF_dr);
}

// dG/dq (nq*nq), dG/du (nq*nu), row-major
void kinematics_jacobian(double t, const double* kg_q, const double* kg_u, const double* kg_p,
                         double* kg_dG_dq, double* kg_dG_du) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_p; (void)kg_dG_dq; (void)kg_dG_du;
  kg_dG_dq[0] = 0.0;
  kg_dG_du[0] = 1.0;
}

const char* const q_names[] = {"x"};
const char* const u_names[] = {"v"};
const char* const input_names[] = {"F_ext"};
const char* const parameter_names[] = {"m", "k", "c", "g"};
const char* const parameter_units[] = {"kg", "N/m", "N s/m", "m/s^2"};
const char* const output_names[] = {"block_x", "acceleration", "kinetic_energy", "gravity_energy", "spring_energy", "energy"};
const double parameter_defaults[] = {2, 50, 0.5, 9.8100000000000005};
const double q_initial[] = {0.10000000000000001};
const double u_initial[] = {0};

const kanegen_model_abi model_abi = {
    KANEGEN_MODEL_ABI_VERSION, "mass_spring_damper", "models/mass_spring_damper/mass_spring_damper.toml", "30aee9ac32d417b1",
    1, 1, 1, 4, 6,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 1,
    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,
    0, nullptr,
    forcing_jacobian, kinematics_jacobian,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_mass_spring_damper(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
