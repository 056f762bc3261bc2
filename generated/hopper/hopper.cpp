// generated from models/hopper/hopper.toml by kanegen 0.1.0 — do not edit.
// Regenerate with: kanegen generate models/hopper/hopper.toml -o DIR (the build does this when the model changes).
//
// model hopper: planar four-segment single-leg hopper: foot, shank, thigh, trunk; pin ankle, knee, hip
//   M(q, p) u' = F(t, q, u, r, p),  q' = G(q, u, t, p)
//   q (6): q1 q2 q3 q4 q5 q6
//   u (6): u1 u2 u3 u4 u5 u6
//   r (7): Fx_toe Fy_toe Fx_heel Fy_heel T_hip T_knee T_ankle
//   p (12): g m_trunk m_thigh m_shank m_foot l_trunk_cm l_trunk l_thigh l_shank h_ankle l_heel l_toe
//   y (23): toe_x toe_y heel_x heel_y v_toe_x v_toe_y v_heel_x v_heel_y com_x com_y v_com_x v_com_y momentum_x momentum_y grf_x grf_y trunk_angle hip_flexion knee_flexion ankle_plantar_flexion kinetic_energy gravity_energy energy
// source hash: d73b3af55d7236ab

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
  const double q4 = kg_q[3];
  const double q5 = kg_q[4];
  const double q6 = kg_q[5];
  const double u3 = kg_u[2];
  const double u4 = kg_u[3];
  const double u5 = kg_u[4];
  const double u6 = kg_u[5];
  const double Fx_toe = kg_r[0];
  const double Fy_toe = kg_r[1];
  const double Fx_heel = kg_r[2];
  const double Fy_heel = kg_r[3];
  const double T_hip = kg_r[4];
  const double T_knee = kg_r[5];
  const double T_ankle = kg_r[6];
  const double g = kg_p[0];
  const double m_trunk = kg_p[1];
  const double m_thigh = kg_p[2];
  const double m_shank = kg_p[3];
  const double m_foot = kg_p[4];
  const double l_trunk_cm = kg_p[5];
  const double l_trunk = kg_p[6];
  const double l_thigh = kg_p[7];
  const double l_shank = kg_p[8];
  const double h_ankle = kg_p[9];
  const double l_heel = kg_p[10];
  const double l_toe = kg_p[11];
  const double z0 = m_foot + m_shank;
  const double z1 = m_trunk + (m_thigh + z0);
  kg_M[0] = z1;
  kg_M[6] = 0.0;
  kg_M[7] = z1;
  const double z2 = std::cos(q3);
  const double z3 = z2*l_trunk_cm;
  const double z4 = std::cos(q4);
  const double z5 = std::sin(q3);
  const double z6 = std::sin(q4);
  const double z7 = z4*z2 - z5*z6;
  const double z8 = z7*l_thigh;
  const double z9 = z8 - q2;
  const double z10 = z9 + q2;
  const double z11 = std::cos(q5);
  const double z12 = z5*z4 + z2*z6;
  const double z13 = std::sin(q5);
  const double z14 = z7*z11 - z12*z13;
  const double z15 = l_shank*z14;
  const double z16 = z9 + z15;
  const double z17 = z9 - z16;
  const double z18 = std::cos(q6);
  const double z19 = z7*z13 + z12*z11;
  const double z20 = std::sin(q6);
  const double z21 = z14*z18 - z19*z20;
  const double z22 = z21*h_ankle;
  const double z23 = l_toe - l_heel;
  const double z24 = z20*z14 + z19*z18;
  const double z25 = z23*z24;
  const double z26 = z22 - z25;
  const double z27 = z26*m_foot;
  const double z28 = z17*m_foot - 0.5*z27 - 0.433*m_shank*z15;
  const double z29 = m_thigh*z8 + 2.3094688221709005*z0*z10 - 2.3094688221709005*z28;
  kg_M[12] = -(m_trunk*z3 - 0.433*z29);
  const double z30 = z12*l_thigh;
  const double z31 = q1 + z30;
  const double z32 = q1 - z31;
  const double z33 = l_shank*z19;
  const double z34 = z23*z21;
  const double z35 = z24*h_ankle;
  const double z36 = z34 + z35;
  const double z37 = z36*m_foot;
  const double z38 = z33 + z31;
  const double z39 = z38 - z31;
  const double z40 = m_shank*z33 + 1.1547344110854503*z37 + 2.3094688221709005*z39*m_foot;
  const double z41 = m_thigh*z30 - 2.3094688221709005*z0*z32 + z40;
  const double z42 = z5*l_trunk_cm;
  kg_M[13] = 0.433*(z41 - 2.3094688221709005*m_trunk*z42);
  const double z43 = l_toe + l_heel;
  const double z44 = m_foot*z43*z43 + 3.0*m_foot*(z26*z26 + z36*z36);
  const double z45 = z44 + 12.0*(z39*z39 + z17*z17)*m_foot - 12.0*z27*z17 + l_shank*l_shank*m_shank + 12.0*z39*z37 + 2.2498680000000002*(z33*z33 + z15*z15)*m_shank;
  const double z46 = z10*z28 - 0.5*z0*(z10*z10 + z32*z32) - 0.041666666666666664*z45 + 0.433*z32*z40 - 0.093744499999999994*m_thigh*(z30*z30 + z8*z8) - 0.041666666666666664*m_thigh*l_thigh*l_thigh;
  kg_M[14] = m_trunk*(z3*z3 + z42*z42) + 0.083333333333333329*m_trunk*l_trunk*l_trunk - 2.0*z46;
  kg_M[18] = 0.433*z29;
  kg_M[19] = 0.433*z41;
  kg_M[20] = -2.0*z46;
  kg_M[21] = -2.0*z46;
  kg_M[24] = -z28;
  kg_M[25] = 0.433*z40;
  const double z47 = z8*z28 - 0.433*z30*z40 - 0.083333333333333329*z45;
  kg_M[26] = -z47;
  kg_M[27] = -z47;
  kg_M[28] = 0.083333333333333329*z45;
  kg_M[30] = 0.5*z27;
  kg_M[31] = 0.5*z37;
  const double z48 = z44 + 6.0*(z30 + z33)*z37 + 6.0*(z8 + z15)*z27;
  kg_M[32] = 0.083333333333333329*z48;
  kg_M[33] = 0.083333333333333329*z48;
  kg_M[34] = 0.083333333333333329*(z44 + 6.0*z27*z15 + 6.0*z33*z37);
  kg_M[35] = 0.083333333333333329*z44;
  const double z49 = u3 + u4;
  const double z50 = z49*z49*z12*l_thigh;
  const double z51 = z50*m_thigh;
  const double z52 = u5 + z49;
  const double z53 = l_shank*z19*z52*z52;
  const double z54 = m_shank*(z50 + 0.433*z53);
  const double z55 = u6 + z52;
  const double z56 = (z24*h_ankle*z55*z55 + 2.0*(z50 + z53) + z23*z21*z55*z55)*m_foot;
  const double z57 = Fx_heel + 0.5*z56 + Fx_toe;
  const double z58 = z54 + z57;
  const double z59 = (u3*u3*z5*l_trunk_cm)*m_trunk;
  kg_F[0] = 0.433*(z51 + 2.3094688221709005*z58 - 2.3094688221709005*z59);
  const double z60 = z7*z49*z49*l_thigh;
  const double z61 = m_thigh*z60 + 2.3094688221709005*m_thigh*g;
  const double z62 = l_shank*z14*z52*z52;
  const double z63 = m_shank*(z62 + 2.3094688221709005*z60) + 2.3094688221709005*g*m_shank;
  const double z64 = (z23*z24*z55*z55 - z21*h_ankle*z55*z55 - 2.0*(z62 + z60))*m_foot - 2.0*g*m_foot;
  const double z65 = Fy_heel + Fy_toe + 0.5*z64;
  const double z66 = z63 - 2.3094688221709005*z65;
  const double z67 = m_trunk*(u3*u3*z2*l_trunk_cm) - m_trunk*g;
  kg_F[1] = -0.433*(z61 + z66 - 2.3094688221709005*z67);
  const double z68 = Fx_heel*(z22 + z16 + z24*l_heel - z16) + T_ankle + 0.25*z56*(z22 + 2.0*z16 - z25 - 2.0*z16) - Fy_toe*(z38 - (z38 + z35 + z21*l_toe)) - Fy_heel*(z38 - (z38 + z35 - z21*l_heel)) + (z22 - z24*l_toe + z16 - z16)*Fx_toe - 0.5*(z38 - (z38 + 0.5*z34 + 0.5*z35))*z64;
  const double z69 = z17*z57 - z39*z65 - z68 + (z9 - (z9 + 0.433*z15))*z54 + T_ankle - T_knee + 0.18748899999999999*(z33 + 2.3094688221709005*z31 - 2.3094688221709005*z31)*z63;
  const double z70 = z69 - T_hip - 0.433*z32*z66 - z10*z58 - 0.433*z61*(q1 - (q1 + 0.433*z30)) - 0.18748899999999999*z51*(z8 - 2.3094688221709005*q2 + 2.3094688221709005*q2) + T_knee;
  kg_F[2] = -(T_hip - z59*(q2 + z3 - q2) + z70 + z67*(q1 - (q1 - z42)));
  kg_F[3] = -z70;
  kg_F[4] = -z69;
  kg_F[5] = z68;
  kg_M[1] = kg_M[6];
  kg_M[2] = kg_M[12];
  kg_M[8] = kg_M[13];
  kg_M[3] = kg_M[18];
  kg_M[9] = kg_M[19];
  kg_M[15] = kg_M[20];
  kg_M[4] = kg_M[24];
  kg_M[10] = kg_M[25];
  kg_M[16] = kg_M[26];
  kg_M[22] = kg_M[27];
  kg_M[5] = kg_M[30];
  kg_M[11] = kg_M[31];
  kg_M[17] = kg_M[32];
  kg_M[23] = kg_M[33];
  kg_M[29] = kg_M[34];
}

// M (nu*nu, row-major): mass_matrix_forcing at u = 0, r = 0, F discarded
void mass_matrix(double t, const double* kg_q, const double* kg_p, double* kg_M) {
  const double kg_zero[7] = {0.0};
  double kg_F[6];
  mass_matrix_forcing(t, kg_q, kg_zero, kg_zero, kg_p, kg_M, kg_F);
}

// qdot (nq) = G(q, u, t, p)
void kinematics(double t, const double* kg_q, const double* kg_u, const double* kg_p, double* kg_qdot) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_p;
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double u4 = kg_u[3];
  const double u5 = kg_u[4];
  const double u6 = kg_u[5];
  kg_qdot[0] = u1;
  kg_qdot[1] = u2;
  kg_qdot[2] = u3;
  kg_qdot[3] = u4;
  kg_qdot[4] = u5;
  kg_qdot[5] = u6;
}

// solve M x = b in place (x (nu) holds b), unrolled Cholesky; 1 when M is not positive definite
int solve_mass_matrix(const double* kg_M, double* kg_x) {
  // 6 x 6 in minimum-degree order, 14 of 15 entries below the diagonal non-zero after fill-in
  const double d0 = kg_M[0];
  if (!(d0 > 0.0)) return 1;
  const double v0 = 1.0/std::sqrt(d0);
  const double l2_0 = (kg_M[12])*v0;
  const double l3_0 = (kg_M[18])*v0;
  const double l4_0 = (kg_M[24])*v0;
  const double l5_0 = (kg_M[30])*v0;
  const double d1 = kg_M[7];
  if (!(d1 > 0.0)) return 1;
  const double v1 = 1.0/std::sqrt(d1);
  const double l2_1 = (kg_M[13])*v1;
  const double l3_1 = (kg_M[19])*v1;
  const double l4_1 = (kg_M[25])*v1;
  const double l5_1 = (kg_M[31])*v1;
  const double d2 = kg_M[14] - (l2_0*l2_0 + l2_1*l2_1);
  if (!(d2 > 0.0)) return 1;
  const double v2 = 1.0/std::sqrt(d2);
  const double l3_2 = (kg_M[20] - (l3_0*l2_0 + l3_1*l2_1))*v2;
  const double l4_2 = (kg_M[26] - (l4_0*l2_0 + l4_1*l2_1))*v2;
  const double l5_2 = (kg_M[32] - (l5_0*l2_0 + l5_1*l2_1))*v2;
  const double d3 = kg_M[21] - (l3_0*l3_0 + (l3_1*l3_1 + l3_2*l3_2));
  if (!(d3 > 0.0)) return 1;
  const double v3 = 1.0/std::sqrt(d3);
  const double l4_3 = (kg_M[27] - (l4_0*l3_0 + (l4_1*l3_1 + l4_2*l3_2)))*v3;
  const double l5_3 = (kg_M[33] - (l5_0*l3_0 + (l5_1*l3_1 + l5_2*l3_2)))*v3;
  const double d4 = kg_M[28] - ((l4_0*l4_0 + l4_1*l4_1) + (l4_2*l4_2 + l4_3*l4_3));
  if (!(d4 > 0.0)) return 1;
  const double v4 = 1.0/std::sqrt(d4);
  const double l5_4 = (kg_M[34] - ((l5_0*l4_0 + l5_1*l4_1) + (l5_2*l4_2 + l5_3*l4_3)))*v4;
  const double d5 = kg_M[35] - ((l5_0*l5_0 + l5_1*l5_1) + (l5_2*l5_2 + (l5_3*l5_3 + l5_4*l5_4)));
  if (!(d5 > 0.0)) return 1;
  const double v5 = 1.0/std::sqrt(d5);
  const double y0 = (kg_x[0])*v0;
  const double y1 = (kg_x[1])*v1;
  const double y2 = (kg_x[2] - (l2_0*y0 + l2_1*y1))*v2;
  const double y3 = (kg_x[3] - (l3_0*y0 + (l3_1*y1 + l3_2*y2)))*v3;
  const double y4 = (kg_x[4] - ((l4_0*y0 + l4_1*y1) + (l4_2*y2 + l4_3*y3)))*v4;
  const double y5 = (kg_x[5] - ((l5_0*y0 + l5_1*y1) + (l5_2*y2 + (l5_3*y3 + l5_4*y4))))*v5;
  const double w5 = (y5)*v5;
  const double w4 = (y4 - l5_4*w5)*v4;
  const double w3 = (y3 - (l4_3*w4 + l5_3*w5))*v3;
  const double w2 = (y2 - (l3_2*w3 + (l4_2*w4 + l5_2*w5)))*v2;
  const double w1 = (y1 - ((l2_1*w2 + l3_1*w3) + (l4_1*w4 + l5_1*w5)))*v1;
  const double w0 = (y0 - ((l2_0*w2 + l3_0*w3) + (l4_0*w4 + l5_0*w5)))*v0;
  kg_x[0] = w0;
  kg_x[1] = w1;
  kg_x[2] = w2;
  kg_x[3] = w3;
  kg_x[4] = w4;
  kg_x[5] = w5;
  return 0;
}

// y (ny)
void outputs(double t, const double* kg_q, const double* kg_u, const double* kg_udot, const double* kg_r,
             const double* kg_p, double* kg_y) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double q4 = kg_q[3];
  const double q5 = kg_q[4];
  const double q6 = kg_q[5];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double u4 = kg_u[3];
  const double u5 = kg_u[4];
  const double u6 = kg_u[5];
  const double Fx_toe = kg_r[0];
  const double Fy_toe = kg_r[1];
  const double Fx_heel = kg_r[2];
  const double Fy_heel = kg_r[3];
  const double g = kg_p[0];
  const double m_trunk = kg_p[1];
  const double m_thigh = kg_p[2];
  const double m_shank = kg_p[3];
  const double m_foot = kg_p[4];
  const double l_trunk_cm = kg_p[5];
  const double l_trunk = kg_p[6];
  const double l_thigh = kg_p[7];
  const double l_shank = kg_p[8];
  const double h_ankle = kg_p[9];
  const double l_heel = kg_p[10];
  const double l_toe = kg_p[11];
  const double z0 = std::cos(q4);
  const double z1 = std::cos(q3);
  const double z2 = std::sin(q3);
  const double z3 = std::sin(q4);
  const double z4 = z0*z1 - z2*z3;
  const double z5 = std::sin(q5);
  const double z6 = z2*z0 + z1*z3;
  const double z7 = std::cos(q5);
  const double z8 = z4*z5 + z6*z7;
  const double z9 = l_shank*z8;
  const double z10 = z6*l_thigh;
  const double z11 = q1 + z10;
  const double z12 = z9 + z11;
  const double z13 = std::sin(q6);
  const double z14 = z4*z7 - z6*z5;
  const double z15 = std::cos(q6);
  const double z16 = z13*z14 + z8*z15;
  const double z17 = z16*h_ankle;
  const double z18 = z14*z15 - z8*z13;
  kg_y[0] = z12 + z17 + z18*l_toe;
  const double z19 = z18*h_ankle;
  const double z20 = z4*l_thigh;
  const double z21 = z20 - q2;
  const double z22 = l_shank*z14;
  const double z23 = z21 + z22;
  kg_y[1] = -(z19 - z16*l_toe + z23);
  kg_y[2] = z12 + z17 - z18*l_heel;
  kg_y[3] = -(z19 + z23 + z16*l_heel);
  const double z24 = u3 + u4;
  const double z25 = u5 + z24;
  const double z26 = u6 + z25;
  const double z27 = z18*h_ankle*z26;
  const double z28 = l_shank*z14*z25;
  const double z29 = z4*z24*l_thigh;
  const double z30 = u1 + z29;
  const double z31 = z28 + z30;
  kg_y[4] = z27 - z16*l_toe*z26 + z31;
  const double z32 = z24*z6*l_thigh;
  const double z33 = u2 + z32;
  const double z34 = l_shank*z8*z25;
  const double z35 = z33 + z34;
  const double z36 = z16*h_ankle*z26;
  kg_y[5] = z35 + z18*l_toe*z26 + z36;
  kg_y[6] = z16*z26*l_heel + z27 + z31;
  kg_y[7] = z35 - z18*z26*l_heel + z36;
  const double z37 = m_thigh + m_trunk + m_foot + m_shank;
  const double z38 = l_toe - l_heel;
  kg_y[8] = (m_foot*(z12 + 0.5*z38*z18 + 0.5*z17) + 0.433*m_shank*(z9 + 2.3094688221709005*z11) + m_thigh*(q1 + 0.433*z10) + m_trunk*(q1 - z2*l_trunk_cm))/z37;
  const double z39 = z20 - 2.3094688221709005*q2;
  const double z40 = q2 + z1*l_trunk_cm;
  const double z41 = z21 + 0.433*z22;
  const double z42 = z19 + 2.0*z23 - z38*z16;
  kg_y[9] = -0.433*(m_thigh*z39 - 2.3094688221709005*m_trunk*z40 + 2.3094688221709005*m_shank*z41 + 1.1547344110854503*z42*m_foot)/z37;
  const double z43 = z38*z16*z26 - z27 - 2.0*z31;
  const double z44 = u3*z1*l_trunk_cm - u1;
  const double z45 = u1 + 0.433*z29;
  const double z46 = z28 + 2.3094688221709005*z30;
  const double z47 = z43*m_foot + 2.0*m_trunk*z44 - 2.0*m_thigh*z45 - 0.86599999999999999*m_shank*z46;
  kg_y[10] = -0.5*z47/z37;
  const double z48 = u2 + 0.433*z32;
  const double z49 = u3*z2*l_trunk_cm - u2;
  const double z50 = z35 + 0.5*z36 + 0.5*z38*z18*z26;
  const double z51 = z33 + 0.433*z34;
  const double z52 = m_thigh*z48 - m_trunk*z49 + m_foot*z50 + z51*m_shank;
  kg_y[11] = z52/z37;
  kg_y[12] = -0.5*z47;
  kg_y[13] = z52;
  kg_y[14] = Fx_heel + Fx_toe;
  kg_y[15] = Fy_heel + Fy_toe;
  kg_y[16] = q3;
  kg_y[17] = q4;
  kg_y[18] = -q5;
  kg_y[19] = -q6;
  const double z53 = l_toe + l_heel;
  const double z54 = m_trunk*(z44*z44 + z49*z49) + 0.25*m_foot*(z43*z43 + 4.0*z50*z50) + 0.083333333333333329*u3*u3*m_trunk*l_trunk*l_trunk + 0.083333333333333329*l_shank*l_shank*z25*z25*m_shank + (z51*z51 + 0.18748899999999999*z46*z46)*m_shank + m_thigh*(z45*z45 + z48*z48) + 0.083333333333333329*m_thigh*z24*z24*l_thigh*l_thigh + 0.083333333333333329*m_foot*z53*z53*z26*z26;
  kg_y[20] = 0.5*z54;
  const double z55 = m_thigh*z39*g - 2.3094688221709005*m_trunk*g*z40 + 2.3094688221709005*g*m_shank*z41 + 1.1547344110854503*g*z42*m_foot;
  kg_y[21] = -0.433*z55;
  kg_y[22] = -0.433*(z55 - 1.1547344110854503*z54);
}

// output group contact (8 outputs, in its order): y[k] = outputs y[{0, 1, 2, 3, 4, 5, 6, 7}[k]]
void output_group_0(double t, const double* kg_q, const double* kg_u, const double* kg_udot,
    const double* kg_r, const double* kg_p, double* kg_y) {
  (void)t; (void)kg_q; (void)kg_u; (void)kg_udot; (void)kg_r; (void)kg_p;
  const double q1 = kg_q[0];
  const double q2 = kg_q[1];
  const double q3 = kg_q[2];
  const double q4 = kg_q[3];
  const double q5 = kg_q[4];
  const double q6 = kg_q[5];
  const double u1 = kg_u[0];
  const double u2 = kg_u[1];
  const double u3 = kg_u[2];
  const double u4 = kg_u[3];
  const double u5 = kg_u[4];
  const double u6 = kg_u[5];
  const double l_thigh = kg_p[7];
  const double l_shank = kg_p[8];
  const double h_ankle = kg_p[9];
  const double l_heel = kg_p[10];
  const double l_toe = kg_p[11];
  const double z0 = std::cos(q4);
  const double z1 = std::cos(q3);
  const double z2 = std::sin(q3);
  const double z3 = std::sin(q4);
  const double z4 = z0*z1 - z2*z3;
  const double z5 = std::sin(q5);
  const double z6 = z2*z0 + z1*z3;
  const double z7 = std::cos(q5);
  const double z8 = z4*z5 + z6*z7;
  const double z9 = l_shank*z8 + (q1 + z6*l_thigh);
  const double z10 = std::sin(q6);
  const double z11 = z4*z7 - z6*z5;
  const double z12 = std::cos(q6);
  const double z13 = z10*z11 + z8*z12;
  const double z14 = z13*h_ankle;
  const double z15 = z11*z12 - z8*z10;
  kg_y[0] = z9 + z14 + z15*l_toe;
  const double z16 = z15*h_ankle;
  const double z17 = z4*l_thigh - q2 + l_shank*z11;
  kg_y[1] = -(z16 - z13*l_toe + z17);
  kg_y[2] = z9 + z14 - z15*l_heel;
  kg_y[3] = -(z16 + z17 + z13*l_heel);
  const double z18 = u3 + u4;
  const double z19 = u5 + z18;
  const double z20 = u6 + z19;
  const double z21 = z15*h_ankle*z20;
  const double z22 = l_shank*z11*z19 + (u1 + z4*z18*l_thigh);
  kg_y[4] = z21 - z13*l_toe*z20 + z22;
  const double z23 = u2 + z18*z6*l_thigh + l_shank*z8*z19;
  const double z24 = z13*h_ankle*z20;
  kg_y[5] = z23 + z15*l_toe*z20 + z24;
  kg_y[6] = z13*z20*l_heel + z21 + z22;
  kg_y[7] = z23 - z15*z20*l_heel + z24;
}
const int output_group_0_outputs[] = {0, 1, 2, 3, 4, 5, 6, 7};

const kanegen_output_group output_groups[] = {
    {"contact", 8, output_group_0_outputs, output_group_0},
};

const char* const q_names[] = {"q1", "q2", "q3", "q4", "q5", "q6"};
const char* const u_names[] = {"u1", "u2", "u3", "u4", "u5", "u6"};
const char* const input_names[] = {"Fx_toe", "Fy_toe", "Fx_heel", "Fy_heel", "T_hip", "T_knee", "T_ankle"};
const char* const parameter_names[] = {"g", "m_trunk", "m_thigh", "m_shank", "m_foot", "l_trunk_cm", "l_trunk", "l_thigh", "l_shank", "h_ankle", "l_heel", "l_toe"};
const char* const parameter_units[] = {"m/s^2", "kg", "kg", "kg", "kg", "m", "m", "m", "m", "m", "m", "m"};
const char* const output_names[] = {"toe_x", "toe_y", "heel_x", "heel_y", "v_toe_x", "v_toe_y", "v_heel_x", "v_heel_y", "com_x", "com_y", "v_com_x", "v_com_y", "momentum_x", "momentum_y", "grf_x", "grf_y", "trunk_angle", "hip_flexion", "knee_flexion", "ankle_plantar_flexion", "kinetic_energy", "gravity_energy", "energy"};
const double parameter_defaults[] = {9.8100000000000005, 47.460000000000001, 14, 6.5099999999999998, 2.0299999999999998, 0.29999999999999999, 0.81999999999999995, 0.42999999999999999, 0.42999999999999999, 0.070000000000000007, 0.059999999999999998, 0.20000000000000001};
const double q_initial[] = {0, 0, 0, 0, 0, 0};
const double u_initial[] = {0, 0, 0, 0, 0, 0};

const kanegen_model_abi model_abi = {
    KANEGEN_MODEL_ABI_VERSION, "hopper", "models/hopper/hopper.toml", "d73b3af55d7236ab",
    6, 6, 7, 12, 23,
    q_names, u_names, input_names, parameter_names, parameter_units, parameter_defaults, output_names,
    q_initial, u_initial, 0,
    mass_matrix_forcing, mass_matrix, kinematics, outputs, solve_mass_matrix,
    1, output_groups,
};

}  // namespace

extern "C" const kanegen_model_abi* kanegen_model_hopper(void) { return &model_abi; }
#ifdef KANEGEN_MODEL_SHARED
extern "C" __attribute__((visibility("default"))) const kanegen_model_abi* kanegen_model(void) {
  return &model_abi;
}
#endif
