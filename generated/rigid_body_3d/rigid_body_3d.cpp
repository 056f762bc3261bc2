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
// source hash: 94a1065e7d881050

#include <cmath>

#include "kanegen/model_abi.h"

namespace {

// M (nu*nu, row-major) and F (nu)
void mass_matrix_forcing(double t, const double* kg_q, const double* kg_u, const double* kg_r,
                         const double* kg_p, double* kg_M, double* kg_F) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_r; (void)kg_p;
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double I1 = kg_p[1];
  const double I2 = kg_p[2];
  const double I3 = kg_p[3];
  const double z0 = std::sin(q3);
  const double z1 = std::cos(q3);
  const double z2 = std::cos(q2);
  const double z3 = z1/z2;
  const double z4 = z3*z2;
  const double z5 = z0*z0 + z4*z1;
  const double z6 = std::sin(q2);
  const double z7 = z6*z3 - z6*z1/z2;
  const double z8 = z0*z1;
  const double z9 = z8 - z0*z4;
  kg_M[0] = I1*z5*z5 + z7*z7*I3 + I2*z9*z9;
  const double z10 = z0/z2;
  const double z11 = z10*z2;
  const double z12 = z8 - z1*z11;
  const double z13 = z1*z1 + z0*z11;
  const double z14 = z10*z6 - z0*z6/z2;
  kg_M[3] = z12*I1*z5 + I2*z13*z9 - z7*I3*z14;
  kg_M[4] = z12*z12*I1 + I3*z14*z14 + I2*z13*z13;
  kg_M[6] = z7*I3;
  kg_M[7] = -I3*z14;
  kg_M[8] = I3;
  const double z15 = u1*z0 + z1*u2;
  const double z16 = u1*z1/z2 - z0*u2/z2;
  const double z17 = z2*z16;
  const double z18 = z1*z15 - z0*z17;
  const double z19 = z0*z6*u2/z2;
  const double z20 = u1*z6*z1/z2;
  const double z21 = u3 + z19 - z20 + z6*z16;
  const double z22 = u1*(u1*z6*z1*z1/z2 - z0*z6*z1*u2/z2 - u3*z1) + u2*(z0*z0*z6*u2/z2 + u3*z0 - u1*z0*z6*z1/z2);
  const double z23 = z0*z0*z6/(z2*z2) - z6*z1*z1/(z2*z2);
  const double z24 = u1*(u3*z0/z2 + z23*u2 - 2.0*u1*z0*z6*z1/(z2*z2)) + u2*(u3*z1/z2 + 2.0*z0*z6*z1*u2/(z2*z2) + u1*z23);
  const double z25 = z6*z15*z16 + z2*z24;
  const double z26 = u3 + z19 - z20;
  const double z27 = I2*z18*z21 + (z22*z0 + z25*z1 - z26*z18)*I1 - z18*I3*z21;
  const double z28 = z0*z15 + z1*z17;
  const double z29 = z0*z6*z6*z1/(z2*z2);
  const double z30 = z1 + z6*z6*z1/(z2*z2);
  const double z31 = z0 + z0*z6*z6/(z2*z2);
  const double z32 = I1*z18*z28 - I2*z18*z28 + (u1*(u1*(z29 + z0*z30) - u3*z0*z6/z2 - (z0*z0*z6*z6/(z2*z2) - z1*z30)*u2) - (z15*z2*z16 - z6*z24) - (u3*z6*z1/z2 + u2*(z29 + z1*z31) + u1*(z0*z31 - z6*z6*z1*z1/(z2*z2)))*u2)*I3;
  const double z33 = I3*z28*z21 - I1*z28*z21 - (z25*z0 - z22*z1 - z26*z28)*I2;
  kg_F[0] = z27*z5 + z7*z32 + z33*z9;
  kg_F[1] = -(z32*z14 - z12*z27 - z33*z13);
  kg_F[2] = z32;
  kg_M[1] = kg_M[3];
  kg_M[2] = kg_M[6];
  kg_M[5] = kg_M[7];
}

// M (nu*nu, row-major)
void mass_matrix(double t, const double* kg_q, const double* kg_p, double* kg_M) {
  (void)t; (void)kg_q; (void)kg_p;
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double I1 = kg_p[1];
  const double I2 = kg_p[2];
  const double I3 = kg_p[3];
  const double z0 = std::sin(q3);
  const double z1 = std::cos(q3);
  const double z2 = std::cos(q2);
  const double z3 = z1/z2;
  const double z4 = z3*z2;
  const double z5 = z0*z0 + z4*z1;
  const double z6 = std::sin(q2);
  const double z7 = z6*z3 - z6*z1/z2;
  const double z8 = z0*z1;
  const double z9 = z8 - z0*z4;
  kg_M[0] = I1*z5*z5 + z7*z7*I3 + I2*z9*z9;
  const double z10 = z0/z2;
  const double z11 = z10*z2;
  const double z12 = z8 - z1*z11;
  const double z13 = z1*z1 + z0*z11;
  const double z14 = z10*z6 - z0*z6/z2;
  kg_M[3] = z12*I1*z5 + I2*z13*z9 - z7*I3*z14;
  kg_M[4] = z12*z12*I1 + I3*z14*z14 + I2*z13*z13;
  kg_M[6] = z7*I3;
  kg_M[7] = -I3*z14;
  kg_M[8] = I3;
  kg_M[1] = kg_M[3];
  kg_M[2] = kg_M[6];
  kg_M[5] = kg_M[7];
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
  const double I1 = kg_p[1];
  const double I2 = kg_p[2];
  const double I3 = kg_p[3];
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
  const double z25 = I3*z12*z12 + I1*z11*z11 + I2*z15*z15;
  kg_y[3] = 0.5*z25;
  kg_y[4] = 0.5*z25;
  kg_y[5] = -(z23*I2*z15 - z4*I3*z12 - z22*I1*z11);
  kg_y[6] = -(I3*z12*z13 - z6*I1*z11 + z14*I2*z15);
  kg_y[7] = z19*I1*z11 + z18*I2*z15 + I3*z20*z12;
}

const char* const q_names[] = {"q1", "q2", "q3"};
const char* const u_names[] = {"u1", "u2", "u3"};
const char* const* const input_names = nullptr;
const char* const parameter_names[] = {"m", "I1", "I2", "I3"};
const char* const parameter_units[] = {"kg", "kg m^2", "kg m^2", "kg m^2"};
const double parameter_defaults[] = {1, 1, 2, 3};
const char* const output_names[] = {"omega_x", "omega_y", "omega_z", "kinetic_energy", "energy", "H_x", "H_y", "H_z"};
const double q_initial[] = {0.10000000000000001, 0.20000000000000001, 0.29999999999999999};
const double u_initial[] = {0.10000000000000001, 0.20000000000000001, 2};

const kanegen_model_abi model_abi = {
    KANEGEN_MODEL_ABI_VERSION, "rigid_body_3d", "models/rigid_body_3d/rigid_body_3d.toml", "94a1065e7d881050",
    3, 3, 0, 4, 8,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 0,
    mass_matrix_forcing, mass_matrix, kinematics, outputs,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_rigid_body_3d(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
