// kanegen biomech: series elastic / contractile component interaction (thesis §5.4.8, eqs 5.24-5.27)
#include "kanegen/biomech/series_elastic.h"

#include "laws.h"

namespace kanegen::biomech {

namespace {
// the slopes d omega / d h of the inverse branches of eqs 5.15 (h <= T0) and 5.18 (h > T0)
double inv_slope(const TorqueVelocityCurve& tv, double h) {
  if (h <= tv.p.t0_nm) return -tv.c / ((h + tv.tc) * (h + tv.tc));
  return tv.e / ((h - tv.p.tmax_nm) * (h - tv.p.tmax_nm));
}
}  // namespace

TetanicInverse make_tetanic_inverse(const TorqueVelocityCurve& tv) noexcept {
  TetanicInverse inv;
  inv.tv = tv;
  // ends of the solved range, 2% short of each asymptote
  inv.h_lo = -0.98 * tv.tc;
  inv.w_lo = laws::tetanic_inverse_branch(tv, inv.h_lo);
  inv.s_lo = inv_slope(tv, inv.h_lo);
  inv.h_hi = tv.p.tmax_nm - 0.02 * (tv.p.tmax_nm - tv.p.t0_nm);
  inv.w_hi = laws::tetanic_inverse_branch(tv, inv.h_hi);
  inv.s_hi = inv_slope(tv, inv.h_hi);
  return inv;
}

double solve_tetanic_torque(const TetanicInverse& inv, double h) noexcept { return laws::solve_tetanic_torque(inv, h); }

double cc_velocity_lewis2011(const TetanicInverse& inv, double act, double t_theta, double a_diff,
                             double t_sec) noexcept {
  return laws::cc_velocity(inv, act, t_theta, a_diff, t_sec);
}

}  // namespace kanegen::biomech
