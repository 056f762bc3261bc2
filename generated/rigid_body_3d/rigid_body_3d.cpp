// generated from models/rigid_body_3d/rigid_body_3d.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/rigid_body_3d/rigid_body_3d.toml -o DIR (the build does this when the model changes).
//
// model rigid_body_3d: asymmetric rigid body on a spherical joint at its mass centre, no gravity, no loads
//   M(q, p) u' = F(t, q, u, r, p),  q' = G(q, u, t, p)
//   q (3): q1 q2 q3
//   u (3): u1 u2 u3
//   r (0):
//   p (4): m I1 I2 I3
//   y (8): omega_x omega_y omega_z kinetic_energy energy H_x H_y H_z
// source hash: 836f16aa917fc37e

#include <cmath>

#include "kanegen/model_abi.h"

namespace {

// M (nu*nu, row-major) and F (nu)
void mass_matrix_forcing(double t, const double* kg_q, const double* kg_u, const double* kg_r,
                         const double* kg_p, double* kg_M, double* kg_F) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_r; (void)kg_p;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double kg_v_I1 = kg_p[1];
  const double kg_v_I2 = kg_p[2];
  const double kg_v_I3 = kg_p[3];
  const double z0 = std::sin(q3);
  const double z1 = std::cos(q1);
  const double z2 = std::cos(q3);
  const double z3 = std::sin(q1);
  const double z4 = std::sin(q2);
  const double z5 = z3*z4;
  const double z6 = z0*z1 + z2*z5;
  const double z7 = std::cos(q2);
  const double z8 = z2*z7;
  const double z9 = z3*z7;
  const double z10 = z0*z5 - z2*z1;
  const double z11 = z0*z7;
  const double z12 = z6*z8*kg_v_I1 - z4*kg_v_I3*z9 + z10*z11*kg_v_I2;
  const double z13 = z2/z7;
  const double z14 = z13*z7;
  const double z15 = z0*z0 + z14*z2;
  const double z16 = z4*z13 - z4*z2/z7;
  const double z17 = z0*z2;
  const double z18 = z17 - z0*z14;
  const double z19 = z8*z15 + z16*z4 - z11*z18;
  const double z20 = z10*z10*kg_v_I2 + kg_v_I3*z9*z9 + z6*z6*kg_v_I1;
  const double z21 = z6*z15 - z16*z9 - z10*z18;
  const double z22 = z4*z1;
  const double z23 = z3*z0 - z2*z22;
  const double z24 = z0*z22 + z3*z2;
  const double z25 = z7*z1;
  const double z26 = z23*z15 + z24*z18 + z16*z25;
  const double z27 = z6*z23*kg_v_I1 - z10*z24*kg_v_I2 - kg_v_I3*z25*z9;
  const double z28 = z12*z19 + z20*z21 + z26*z27;
  const double z29 = z23*z23*kg_v_I1 + z24*z24*kg_v_I2 + kg_v_I3*z25*z25;
  const double z30 = z4*kg_v_I3*z25 - z11*z24*kg_v_I2 + z23*z8*kg_v_I1;
  const double z31 = z29*z26 + z30*z19 + z27*z21;
  const double z32 = z11*z11*kg_v_I2 + z4*z4*kg_v_I3 + z8*z8*kg_v_I1;
  const double z33 = z19*z32 + z12*z21 + z30*z26;
  kg_M[0] = z28*z21 + z26*z31 + z33*z19;
  const double z34 = z0/z7;
  const double z35 = z34*z4 - z0*z4/z7;
  const double z36 = z34*z7;
  const double z37 = z17 - z2*z36;
  const double z38 = z2*z2 + z0*z36;
  const double z39 = z35*z9 + z37*z6 - z10*z38;
  const double z40 = z37*z8 - z11*z38 - z4*z35;
  const double z41 = z25*z35 - z24*z38 - z37*z23;
  kg_M[3] = z28*z39 + z33*z40 - z41*z31;
  const double z42 = z30*z41 - z40*z32 - z12*z39;
  const double z43 = z12*z40 + z20*z39 - z41*z27;
  const double z44 = z27*z39 - z41*z29 + z30*z40;
  kg_M[4] = -(z42*z40 - z43*z39 + z44*z41);
  kg_M[6] = -(z28*z9 - z33*z4 - z31*z25);
  kg_M[7] = -(z4*z42 - z44*z25 + z43*z9);
  kg_M[8] = (z20*z9 - z27*z25 - z12*z4)*z9 + (z29*z25 + z30*z4 - z27*z9)*z25 + z4*(z4*z32 - z12*z9 + z30*z25);
  const double z45 = u1*z0 + z2*u2;
  const double z46 = u1*z2/z7 - z0*u2/z7;
  const double z47 = z7*z46;
  const double z48 = z0*z45 + z2*z47;
  const double z49 = z0*z4*u2/z7;
  const double z50 = u1*z4*z2/z7;
  const double z51 = u3 + z49 - z50 + z4*z46;
  const double z52 = z0*z0*z4/(z7*z7) - z4*z2*z2/(z7*z7);
  const double z53 = u1*(u3*z0/z7 + z52*u2 - 2.0*u1*z0*z4*z2/(z7*z7)) + u2*(u3*z2/z7 + 2.0*z0*z4*z2*u2/(z7*z7) + u1*z52);
  const double z54 = z4*z45*z46 + z7*z53;
  const double z55 = u1*(u1*z4*z2*z2/z7 - z0*z4*z2*u2/z7 - u3*z2) + u2*(z0*z0*z4*u2/z7 + u3*z0 - u1*z0*z4*z2/z7);
  const double z56 = u3 + z49 - z50;
  const double z57 = kg_v_I3*z48*z51 - kg_v_I1*z48*z51 - (z54*z0 - z55*z2 - z56*z48)*kg_v_I2;
  const double z58 = z2*z45 - z0*z47;
  const double z59 = z0*z4*z4*z2/(z7*z7);
  const double z60 = z2 + z4*z4*z2/(z7*z7);
  const double z61 = z0 + z0*z4*z4/(z7*z7);
  const double z62 = kg_v_I1*z58*z48 - kg_v_I2*z58*z48 + (u1*(u1*(z59 + z0*z60) - u3*z0*z4/z7 - (z0*z0*z4*z4/(z7*z7) - z2*z60)*u2) - (z45*z7*z46 - z4*z53) - (u3*z4*z2/z7 + u2*(z59 + z2*z61) + u1*(z0*z61 - z4*z4*z2*z2/(z7*z7)))*u2)*kg_v_I3;
  const double z63 = kg_v_I2*z58*z51 + (z55*z0 + z54*z2 - z56*z58)*kg_v_I1 - z58*kg_v_I3*z51;
  const double z64 = z57*z10 + z62*z9 - z6*z63;
  const double z65 = z4*z62 + z8*z63 - z57*z11;
  const double z66 = z62*z25 + z57*z24 + z23*z63;
  kg_F[0] = -(z64*z21 - z19*z65 - z66*z26);
  kg_F[1] = z65*z40 - z64*z39 - z66*z41;
  kg_F[2] = z66*z25 + z4*z65 + z64*z9;
  kg_M[1] = kg_M[3];
  kg_M[2] = kg_M[6];
  kg_M[5] = kg_M[7];
}

// M (nu*nu, row-major): mass_matrix_forcing at u = 0, r = 0, F discarded
void mass_matrix(double t, const double* kg_q, const double* kg_p, double* kg_M) {
  const double kg_zero[3] = {0.0};
  double kg_F[3];
  mass_matrix_forcing(t, kg_q, kg_zero, kg_zero, kg_p, kg_M, kg_F);
}

// qdot (nq) = G(q, u, t, p)
void kinematics(double t, const double* kg_q, const double* kg_u, const double* kg_p, double* kg_qdot) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_p;
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double z0 = std::cos(q3);
  const double z1 = std::sin(q3);
  const double z2 = u1*z0 - z1*u2;
  const double z3 = std::cos(q2);
  kg_qdot[0] = z2/z3;
  kg_qdot[1] = u1*z1 + z0*u2;
  kg_qdot[2] = u3 - std::sin(q2)*z2/z3;
}

// solve M x = b in place (x (nu) holds b), unrolled Cholesky; 1 when M is not positive definite
int solve_mass_matrix(const double* kg_M, double* kg_x) {
  // 3 x 3 in minimum-degree order, 3 of 3 entries below the diagonal non-zero after fill-in
  const double d0 = kg_M[0];
  if (!(d0 > 0.0)) return 1;
  const double v0 = 1.0/std::sqrt(d0);
  const double l1_0 = (kg_M[3])*v0;
  const double l2_0 = (kg_M[6])*v0;
  const double d1 = kg_M[4] - l1_0*l1_0;
  if (!(d1 > 0.0)) return 1;
  const double v1 = 1.0/std::sqrt(d1);
  const double l2_1 = (kg_M[7] - l2_0*l1_0)*v1;
  const double d2 = kg_M[8] - (l2_0*l2_0 + l2_1*l2_1);
  if (!(d2 > 0.0)) return 1;
  const double v2 = 1.0/std::sqrt(d2);
  const double y0 = (kg_x[0])*v0;
  const double y1 = (kg_x[1] - l1_0*y0)*v1;
  const double y2 = (kg_x[2] - (l2_0*y0 + l2_1*y1))*v2;
  const double w2 = (y2)*v2;
  const double w1 = (y1 - l2_1*w2)*v1;
  const double w0 = (y0 - (l1_0*w1 + l2_0*w2))*v0;
  kg_x[0] = w0;
  kg_x[1] = w1;
  kg_x[2] = w2;
  return 0;
}

// y (ny)
void outputs(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
             const double* kg_p, double* kg_y) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double kg_v_I1 = kg_p[1];
  const double kg_v_I2 = kg_p[2];
  const double kg_v_I3 = kg_p[3];
  const double z0 = std::sin(q3);
  const double z1 = std::cos(q1);
  const double z2 = std::cos(q3);
  const double z3 = std::sin(q1);
  const double z4 = std::sin(q2);
  const double z5 = z3*z4;
  const double z6 = z0*z1 + z2*z5;
  const double z7 = u1*z0 + z2*u2;
  const double z8 = std::cos(q2);
  const double z9 = u1*z2/z8 - z0*u2/z8;
  const double z10 = z8*z9;
  const double z11 = z0*z7 + z2*z10;
  const double z12 = u3 + z0*z4*u2/z8 - u1*z4*z2/z8 + z4*z9;
  const double z13 = z3*z8;
  const double z14 = z0*z5 - z2*z1;
  const double z15 = z2*z7 - z0*z10;
  const double z16 = z6*z11 - z12*z13 - z14*z15;
  const double z17 = z4*z1;
  const double z18 = z0*z17 + z3*z2;
  const double z19 = z3*z0 - z2*z17;
  const double z20 = z8*z1;
  const double z21 = z18*z15 + z19*z11 + z20*z12;
  const double z22 = z2*z8;
  const double z23 = z0*z8;
  const double z24 = z4*z12 + z22*z11 - z23*z15;
  kg_y[0] = z6*z16 + z21*z19 + z22*z24;
  kg_y[1] = -(z16*z14 - z21*z18 + z23*z24);
  kg_y[2] = -(z16*z13 - z21*z20 - z4*z24);
  const double z25 = kg_v_I3*z12*z12 + kg_v_I1*z11*z11 + kg_v_I2*z15*z15;
  kg_y[3] = 0.5*z25;
  kg_y[4] = 0.5*z25;
  kg_y[5] = -(z23*kg_v_I2*z15 - z4*kg_v_I3*z12 - z22*kg_v_I1*z11);
  kg_y[6] = -(kg_v_I3*z12*z13 - z6*kg_v_I1*z11 + z14*kg_v_I2*z15);
  kg_y[7] = z19*kg_v_I1*z11 + z18*kg_v_I2*z15 + kg_v_I3*z20*z12;
}

const char* const q_names[] = {"q1", "q2", "q3"};
const char* const u_names[] = {"u1", "u2", "u3"};
const char* const* const input_names = nullptr;
const char* const parameter_names[] = {"m", "I1", "I2", "I3"};
const char* const parameter_units[] = {"kg", "kg m^2", "kg m^2", "kg m^2"};
const char* const output_names[] = {"omega_x", "omega_y", "omega_z", "kinetic_energy", "energy", "H_x", "H_y", "H_z"};
const double parameter_defaults[] = {1, 1, 2, 3};
const double q_initial[] = {0.10000000000000001, 0.20000000000000001, 0.29999999999999999};
const double u_initial[] = {0.10000000000000001, 0.20000000000000001, 2};

const kanegen_model_abi model_abi = {
    KANEGEN_MODEL_ABI_VERSION, "rigid_body_3d", "models/rigid_body_3d/rigid_body_3d.toml", "836f16aa917fc37e",
    3, 3, 0, 4, 8,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 0,
    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,
    0, nullptr,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_rigid_body_3d(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
