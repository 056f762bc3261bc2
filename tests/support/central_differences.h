// Test support: derivatives by central differences, and the comparison of an analytic derivative
// with them that knows the differences' round-off.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Dense>

namespace kanegen::testing {

// a derivative by central differences, and the scale below which `tolerance` of an entry is within
// the differences' round-off (a few eps max|f| / h): a block smaller than that is judged at that scale
struct Differences {
  Eigen::MatrixXd d;
  double floor = 0;
};

// d f / d x (rows: f's size, columns: x's) by central differences with steps step max(1, |x_j|)
inline Differences central_differences(const std::function<Eigen::VectorXd(const std::vector<double>&)>& f,
                                       std::vector<double> x, double step = 1e-6, double tolerance = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd d(f0.size(), static_cast<Eigen::Index>(x.size()));
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double xj = x[j], h = step * std::max(1.0, std::fabs(xj));
    x[j] = xj + h;
    const Eigen::VectorXd fp = f(x);
    x[j] = xj - h;
    const Eigen::VectorXd fm = f(x);
    x[j] = xj;
    d.col(static_cast<Eigen::Index>(j)) = (fp - fm) / (2 * h);
  }
  const double round_off = f0.size() ? 8 * std::numeric_limits<double>::epsilon() * f0.cwiseAbs().maxCoeff() / step : 0.0;
  return {d, round_off / tolerance};
}

// largest |a - b| relative to the block's scale: its largest entry, or the differences' round-off
// for a block that is (nearly) zero
inline double relative_difference(const Eigen::MatrixXd& a, const Differences& b) {
  if (a.size() == 0) return 0;
  return (a - b.d).cwiseAbs().maxCoeff() / std::max({b.d.cwiseAbs().maxCoeff(), b.floor, 1e-300});
}

}  // namespace kanegen::testing
