// kanegen fit: a local polish for scores that are least squares (Problem::least_squares): Eigen's
// Levenberg-Marquardt (MINPACK's lmder, unsupported/Eigen/LevenbergMarquardt) on the residuals,
// with a forward-difference Jacobian whose columns are simulated in parallel. The bounds are kept by
// a change of variables, x = lower + (upper - lower) (1 + sin z) / 2. Every point it simulates is
// scored with the problem's fitness; the best is kept, so the polish never ends worse than it
// starts.
#pragma once

#include <functional>
#include <vector>

#include "kanegen/fit/optimiser.h"

namespace kanegen::fit {

struct PolishResult {
  std::vector<double> best_x;
  double best = 0;
  long evaluations = 0;  // simulations (each Jacobian costs n)
};

// from x0 (n), at most about `budget` simulations (a Jacobian is not started beyond it), until the
// best is <= target (when target > 0); progress:
// called after every Levenberg-Marquardt step with the simulations so far, the best and its x
PolishResult polish_least_squares(const Problem& p, const std::vector<double>& x0, long budget, double target,
                                  unsigned threads,
                                  const std::function<void(long evaluations, double best, const std::vector<double>& best_x)>& progress = nullptr);

}  // namespace kanegen::fit
