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
// source hash: 69131deb2a87ad98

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

// solve M x = b in place (x (nu) holds b), unrolled L D L^T; 1 when M is not positive definite
int solve_mass_matrix(const double* kg_M, double* kg_x) {
  // 3 x 3 in minimum-degree order, 3 of 3 entries below the diagonal non-zero after fill-in
  const double d0 = kg_M[0];
  if (!(d0 > 0.0)) return 1;
  const double v0 = 1.0/d0;
  const double w1_0 = kg_M[3];
  const double l1_0 = w1_0*v0;
  const double w2_0 = kg_M[6];
  const double l2_0 = w2_0*v0;
  const double d1 = kg_M[4] - w1_0*l1_0;
  if (!(d1 > 0.0)) return 1;
  const double v1 = 1.0/d1;
  const double w2_1 = kg_M[7] - w2_0*l1_0;
  const double l2_1 = w2_1*v1;
  const double d2 = kg_M[8] - (w2_0*l2_0 + w2_1*l2_1);
  if (!(d2 > 0.0)) return 1;
  const double v2 = 1.0/d2;
  const double y0 = kg_x[0];
  const double y1 = kg_x[1] - l1_0*y0;
  const double y2 = kg_x[2] - (l2_0*y0 + l2_1*y1);
  const double x2 = y2*v2;
  const double x1 = y1*v1 - l2_1*x2;
  const double x0 = y0*v0 - (l1_0*x1 + l2_0*x2);
  kg_x[0] = x0;
  kg_x[1] = x1;
  kg_x[2] = x2;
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

// dR_dq: columns 0 to 2
void forcing_jacobian_0(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double u1_dot = kg_udot[0];
  const double u2_dot = kg_udot[1];
  const double u3_dot = kg_udot[2];
  const double kg_v_I1 = kg_p[1];
  const double kg_v_I2 = kg_p[2];
  const double kg_v_I3 = kg_p[3];
  const double z0 = std::cos(q3);
  const double z1 = std::cos(q2);
  const double z2 = z0*z1;
  const double z3 = std::sin(q3);
  const double z4 = z3*z3;
  const double z5 = z0/z1;
  const double z6 = z5*z1;
  const double z7 = z6*z0;
  const double z8 = z4 + z7;
  const double z9 = std::sin(q2);
  const double z10 = z9*z5;
  const double z11 = z9*z0/z1;
  const double z12 = z10 - z11;
  const double z13 = z12*z9;
  const double z14 = z3*z1;
  const double z15 = z3*z0;
  const double z16 = z3*z6;
  const double z17 = z15 - z16;
  const double z18 = z2*z8 + z13 - z14*z17;
  const double z19 = z9*kg_v_I3;
  const double z20 = std::sin(q1);
  const double z21 = z20*z1;
  const double z22 = std::cos(q1);
  const double z23 = z20*z9;
  const double z24 = z3*z22 + z0*z23;
  const double z25 = z2*kg_v_I1;
  const double z26 = z3*z23 - z0*z22;
  const double z27 = z14*kg_v_I2;
  const double z28 = z19*z21 - z24*z25 - z26*z27;
  const double z29 = z9*z22;
  const double z30 = z20*z3 - z0*z29;
  const double z31 = z30*kg_v_I1;
  const double z32 = z3*z29 + z20*z0;
  const double z33 = z32*kg_v_I2;
  const double z34 = z1*z22;
  const double z35 = kg_v_I3*z34;
  const double z36 = z24*z31 - z26*z33 - z35*z21;
  const double z37 = z12*z34;
  const double z38 = z30*z8 + z32*z17 + z37;
  const double z39 = z30*z30*kg_v_I1 + z32*z32*kg_v_I2 + kg_v_I3*z34*z34;
  const double z40 = z12*z21;
  const double z41 = z24*z8 - z40 - z26*z17;
  const double z42 = z24*kg_v_I1;
  const double z43 = kg_v_I3*z21;
  const double z44 = z26*kg_v_I2;
  const double z45 = z30*z31 + z35*z34 - z24*z42 - z43*z21 + z32*z33 - z44*z26;
  const double z46 = z24*z30*kg_v_I1 - z26*z32*kg_v_I2 - kg_v_I3*z34*z21;
  const double z47 = z38*z46;
  const double z48 = z18*z28 - 2.0*z36*z38 - z39*z41 + z45*z41 + z47;
  const double z49 = z46*z41;
  const double z50 = z32*z27 - z19*z34 - z30*z25;
  const double z51 = z26*z26*kg_v_I2 + kg_v_I3*z21*z21 + z24*z24*kg_v_I1;
  const double z52 = z43*z34 + z44*z32 - z30*z42;
  const double z53 = z45*z38 - z49 - z18*z50 + z51*z38 - 2.0*z52*z41;
  const double z54 = z24*z2*kg_v_I1 - z9*kg_v_I3*z21 + z26*z14*kg_v_I2;
  const double z55 = z54*z18 + z51*z41 + z47;
  const double z56 = z9*kg_v_I3*z34 - z14*z32*kg_v_I2 + z30*z2*kg_v_I1;
  const double z57 = z39*z38 + z56*z18 + z49;
  const double z58 = z50*z41 - z54*z38 + z56*z41 - z38*z28;
  const double z59 = z48*z34 - z53*z21 + z55*z34 + z57*z21 - z9*z58;
  const double z60 = z3/z1;
  const double z61 = z60*z9;
  const double z62 = z3*z9/z1;
  const double z63 = z61 - z62;
  const double z64 = z34*z63;
  const double z65 = z0*z0;
  const double z66 = z60*z1;
  const double z67 = z3*z66;
  const double z68 = z65 + z67;
  const double z69 = z0*z66;
  const double z70 = z15 - z69;
  const double z71 = z64 - z32*z68 - z70*z30;
  const double z72 = z63*z21;
  const double z73 = z72 + z70*z24 - z26*z68;
  const double z74 = z9*z63;
  const double z75 = z70*z2 - z14*z68 - z74;
  const double z76 = z55*z71 + z48*z71 + z57*z73 - z53*z73 + z75*z58;
  kg_dR_dq[0] = z59*u3_dot + (z41*z53 + z48*z38 - z18*z58 + z55*z38 - z57*z41)*u1_dot - z76*u2_dot;
  const double z77 = z9*z0/(z1*z1);
  const double z78 = z77*z1 - z10;
  const double z79 = z3*z78;
  const double z80 = z9*z9*z0/(z1*z1);
  const double z81 = z0 - (z6 + z77*z9) + z80;
  const double z82 = z3*z9;
  const double z83 = z0*z78;
  const double z84 = z9*z0;
  const double z85 = z14*z79 - z9*z81 + z82*z17 + z83*z2 + z12*z1 - z84*z8;
  const double z86 = u1*z3 + z0*u2;
  const double z87 = z0*z86;
  const double z88 = u1*z0/z1 - z3*u2/z1;
  const double z89 = z1*z88;
  const double z90 = z3*z89;
  const double z91 = z87 - z90;
  const double z92 = z3*z86;
  const double z93 = z0*z89;
  const double z94 = z92 + z93;
  const double z95 = z3*z9*z9*z0/(z1*z1);
  const double z96 = z0 + z80;
  const double z97 = z3*z96;
  const double z98 = u3*z3*z9/z1;
  const double z99 = z3*z3*z9*z9/(z1*z1);
  const double z100 = z0*z96;
  const double z101 = z86*z1*z88;
  const double z102 = u3*z3/z1;
  const double z103 = z3*z3*z9/(z1*z1) - z9*z0*z0/(z1*z1);
  const double z104 = u1*z3*z9*z0/(z1*z1);
  const double z105 = u3*z0/z1;
  const double z106 = z3*z9*z0*u2/(z1*z1);
  const double z107 = u1*(z102 + z103*u2 - 2.0*z104) + u2*(z105 + 2.0*z106 + u1*z103);
  const double z108 = z9*z107;
  const double z109 = u3*z9*z0/z1;
  const double z110 = z3*z9*z9/(z1*z1);
  const double z111 = z3 + z110;
  const double z112 = z0*z111;
  const double z113 = z3*z111;
  const double z114 = z9*z9*z0*z0/(z1*z1);
  const double z115 = kg_v_I1*z91*z94 - kg_v_I2*z91*z94 + (u1*(u1*(z95 + z97) - z98 - (z99 - z100)*u2) - (z101 - z108) - (z109 + u2*(z95 + z112) + u1*(z113 - z114))*u2)*kg_v_I3;
  const double z116 = z3*z9*u2/z1;
  const double z117 = u1*z9*z0/z1;
  const double z118 = z9*z88;
  const double z119 = u3 + z116 - z117 + z118;
  const double z120 = u1*z9*z0*z0/z1;
  const double z121 = z3*z9*z0*u2/z1;
  const double z122 = u3*z0;
  const double z123 = z3*z3*z9*u2/z1;
  const double z124 = u3*z3;
  const double z125 = u1*z3*z9*z0/z1;
  const double z126 = u1*(z120 - z121 - z122) + u2*(z123 + z124 - z125);
  const double z127 = z126*z3;
  const double z128 = z9*z86*z88;
  const double z129 = z1*z107;
  const double z130 = z128 + z129;
  const double z131 = z130*z0;
  const double z132 = u3 + z116 - z117;
  const double z133 = z132*z91;
  const double z134 = kg_v_I2*z91*z119 + (z127 + z131 - z133)*kg_v_I1 - z91*kg_v_I3*z119;
  const double z135 = z130*z3;
  const double z136 = z126*z0;
  const double z137 = z132*z94;
  const double z138 = kg_v_I3*z94*z119 - kg_v_I1*z94*z119 - (z135 - z136 - z137)*kg_v_I2;
  const double z139 = z9*z115 + z2*z134 - z138*z14;
  const double z140 = z0*z34;
  const double z141 = z0*z132;
  const double z142 = u1*z9*z0/(z1*z1) - z3*z9*u2/(z1*z1);
  const double z143 = z142*z1 - z118;
  const double z144 = z3*z9*z9*u2/(z1*z1);
  const double z145 = u1*z0;
  const double z146 = z3*u2;
  const double z147 = u1*z9*z9*z0/(z1*z1);
  const double z148 = z144 - z145 + z146 - z147;
  const double z149 = u1*(u1*z9*z9*z0*z0/(z1*z1) - z3*z9*z9*z0*u2/(z1*z1) + u1*z0*z0 - z3*z0*u2) + u2*(z3*z3*z9*z9*u2/(z1*z1) - u1*z3*z0 + z3*z3*u2 - u1*z3*z9*z9*z0/(z1*z1));
  const double z150 = z9*z9*z0*z0/(z1*z1*z1) - 0.5*z3*z3/z1 - z3*z3*z9*z9/(z1*z1*z1) + 0.5*z0*z0/z1;
  const double z151 = u2*(z3*z0*u2/z1 + 0.5*u3*z9*z0/(z1*z1) + 2.0*z3*z9*z9*z0*u2/(z1*z1*z1) - u1*z150) + 0.5*u1*(u3*z3*z9/(z1*z1) - 2.0*u2*z150 - 2.0*u1*z3*z0/z1 - 4.0*u1*z3*z9*z9*z0/(z1*z1*z1));
  const double z152 = z9*z86;
  const double z153 = z101 + 2.0*z1*z151 + z152*z142 - z108;
  const double z154 = kg_v_I3*z119;
  const double z155 = kg_v_I1*z119 - z154;
  const double z156 = z0*z143;
  const double z157 = kg_v_I1*z94;
  const double z158 = z157 - kg_v_I3*z94;
  const double z159 = z144 + (z89 + z9*z142) - z145 + z146 - z147;
  const double z160 = kg_v_I2*(z141*z143 + z148*z94 + z0*z149 - z3*z153) - z155*z156 - z158*z159;
  const double z161 = z3*z34;
  const double z162 = kg_v_I2*z91;
  const double z163 = z162 - z91*kg_v_I3;
  const double z164 = kg_v_I2*z119 - z154;
  const double z165 = z3*z143;
  const double z166 = z3*z132;
  const double z167 = z159*z163 - z164*z165 + (z166*z143 + z0*z153 - z148*z91 + z3*z149)*kg_v_I1;
  const double z168 = z157 - kg_v_I2*z94;
  const double z169 = z162 - kg_v_I1*z91;
  const double z170 = z9*z9*z9*z0/(z1*z1*z1) + z11;
  const double z171 = z3*z9*z9*z9*z0/(z1*z1*z1);
  const double z172 = z3*z9*z0/z1;
  const double z173 = z86*z1;
  const double z174 = z3*z9*z9*z9/(z1*z1*z1) + z62;
  const double z175 = z168*z165 + z156*z169 + (u1*(u3*z3*z9*z9/(z1*z1) - 2.0*u1*(z3*z170 + z171 + z172) + z124 + 2.0*u2*(z3*z3*z9*z9*z9/(z1*z1*z1) - z0*z170 + z3*z3*z9/z1)) - (z128 + z129 - z173*z142 + 2.0*z9*z151) + (z122 + u3*z9*z9*z0/(z1*z1) - 2.0*u1*(z9*z9*z9*z0*z0/(z1*z1*z1) - z3*z174 + z9*z0*z0/z1) + 2.0*u2*(z0*z174 + z171 + z172))*u2)*kg_v_I3;
  const double z176 = z140*z134 - z32*z160 + z29*z115 - z138*z161 - z30*z167 + z175*z34;
  const double z177 = z0*z21;
  const double z178 = z3*z21;
  const double z179 = z175*z21 - z26*z160 + z177*z134 + z115*z23 + z24*z167 - z138*z178;
  const double z180 = z115*z34 + z138*z32 + z30*z134;
  const double z181 = z140*z8 - z30*z83 + z32*z79 - z161*z17 + z12*z29 + z81*z34;
  const double z182 = z14*z14*kg_v_I2 + z9*z9*kg_v_I3 + z2*z2*kg_v_I1;
  const double z183 = z18*z182 + z54*z41 + z56*z38;
  const double z184 = z24*z83 + z177*z8 - z178*z17 + z12*z23 + z26*z79 + z81*z21;
  const double z185 = z140*z31 - z161*z33 + z29*z35;
  const double z186 = z161*z27 + z31*z84 - z35*z1 + z29*z19 + z140*z25 - z82*z33;
  const double z187 = z43*z29 - z44*z161 + z35*z23 + z177*z31 - z140*z42 - z178*z33;
  const double z188 = z184*z46 + z56*z85 - 2.0*z185*z38 - z186*z18 + z187*z41 - z39*z181;
  const double z189 = z19*z1 - z27*z82 - z25*z84;
  const double z190 = z43*z1 - z178*z27 - z19*z23 - z177*z25 + z84*z42 + z44*z82;
  const double z191 = z189*z18 - 0.5*z190*z41 + 0.5*z85*z182 + 0.5*z54*z184 - 0.5*z56*z181 - 0.5*z186*z38;
  const double z192 = z43*z23 - z177*z42 - z178*z44;
  const double z193 = z38*z187 + z51*z184 - z46*z181 - z18*z190 - 2.0*z192*z41 + z54*z85;
  const double z194 = z183*z1 + z55*z23 + z188*z34 + 2.0*z9*z191 - z57*z29 - z193*z21;
  const double z195 = z138*z26 + z115*z21 - z24*z134;
  const double z196 = z2*z167 + z115*z1 - z9*z175 - z84*z134 + z138*z82 - z14*z160;
  const double z197 = z3*z9/(z1*z1);
  const double z198 = z197*z1 - z61;
  const double z199 = z198*z0;
  const double z200 = z3*z198;
  const double z201 = z3 + z110 - (z66 + z9*z197);
  const double z202 = z24*z199 + z178*z68 - z70*z177 + z26*z200 + z201*z21 + z63*z23;
  const double z203 = z29*z63 + z201*z34 + z32*z200 + z161*z68 - z70*z140 - z30*z199;
  const double z204 = z1*z63 - z9*z201 + z70*z84 + z14*z200 - z68*z82 + z199*z2;
  const double z205 = z188*z71 + z55*z202 - z57*z203 - z193*z73 + z204*z183 - 2.0*z75*z191;
  kg_dR_dq[1] = z85*z139 - z38*z176 + z179*z41 - z180*z181 - z194*u3_dot - 2.0*u1_dot*(z18*z191 - 0.5*z57*z181 + 0.5*z183*z85 + 0.5*z193*z41 + 0.5*z55*z184 + 0.5*z188*z38) - z184*z195 + z196*z18 + z205*u2_dot;
  const double z206 = z65 + z67 - z4 - z7;
  const double z207 = z15 - 0.5*z16 - 0.5*z69;
  const double z208 = z206*z14 - 2.0*z207*z2 + z2*z17 + z74 + z14*z8;
  const double z209 = z30*z27 + z32*z25 - z14*z31 - z2*z33;
  const double z210 = z32*z31 - z30*z33;
  const double z211 = z72 - z26*z206 - z26*z8 + 2.0*z24*z207 - z24*z17;
  const double z212 = z44*z30 - z24*z33 - z26*z31 + z32*z42;
  const double z213 = z206*z32 - z64 + z32*z8 - z30*z17 + 2.0*z30*z207;
  const double z214 = z56*z208 - z209*z18 - 2.0*z210*z38 - z46*z211 - z41*z212 - z39*z213;
  const double z215 = z26*z25 - z24*z27 + z14*z42 - z44*z2;
  const double z216 = z44*z24 - z26*z42;
  const double z217 = z18*z215 - z46*z213 - z51*z211 - z38*z212 - 2.0*z216*z41 + z54*z208;
  const double z218 = z30*z68 - z30*z206 + 2.0*z32*z207 - z70*z32 + z37;
  const double z219 = z14*z25 - z2*z27;
  const double z220 = z56*z213 - 2.0*z219*z18 - z215*z41 + z209*z38 + z54*z211 - z208*z182;
  const double z221 = z24*z206 - z70*z26 + z40 - z24*z68 + 2.0*z26*z207;
  const double z222 = z13 - 2.0*z14*z207 - z206*z2 + z2*z68 + z70*z14;
  const double z223 = z71*z214 - z217*z73 - z57*z218 + z220*z75 + z221*z55 - z183*z222;
  const double z224 = u1*z3/z1 + z0*u2/z1;
  const double z225 = u2*(z3*z3*z9*u2/(z1*z1) + 0.5*z102 - z9*z0*z0*u2/(z1*z1) - 2.0*z104) - 0.5*u1*(z105 + 4.0*z106 + 2.0*u1*z3*z3*z9/(z1*z1) - 2.0*u1*z9*z0*z0/(z1*z1));
  const double z226 = z145 - z146;
  const double z227 = z99 + z113 - z114 - z100;
  const double z228 = z95 + 0.5*z97 + 0.5*z112;
  const double z229 = z224*z1;
  const double z230 = z92 - z0*z226 + z93 - z3*z229;
  const double z231 = z87 - z0*z229 - z90 + z3*z226;
  const double z232 = kg_v_I3*(z173*z224 - 2.0*z225*z9 - z226*z1*z88 + (u2*z227 + z98 - 2.0*u1*z228)*u2 - u1*(z109 + u1*z227 + 2.0*u2*z228)) - z168*z230 - z231*z169;
  const double z233 = z9*z226*z88 - z224*z152 - 2.0*z225*z1;
  const double z234 = z9*z0*u2/z1;
  const double z235 = u1*z3*z9/z1;
  const double z236 = z234 + z235;
  const double z237 = u1*(z9*z0*z0*u2/z1 - z123 - z124 + 2.0*z125) + (z120 - 2.0*z121 - z122 - u1*z3*z3*z9/z1)*u2;
  const double z238 = z234 + z235 - z9*z224;
  const double z239 = kg_v_I2*(z226*z166 - z127 - z131 - z3*z233 - z141*z229 + z133 + z236*z94 - z0*z237) - z238*z158 - z155*z231;
  const double z240 = z238*z163 - z164*z230 - (z91*z236 + z226*z141 + z229*z166 + z135 - z136 + z3*z237 - z0*z233 - z137)*kg_v_I1;
  const double z241 = z9*z232 - z14*z239 + z240*z2 - z14*z134 - z138*z2;
  const double z242 = z240*z24 - z26*z134 - z26*z239 - z138*z24 - z232*z21;
  const double z243 = z232*z34 + z32*z134 - z138*z30 + z240*z30 + z32*z239;
  const double z244 = z214*z34 - z217*z21 - z9*z220;
  kg_dR_dq[2] = -(z223*u2_dot - z18*z241 + z211*z195 - z180*z213 - z41*z242 + (z55*z211 + z18*z220 + z57*z213 - z38*z214 - z217*z41 - z183*z208)*u1_dot + z208*z139 - z243*z38 - z244*u3_dot);
  const double z245 = z71*z46;
  const double z246 = z39*z73 - 2.0*z36*z71 - z45*z73 + z245 - z75*z28;
  const double z247 = z54*z71 + z56*z73 + z71*z28 + z50*z73;
  const double z248 = z46*z73;
  const double z249 = z248 - z71*z39 + z56*z75;
  const double z250 = z54*z75 + z51*z73 - z245;
  const double z251 = z52*z73 + 0.5*z248 + 0.5*z51*z71 + 0.5*z50*z75 + 0.5*z45*z71;
  const double z252 = z34*z246 + z9*z247 - z249*z21 - z34*z250 - 2.0*z251*z21;
  kg_dR_dq[3] = -(z252*u3_dot + (z249*z73 - z71*z246 + 2.0*z251*z73 + z247*z75 + z71*z250)*u2_dot + z76*u1_dot);
  const double z253 = z56*z71 - z75*z182 - z54*z73;
  const double z254 = z71*z187 + z51*z202 - z46*z203 + 2.0*z192*z73 + z54*z204 + z190*z75;
  const double z255 = z186*z71 - z204*z182 + z56*z203 + 2.0*z189*z75 - z190*z73 - z54*z202;
  const double z256 = z71*z185 - 0.5*z186*z75 - 0.5*z202*z46 + 0.5*z187*z73 + 0.5*z39*z203 - 0.5*z56*z204;
  const double z257 = z253*z1 - z250*z23 - z254*z21 + z249*z29 - z255*z9 - 2.0*z256*z34;
  kg_dR_dq[4] = -(z204*z139 - z179*z73 - z71*z176 - z205*u1_dot - z257*u3_dot - z196*z75 - z180*z203 - z202*z195 + (z204*z253 - z202*z250 - z254*z73 + z255*z75 - 2.0*z71*z256 + z249*z203)*u2_dot);
  const double z258 = z51*z221 + 2.0*z216*z73 - z54*z222 - z218*z46 - z71*z212 - z215*z75;
  const double z259 = z56*z222 + z39*z218 + 2.0*z210*z71 - z212*z73 - z221*z46 - z209*z75;
  const double z260 = z54*z221 - z215*z73 - 2.0*z219*z75 - z56*z218 - z209*z71 - z222*z182;
  const double z261 = z258*z21 - z9*z260 + z259*z34;
  kg_dR_dq[5] = -(z243*z71 + z222*z139 + z223*u1_dot - z75*z241 + z180*z218 + (z258*z73 + z222*z253 + z71*z259 - z249*z218 + z260*z75 + z221*z250)*u2_dot + z221*z195 - z242*z73 - u3_dot*z261);
  const double z262 = z46*z34;
  const double z263 = z51*z21 - z262 - z54*z9;
  const double z264 = z46*z21;
  const double z265 = z39*z34 + z56*z9 - z264;
  kg_dR_dq[6] = -(z252*u2_dot - u3_dot*((z39*z21 + z9*z28 + z262 - 2.0*z36*z34 - z45*z21)*z34 - z263*z34 + z9*(z50*z21 + z54*z34 + z56*z21 + z34*z28) - (z51*z34 + z45*z34 - z9*z50 + 2.0*z52*z21 + z264)*z21 + z265*z21) - z59*u1_dot);
  kg_dR_dq[7] = -(z194*u1_dot - z139*z1 - z257*u2_dot - z196*z9 + z176*z34 + z180*z29 + z179*z21 + z195*z23 + ((z9*z182 - z54*z21 + z56*z34)*z1 - z265*z29 + z9*(z1*z182 - z186*z34 + z190*z21 + z54*z23 + 2.0*z9*z189 - z56*z29) - z263*z23 - (z54*z1 - z29*z46 + z187*z34 + z51*z23 + 2.0*z192*z21 - z9*z190)*z21 - (z187*z21 + z186*z9 + z39*z29 - z56*z1 + 2.0*z185*z34 - z46*z23)*z34)*u3_dot);
  kg_dR_dq[8] = u2_dot*z261 + z243*z34 - z242*z21 + z244*u1_dot + 2.0*u3_dot*(z9*(z9*z219 - 0.5*z215*z21 - 0.5*z209*z34) - 0.5*(z9*z209 - z21*z212 + 2.0*z210*z34)*z34 - (z216*z21 + 0.5*z9*z215 - 0.5*z34*z212)*z21) + z9*z241;
}

// dF_du: columns 0 to 2
void forcing_jacobian_1(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
    const double* kg_p, double* kg_dR_dq, double* kg_dF_du, double* kg_dF_dr) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p; (void)kg_dR_dq; (void)kg_dF_du; (void)kg_dF_dr;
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
  const double z1 = std::sin(q2);
  const double z2 = std::cos(q1);
  const double z3 = z1*z2;
  const double z4 = std::sin(q1);
  const double z5 = std::cos(q3);
  const double z6 = z0*z3 + z4*z5;
  const double z7 = std::cos(q2);
  const double z8 = u1*z1*z5*z5/z7 - z0*z1*z5*u2/z7 - 0.5*u3*z5;
  const double z9 = z5/z7;
  const double z10 = z9*z7;
  const double z11 = z0*z1*u2/z7;
  const double z12 = u1*z1*z5/z7;
  const double z13 = u3 + z11 - z12;
  const double z14 = z5*z13;
  const double z15 = u1*z0 + z5*u2;
  const double z16 = z0*z15;
  const double z17 = u1*z5/z7 - z0*u2/z7;
  const double z18 = z7*z17;
  const double z19 = z5*z18;
  const double z20 = z16 + z19;
  const double z21 = z0*z0*z1/(z7*z7) - z1*z5*z5/(z7*z7);
  const double z22 = u3*z0/z7 + 2.0*z21*u2 - 4.0*u1*z0*z1*z5/(z7*z7);
  const double z23 = z1*z15;
  const double z24 = z7*z22 + z9*z23 + z0*z1*z17;
  const double z25 = z0*z13;
  const double z26 = u3 + z11 - z12 + z1*z17;
  const double z27 = kg_v_I3*z26;
  const double z28 = kg_v_I1*z26 - z27;
  const double z29 = z0*z0 + z10*z5;
  const double z30 = z1*z9 - z1*z5/z7;
  const double z31 = kg_v_I1*z20;
  const double z32 = z31 - kg_v_I3*z20;
  const double z33 = kg_v_I2*(z5*z8 + 0.5*z10*z14 - 0.5*z1*z5*z20/z7 - 0.5*z0*z24 + 0.5*z0*z25) - 0.5*z28*z29 - 0.5*z30*z32;
  const double z34 = z4*z0 - z5*z3;
  const double z35 = z5*z15;
  const double z36 = z0*z18;
  const double z37 = z35 - z36;
  const double z38 = kg_v_I2*z37;
  const double z39 = z38 - z37*kg_v_I3;
  const double z40 = kg_v_I2*z26 - z27;
  const double z41 = z0*z5;
  const double z42 = z41 - z0*z10;
  const double z43 = kg_v_I1*(z5*z24 - z0*z14 + z1*z5*z37/z7 + z10*z25 + 2.0*z0*z8) + z30*z39 + z40*z42;
  const double z44 = z38 - kg_v_I1*z37;
  const double z45 = z0*z1*z1*z5/(z7*z7);
  const double z46 = z5 + z1*z1*z5/(z7*z7);
  const double z47 = z15*z7;
  const double z48 = z0 + z0*z1*z1/(z7*z7);
  const double z49 = z0*z48 - z1*z1*z5*z5/(z7*z7);
  const double z50 = z0*z0*z1*z1/(z7*z7) - z5*z46;
  const double z51 = z31 - kg_v_I2*z20;
  const double z52 = z44*z29 - 2.0*(u1*(z45 + z0*z46) - 0.5*(z0*z7*z17 - z1*z22 + z47*z9) - 0.5*u3*z0*z1/z7 - 0.5*u2*z49 - 0.5*z50*u2)*kg_v_I3 - z51*z42;
  const double z53 = z7*z2;
  const double z54 = z6*z33 + 0.5*z34*z43 - 0.5*z52*z53;
  const double z55 = z34*z29 + z6*z42 + z30*z53;
  const double z56 = z4*z1;
  const double z57 = z0*z56 - z5*z2;
  const double z58 = z0*z2 + z5*z56;
  const double z59 = z4*z7;
  const double z60 = z57*z33 - 0.5*z58*z43 - 0.5*z52*z59;
  const double z61 = z58*z29 - z30*z59 - z57*z42;
  const double z62 = z5*z7;
  const double z63 = z0*z7;
  const double z64 = z1*z52 - z62*z43 + 2.0*z63*z33;
  const double z65 = z62*z29 + z30*z1 - z63*z42;
  kg_dF_du[0] = 2.0*(z54*z55 - z60*z61 - 0.5*z64*z65);
  const double z66 = z0/z7;
  const double z67 = z66*z7;
  const double z68 = z41 - z5*z67;
  const double z69 = z0*z0*z1*u2/z7 + 0.5*u3*z0 - u1*z0*z1*z5/z7;
  const double z70 = u3*z5/z7 + 4.0*z0*z1*z5*u2/(z7*z7) + 2.0*u1*z21;
  const double z71 = z70*z7 + z1*z5*z17 - z66*z23;
  const double z72 = z66*z1 - z0*z1/z7;
  const double z73 = z68*z28 - 2.0*kg_v_I2*(z5*z69 + 0.5*z0*z1*z20/z7 - 0.5*z0*z71 - 0.5*z14*z67 + 0.5*z5*z25) - z32*z72;
  const double z74 = z5*z5 + z0*z67;
  const double z75 = z39*z72 + (z67*z25 - z5*z71 + z0*z1*z37/z7 + z5*z14 - 2.0*z0*z69)*kg_v_I1 - z40*z74;
  const double z76 = (z5*z7*z17 - z1*z70 - z66*z47 + u3*z1*z5/z7 + 2.0*u2*(z45 + z5*z48) + u1*z49 + u1*z50)*kg_v_I3 - z51*z74 + z68*z44;
  const double z77 = z6*z73 + z75*z34 + z76*z53;
  const double z78 = z76*z59 + z57*z73 - z75*z58;
  const double z79 = z75*z62 - z63*z73 + z1*z76;
  kg_dF_du[1] = -(z55*z77 - z78*z61 + z65*z79);
  const double z80 = u1*z0/z7 + z5*u2/z7;
  const double z81 = (z1*z5*u2/z7 + u1*z0*z1/z7 - z1*z80)*kg_v_I3;
  const double z82 = z80*z7;
  const double z83 = u1*z5 - z0*u2;
  const double z84 = (z35 - z5*z82 - z36 + z0*z83)*kg_v_I1 - z39;
  const double z85 = kg_v_I2*(z16 - z5*z83 + z19 - z0*z82) - z32;
  const double z86 = z59*z81 - z84*z58 - z57*z85;
  const double z87 = z1*z81 + z84*z62 + z63*z85;
  const double z88 = z84*z34 + z53*z81 - z6*z85;
  kg_dF_du[2] = z86*z61 - z65*z87 - z55*z88;
  const double z89 = z68*z62 - z63*z74 - z1*z72;
  const double z90 = z53*z72 - z6*z74 - z68*z34;
  const double z91 = z72*z59 + z68*z58 - z57*z74;
  kg_dF_du[3] = -(z64*z89 + 2.0*z54*z90 + 2.0*z60*z91);
  kg_dF_du[4] = z90*z77 + z78*z91 - z89*z79;
  kg_dF_du[5] = z86*z91 + z90*z88 - z87*z89;
  kg_dF_du[6] = 2.0*(z54*z53 + z60*z59 - 0.5*z64*z1);
  kg_dF_du[7] = -(z78*z59 + z1*z79 + z77*z53);
  kg_dF_du[8] = -(z86*z59 + z1*z87 + z88*z53);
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
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  kg_dG_dq[0] = 0.0;
  const double z0 = std::sin(q2);
  const double z1 = std::cos(q3);
  const double z2 = u1*z1;
  const double z3 = std::sin(q3);
  const double z4 = z3*u2;
  const double z5 = z2 - z4;
  const double z6 = std::cos(q2);
  kg_dG_dq[1] = z0*z5/(z6*z6);
  const double z7 = u1*z3 + z1*u2;
  kg_dG_dq[2] = -z7/z6;
  kg_dG_dq[3] = 0.0;
  kg_dG_dq[4] = 0.0;
  kg_dG_dq[5] = z5;
  kg_dG_dq[6] = 0.0;
  kg_dG_dq[7] = -(z2 - z4 + z0*z0*z5/(z6*z6));
  kg_dG_dq[8] = z0*z7/z6;
  kg_dG_du[0] = z1/z6;
  kg_dG_du[1] = -z3/z6;
  kg_dG_du[2] = 0.0;
  kg_dG_du[3] = z3;
  kg_dG_du[4] = z1;
  kg_dG_du[5] = 0.0;
  kg_dG_du[6] = -z0*z1/z6;
  kg_dG_du[7] = z3*z0/z6;
  kg_dG_du[8] = 1.0;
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
    KANEGEN_MODEL_ABI_VERSION, "rigid_body_3d", "models/rigid_body_3d/rigid_body_3d.toml", "69131deb2a87ad98",
    3, 3, 0, 4, 8,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 0,
    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,
    0, nullptr,
    forcing_jacobian, kinematics_jacobian,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_rigid_body_3d(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
