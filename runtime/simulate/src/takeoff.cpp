#include "kanegen/simulate/takeoff.h"

#include <algorithm>

namespace kanegen::simulate {

void TakeoffTracker::start(double t0, bool in_contact) {
  airborne_ = !in_contact;
  taken_off_ = false;
  flight_before_ = 0;
  flights_ = 0;
  takeoff_time_ = std::numeric_limits<double>::quiet_NaN();
  flight_start_ = t0;
  if (airborne_ && t0 < t_min_) flights_ = 1;
  if (airborne_ && t0 >= t_min_) {
    taken_off_ = true;
    takeoff_time_ = t0;
  }
}

bool TakeoffTracker::update(double t, bool in_contact) {
  if (taken_off_) return true;
  const bool air = !in_contact;
  if (air && t >= t_min_) {
    // take-off; a flight that began before t_min counts as flight before t_min up to t_min
    if (airborne_) flight_before_ += std::max(0.0, t_min_ - flight_start_);
    taken_off_ = true;
    takeoff_time_ = t;
    airborne_ = true;
    return true;
  }
  if (air && !airborne_) {  // a flight before t_min begins: not take-off, counted (§7.5.4)
    airborne_ = true;
    flight_start_ = t;
    ++flights_;
  } else if (!air && airborne_) {
    airborne_ = false;
    flight_before_ += std::min(t, t_min_) - std::min(flight_start_, t_min_);
  }
  return false;
}

}  // namespace kanegen::simulate
