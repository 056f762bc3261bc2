#include "kanegen/data/quintic_spline.h"

#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/Splines>

namespace kanegen::data {

// the spline in the parameter u = (t - t_first) / (t_last - t_first) in [0, 1]
struct QuinticSpline::Fit {
  Eigen::Spline<double, 1, 5> spline;
};

QuinticSpline::QuinticSpline(const std::vector<double>& t, const std::vector<double>& v) {
  const auto n = static_cast<Eigen::Index>(t.size());
  if (t.size() != v.size() || n < 6) throw std::invalid_argument("QuinticSpline: needs >= 6 samples and as many times as values");
  t_first_ = t.front(), t_last_ = t.back();
  Eigen::RowVectorXd values(n), u(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(v[i]) || (i > 0 && !(t[i] > t[i - 1])))
      throw std::invalid_argument("QuinticSpline: values must be finite and times increasing");
    values(i) = v[i];
    u(i) = (t[i] - t_first_) / (t_last_ - t_first_);
  }
  using Fitting = Eigen::SplineFitting<Eigen::Spline<double, 1, 5>>;
  fit_ = std::make_shared<const Fit>(Fit{Fitting::Interpolate(values, 5, u)});
}

double QuinticSpline::derivative(double time_s, int order) const {
  if (!(time_s >= t_first_ && time_s <= t_last_)) throw std::out_of_range("QuinticSpline: time outside the samples");
  if (order < 0 || order > 5) throw std::invalid_argument("QuinticSpline: derivative order must be 0..5");
  const double span = t_last_ - t_first_;
  const auto d = fit_->spline.derivatives((time_s - t_first_) / span, order);
  return d(0, order) / std::pow(span, order);
}

}  // namespace kanegen::data
