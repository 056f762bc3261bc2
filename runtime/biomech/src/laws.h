// kanegen biomech (private): the laws of torque.cpp, series_elastic.cpp, contact.cpp and passive.cpp
// written once over the scalar type T: double for the values, Dual (dual.h) for their
// derivatives by forward-mode automatic differentiation. The public double functions call these.
#pragma once

#include <cmath>

#include "kanegen/biomech/contact.h"
#include "kanegen/biomech/generators.h"
#include "kanegen/biomech/series_elastic.h"
#include "kanegen/biomech/torque.h"

namespace kanegen::biomech::laws {

using std::exp;
using std::abs;

// ---- torque generators (eqs 5.14-5.23)

template <class T>
T tetanic_torque(const TorqueVelocityCurve& tv, const T& omega) {
  // concentric hyperbola, eq 5.15; eccentric, eq 5.18 with +T_max (asymptote T = T_max as omega -> -inf)
  if (omega >= 0) return T(tv.c / (tv.p.omega_c + omega) - tv.tc);
  return T(tv.e / (tv.omega_e - omega) + tv.p.tmax_nm);
}

template <class T>
T differential_activation(const TorqueVelocityParams& p, const T& omega) {
  // eq 5.22
  return T(p.a_min + (1.0 - p.a_min) / (1.0 + exp(-(omega - p.omega_1) / p.m)));
}

template <class T>
T torque_angle(const TorqueAngleParams& ta, const T& theta) {
  // eq 5.23, clipped at zero
  const T d = theta - ta.theta_opt;
  const T v = 1.0 - ta.k2 * d * d;
  return v > 0 ? v : T(0.0);
}

template <class T>
T torque_velocity(const TorqueVelocityCurve& tv, const T& omega) {
  return T(tetanic_torque(tv, omega) * differential_activation(tv.p, omega));
}

template <class T>
T generator_torque_angle(const TorqueGenerator& g, const T& theta) {
  return g.kind == GeneratorKind::mtp_allen2010 ? T(1.0) : torque_angle(g.f.ta, theta);
}

template <class T>
T generator_max_torque(const TorqueGenerator& g, const T& theta, const T& omega) {
  return T(torque_velocity(g.f.tv, omega) * generator_torque_angle(g, theta));
}

// ---- series elastic component (eqs 5.24-5.27)

// the inverse branches of eqs 5.15 (h <= T0) and 5.18 (h > T0)
template <class T>
T tetanic_inverse_branch(const TorqueVelocityCurve& tv, const T& h) {
  if (h <= tv.p.t0_nm) return T(tv.c / (h + tv.tc) - tv.p.omega_c);
  return T(tv.omega_e - tv.e / (h - tv.p.tmax_nm));
}

template <class T>
T solve_tetanic_torque(const TetanicInverse& inv, const T& h) {
  // linear continuation beyond the ends (C1), the hyperbolas' inverses inside
  if (h < inv.h_lo) return T(inv.w_lo + inv.s_lo * (h - inv.h_lo));
  if (h > inv.h_hi) return T(inv.w_hi + inv.s_hi * (h - inv.h_hi));
  return tetanic_inverse_branch(inv.tv, h);
}

template <class T>
T cc_velocity(const TetanicInverse& inv, double act, const T& t_theta, const T& a_diff, const T& t_sec) {
  // capacity of the contractile component at this activation, joint angle and joint velocity; below
  // 2 c_min (c_min = kSecCapacityFloor) blended C1 into c_min + cap^2/(4 c_min), so that a torque-angle
  // factor clipped to 0 leaves d omega_cc / d T bounded; above 2 c_min exact
  T cap = act * t_theta * a_diff;
  constexpr double cm = kSecCapacityFloor;
  if (cap < 2 * cm) cap = cap > 0 ? T(cm + cap * cap / (4 * cm)) : T(cm);
  // eq 5.25: the CC carries the SEC torque
  return solve_tetanic_torque(inv, T(t_sec / cap));
}

// ---- ground contact (eqs 5.3-5.4)

template <class T>
T nonlinear_term(NonlinearTerm t, const T& x) {
  switch (t) {
    case NonlinearTerm::x_abs_x: return T(x * abs(x));
    case NonlinearTerm::x_squared: return T(x * x);
    case NonlinearTerm::x_cubed: return T(x * x * x);
  }
  return T(0.0);
}

template <class T>
T vertical_force_unclamped(const ContactVertical& v, const ContactOptions& opt, const T& z, const T& zdot) {
  // eq 5.3
  const T damp = opt.damping == DampingSign::text ? T(-v.c * zdot * abs(z)) : T(v.c * zdot * abs(z));
  return T(-(v.k1 * z + v.k2 * nonlinear_term(opt.nonlinear, z)) + damp);
}

template <class T>
T clamp_smooth(const T& rz, double w) {
  if (rz <= 0) return T(0.0);
  if (w <= 0 || rz >= w) return w > 0 ? T(rz - 0.5 * w) : rz;
  return T(rz * rz / (2 * w));
}

// the ground force (fy, fz) on a point at (y, z) moving at (ydot, zdot); zero while z >= 0 (§5.4.4)
template <class T>
void ground_contact(const ContactVertical& v, const ContactHorizontal& h, const ContactOptions& opt, const T& y,
                    const T& z, const T& ydot, const T& zdot, const ContactAnchor& anchor, T& fy, T& fz) {
  fy = T(0.0);
  fz = T(0.0);
  if (z >= 0) return;
  T rz = vertical_force_unclamped(v, opt, z, zdot);
  if (opt.clamp_vertical_nonnegative) rz = clamp_smooth(rz, opt.clamp_smoothing_N);
  fz = rz;
  // horizontal force, eq 5.4: spring about the touchdown anchor, scaled by R_z
  if (anchor.touched) {
    const T dy = y - anchor.y0;
    const T hd = opt.damping == DampingSign::text ? T(-h.c * ydot * abs(dy)) : T(h.c * ydot * dy);
    fy = T((-(h.k1 * dy + h.k2 * nonlinear_term(opt.nonlinear, dy)) + hd) * rz);
  }
}

// ---- passive moments (Riener & Edrich 1999; Allen 2010)

// eq 5.37 as published: minus between the exponentials, +1.3403 in the second
template <class T>
T passive_hip(const T& knee_flex_deg, const T& hip_flex_deg) {
  return T(exp(1.4655 - 0.0034 * knee_flex_deg - 0.0750 * hip_flex_deg) -
           exp(1.3403 - 0.0226 * knee_flex_deg + 0.0305 * hip_flex_deg) + 8.072);
}

// eq 5.36 as published: the last term is exp(2.220 - 0.150 knee)
template <class T>
T passive_knee(const T& ankle_pf_deg, const T& knee_flex_deg, const T& hip_flex_deg) {
  return T(exp(1.800 - 0.0460 * ankle_pf_deg - 0.0352 * knee_flex_deg + 0.0217 * hip_flex_deg) -
           exp(-3.971 - 0.0004 * ankle_pf_deg + 0.0495 * knee_flex_deg - 0.0128 * hip_flex_deg) - 4.820 +
           exp(2.220 - 0.150 * knee_flex_deg));
}

// eq 5.35 as published: 0.1949 (the OCR's 0.01949 lost a digit place)
template <class T>
T passive_ankle(const T& ankle_pf_deg, const T& knee_flex_deg) {
  return T(exp(2.1016 - 0.0843 * ankle_pf_deg - 0.0176 * knee_flex_deg) -
           exp(-7.9763 + 0.1949 * ankle_pf_deg + 0.0008 * knee_flex_deg) - 1.792);
}

constexpr double kPi = 3.14159265358979323846;

// eq 5.38
template <class T>
T passive_mtp(const T& theta_rad) {
  return T(0.000025 * exp(11.5 * (theta_rad - kPi)));
}

}  // namespace kanegen::biomech::laws
