// kanegen biomech: torque-generator activation against time (thesis §5.4.10, eq 5.39; §7.5.1).
#pragma once

#include <string>

namespace kanegen::biomech {

// the quintic ramp of Yeadon & Hiley (2000), eq 5.39 as intended: with tau = (t - t0)/(t1 - t0)
// clipped to [0, 1], q = tau^3 (6 tau^2 - 15 tau + 10); zero slope and curvature at both ends.
// (The OCR prints "t^3" for the leading factor: see docs/biomech.md.) tau (1) -> q (1).
double quintic_ramp_yeadon_hiley2000(double tau) noexcept;
double quintic_ramp_slope_yeadon_hiley2000(double tau) noexcept;  // dq/dtau (1)

// two-ramp activation profile of one generator (§5.4.10): level a0 until the first ramp (start ts1,
// full 0->1 or 1->0 duration tr1) passes it, then follows the ramp to a1; holds a1; the second ramp
// starts at ts2 = ts1 + tr1 + tp (§7.5.1) with full duration tr2 and takes the level to a2, held
// for the rest of the simulation. Times in s (ts1 may be negative: the ramp began before
// touchdown), levels in [0, 1].
struct ActivationQuinticYeadonHiley2000 {
  double a0 = 0, a1 = 0, a2 = 0;  // levels (1)
  double ts1 = 0;                 // first ramp start (s)
  double tr1 = 0;                 // first ramp full duration (s), > 0
  double tp = 0;                  // plateau: time from the end of the first full ramp to ts2 (s), >= 0
  double tr2 = 0;                 // second ramp full duration (s), > 0

  double ts2() const noexcept { return ts1 + tr1 + tp; }  // (s)
  // activation level (1) and its time derivative (1/s) at time t (s)
  double level(double t) const noexcept;
  double rate(double t) const noexcept;
};

// validate (levels in [0,1], tr1, tr2 > 0, tp >= 0, all finite); throws std::invalid_argument
ActivationQuinticYeadonHiley2000 make_activation_yeadon_hiley2000(double a0, double a1, double a2, double ts1,
                                                                  double tr1, double tp, double tr2,
                                                                  const std::string& what);

}  // namespace kanegen::biomech
