// kanegen biomech: passive joint torques (thesis §5.4.9; Riener & Edrich 1999; Allen 2010)
#include "kanegen/biomech/passive.h"

#include <cmath>

#include "laws.h"

namespace kanegen::biomech {

namespace {
constexpr double kPi = laws::kPi;
constexpr double kDeg = 180.0 / kPi;
}  // namespace

double passive_hip_riener_edrich1999(double knee_flex_deg, double hip_flex_deg) noexcept {
  return laws::passive_hip(knee_flex_deg, hip_flex_deg);
}

double passive_knee_riener_edrich1999(double ankle_pf_deg, double knee_flex_deg, double hip_flex_deg) noexcept {
  return laws::passive_knee(ankle_pf_deg, knee_flex_deg, hip_flex_deg);
}

double passive_ankle_riener_edrich1999(double ankle_pf_deg, double knee_flex_deg) noexcept {
  return laws::passive_ankle(ankle_pf_deg, knee_flex_deg);
}

double passive_mtp_allen2010(double theta_rad) noexcept { return laws::passive_mtp(theta_rad); }

void passive_moments_riener_edrich1999(double ankle_pf_rad, double knee_flex_rad, double hip_flex_rad,
                                       double* moment) noexcept {
  const double a = ankle_pf_rad * kDeg, k = knee_flex_rad * kDeg, h = hip_flex_rad * kDeg;
  moment[0] = passive_ankle_riener_edrich1999(a, k);
  moment[1] = passive_knee_riener_edrich1999(a, k, h);
  moment[2] = passive_hip_riener_edrich1999(k, h);
}

double passive_mtp_moment_allen2010(double d, MtpPassiveSide side) noexcept {
  return side == MtpPassiveSide::inferior ? passive_mtp_allen2010(kPi - d) : -passive_mtp_allen2010(kPi + d);
}

}  // namespace kanegen::biomech
