// kanegen biomech: passive joint torques (thesis §5.4.9; Riener & Edrich 1999; Allen 2010)
#include "kanegen/biomech/passive.h"

#include <cmath>

namespace kanegen::biomech {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
}  // namespace

double passive_hip_riener_edrich1999(double knee_flex_deg, double hip_flex_deg) noexcept {
  // eq 5.37 as published: minus between the exponentials, +1.3403 in the second
  return std::exp(1.4655 - 0.0034 * knee_flex_deg - 0.0750 * hip_flex_deg) -
         std::exp(1.3403 - 0.0226 * knee_flex_deg + 0.0305 * hip_flex_deg) + 8.072;
}

double passive_knee_riener_edrich1999(double ankle_pf_deg, double knee_flex_deg, double hip_flex_deg) noexcept {
  // eq 5.36 as published: the last term is exp(2.220 - 0.150 knee)
  return std::exp(1.800 - 0.0460 * ankle_pf_deg - 0.0352 * knee_flex_deg + 0.0217 * hip_flex_deg) -
         std::exp(-3.971 - 0.0004 * ankle_pf_deg + 0.0495 * knee_flex_deg - 0.0128 * hip_flex_deg) - 4.820 +
         std::exp(2.220 - 0.150 * knee_flex_deg);
}

double passive_ankle_riener_edrich1999(double ankle_pf_deg, double knee_flex_deg) noexcept {
  // eq 5.35 as published: 0.1949 (the OCR's 0.01949 lost a digit place)
  return std::exp(2.1016 - 0.0843 * ankle_pf_deg - 0.0176 * knee_flex_deg) -
         std::exp(-7.9763 + 0.1949 * ankle_pf_deg + 0.0008 * knee_flex_deg) - 1.792;
}

double passive_mtp_allen2010(double theta_rad) noexcept {
  // eq 5.38
  return 0.000025 * std::exp(11.5 * (theta_rad - kPi));
}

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
