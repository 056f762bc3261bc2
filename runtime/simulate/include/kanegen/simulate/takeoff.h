// kanegen simulate: take-off detection (thesis §7.4, §7.5.4), independent of the integrator so that
// it can be tested on a synthetic trajectory. Feed it whether any contact element is in contact
// after each event or sample.
#pragma once

#include <limits>

namespace kanegen::simulate {

class TakeoffTracker {
 public:
  explicit TakeoffTracker(double t_min = 0.2) : t_min_(t_min) {}
  // t0 (s) and whether some element is in contact at t0
  void start(double t0, bool in_contact);
  // the contact state just after time t (s, non-decreasing). Returns true when take-off happens at
  // t: t >= t_min and nothing in contact. Calls after take-off return true and change nothing.
  bool update(double t, bool in_contact);

  bool taken_off() const { return taken_off_; }
  double takeoff_time() const { return takeoff_time_; }            // s (NaN before take-off)
  double flight_time_before_min() const { return flight_before_; } // s airborne before t_min
  int flights_before_min() const { return flights_; }              // flights before t_min
  double t_min() const { return t_min_; }

 private:
  double t_min_;
  bool airborne_ = false, taken_off_ = false;
  double flight_start_ = 0, flight_before_ = 0;
  double takeoff_time_ = std::numeric_limits<double>::quiet_NaN();
  int flights_ = 0;
};

}  // namespace kanegen::simulate
