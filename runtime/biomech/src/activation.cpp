// kanegen biomech: quintic activation profiles (thesis eq 5.39, §5.4.10)
#include "kanegen/biomech/activation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kanegen::biomech {

double quintic_ramp_yeadon_hiley2000(double tau) noexcept {
  if (tau <= 0) return 0.0;
  if (tau >= 1) return 1.0;
  return tau * tau * tau * (6.0 * tau * tau - 15.0 * tau + 10.0);
}

double quintic_ramp_slope_yeadon_hiley2000(double tau) noexcept {
  if (tau <= 0 || tau >= 1) return 0.0;
  const double s = tau * (1.0 - tau);
  return 30.0 * s * s;
}

namespace {
// one ramp from level `from` to level `to`: the full 0->1 (or 1->0) quintic starting at ts with
// duration tr, followed only between the two levels (§5.4.10)
double ramp_level(double from, double to, double ts, double tr, double t) {
  const double q = quintic_ramp_yeadon_hiley2000((t - ts) / tr);
  if (to > from) return std::clamp(q, from, to);
  if (to < from) return std::clamp(1.0 - q, to, from);
  return from;
}
double ramp_rate(double from, double to, double ts, double tr, double t) {
  if (to == from) return 0.0;
  const double tau = (t - ts) / tr;
  const double q = quintic_ramp_yeadon_hiley2000(tau);
  const double f = to > from ? q : 1.0 - q;
  const double lo = std::min(from, to), hi = std::max(from, to);
  // the level follows the ramp only strictly between the two levels
  if (f <= lo || f >= hi) return 0.0;
  const double dq = quintic_ramp_slope_yeadon_hiley2000(tau) / tr;
  return to > from ? dq : -dq;
}
}  // namespace

double ActivationQuinticYeadonHiley2000::level(double t) const noexcept {
  // before the second ramp starts the first one governs; the second starts from a1
  if (t < ts2()) return ramp_level(a0, a1, ts1, tr1, t);
  return ramp_level(a1, a2, ts2(), tr2, t);
}

double ActivationQuinticYeadonHiley2000::rate(double t) const noexcept {
  if (t < ts2()) return ramp_rate(a0, a1, ts1, tr1, t);
  return ramp_rate(a1, a2, ts2(), tr2, t);
}

ActivationQuinticYeadonHiley2000 make_activation_yeadon_hiley2000(double a0, double a1, double a2, double ts1,
                                                                  double tr1, double tp, double tr2,
                                                                  const std::string& what) {
  for (double v : {a0, a1, a2, ts1, tr1, tp, tr2})
    if (!std::isfinite(v)) throw std::invalid_argument(what + ": every activation parameter must be finite");
  for (double v : {a0, a1, a2})
    if (v < 0 || v > 1) throw std::invalid_argument(what + ": activation levels must lie in [0, 1]");
  if (tr1 <= 0 || tr2 <= 0) throw std::invalid_argument(what + ": ramp durations tr1, tr2 must be > 0");
  if (tp < 0) throw std::invalid_argument(what + ": the plateau tp must be >= 0");
  return ActivationQuinticYeadonHiley2000{a0, a1, a2, ts1, tr1, tp, tr2};
}

}  // namespace kanegen::biomech
