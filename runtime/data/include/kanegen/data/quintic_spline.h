// Quintic interpolating splines (thesis §7.3.1: Wood & Jennings 1979) to evaluate a channel, its
// rate and acceleration at any time between its samples. Built on Eigen's unsupported Splines
// module (SplineFitting::Interpolate, degree 5, knots by averaging the sample times): it passes
// through every sample and gives derivatives up to the 5th from the B-spline form, so no spline
// code is written here. Its fitting solves a dense n x n system (O(n^3) time, O(n^2) memory):
// fine for a trial of a few hundred to a few thousand samples, meant for one phase, not hours.
#ifndef KANEGEN_DATA_QUINTIC_SPLINE_H
#define KANEGEN_DATA_QUINTIC_SPLINE_H

#include <memory>
#include <vector>

namespace kanegen::data {

class QuinticSpline {
 public:
  // through (t[i], v[i]); t (n) increasing, v (n) finite, n >= 6; throws std::invalid_argument
  QuinticSpline(const std::vector<double>& t, const std::vector<double>& v);

  // value at time (s) within [t_first, t_last]; throws std::out_of_range outside
  double operator()(double time_s) const { return derivative(time_s, 0); }
  // d^order v / dt^order at time (0 <= order <= 5)
  double derivative(double time_s, int order) const;

  double t_first() const { return t_first_; }
  double t_last() const { return t_last_; }

 private:
  struct Fit;
  std::shared_ptr<const Fit> fit_;
  double t_first_ = 0, t_last_ = 0;
};

}  // namespace kanegen::data

#endif
