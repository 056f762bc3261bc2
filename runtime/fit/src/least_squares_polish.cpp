// kanegen fit: the least-squares polish (least_squares_polish.h)
#include "kanegen/fit/least_squares_polish.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "evaluations_ahead.h"

namespace kanegen::fit {
namespace {

constexpr double kStep = 2e-3;  // the difference quotient's step in z: 1e-3 of the range mid-range

// the bounds as a smooth change of variables (MINUIT's): x = lower + (upper - lower) (1 + sin z) / 2,
// so that z is unbounded and lm never stalls on a clipped, flat coordinate
double fraction_of(double z) { return 0.5 * (1.0 + std::sin(z)); }
double z_of(double fraction) { return std::asin(std::clamp(2.0 * fraction - 1.0, -1.0, 1.0)); }

// the problem's residuals as Eigen's functor: z (n) -> r (m), laid out in the blocks of the start
// point (each block zero-padded to a quarter more than its size there, or cut). A failed simulation
// gives r with every entry f / sqrt(m), so |r| is its score.
class Residuals : public Eigen::DenseFunctor<double> {
 public:
  Residuals(const Problem& p, std::vector<std::size_t> layout, unsigned threads, long budget)
      : DenseFunctor(static_cast<int>(p.lower.size()), static_cast<int>(total(layout))), p_(p),
        layout_(std::move(layout)), threads_(threads), budget_(budget) {}

  static std::size_t total(const std::vector<std::size_t>& layout) {
    std::size_t m = 0;
    for (const std::size_t s : layout) m += s;
    return m;
  }

  std::vector<double> x_of(const Eigen::VectorXd& z) const {
    std::vector<double> x(z.size());
    for (Eigen::Index k = 0; k < z.size(); ++k)
      x[k] = p_.lower[k] + fraction_of(z[k]) * (p_.upper[k] - p_.lower[k]);
    return x;
  }

  // one simulation: its score and residuals
  double evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& r) const {
    std::vector<std::vector<double>> blocks;
    const double f = p_.least_squares(x_of(z), blocks);
    laid_out(f, blocks, r);
    return f;
  }

  // the residuals of score f in blocks, laid out
  void laid_out(double f, const std::vector<std::vector<double>>& blocks, Eigen::VectorXd& r) const {
    r.setZero(values());
    if (blocks.size() != layout_.size()) {
      r.setConstant(f / std::sqrt(static_cast<double>(values())));
      return;
    }
    Eigen::Index at = 0;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      for (std::size_t i = 0; i < std::min(blocks[b].size(), layout_[b]); ++i) r[at + i] = blocks[b][i];
      at += static_cast<Eigen::Index>(layout_[b]);
    }
  }

  // a point's residuals (a point already simulated is not simulated again); -1 (lm stops) once the
  // budget is spent
  int operator()(const Eigen::VectorXd& z, Eigen::VectorXd& r) {
    const std::vector<double> key(z.data(), z.data() + z.size());
    const auto it = last_.find(key);
    if (it != last_.end()) {
      r = it->second;
      return 0;
    }
    if (evaluations >= budget_) return -1;
    note(z, evaluate(z, r));
    last_[key] = r;
    return 0;
  }

  void remember(const Eigen::VectorXd& z, const Eigen::VectorXd& r) { last_[std::vector<double>(z.data(), z.data() + z.size())] = r; }

  // forward differences, the columns simulated in parallel
  int df(const Eigen::VectorXd& z, Eigen::MatrixXd& J) {
    const Eigen::VectorXd r0 = last_.at(std::vector<double>(z.data(), z.data() + z.size()));
    const Eigen::Index n = z.size();
    std::vector<Eigen::VectorXd> cols(n);
    std::vector<double> fs(n), hs(n);
    std::vector<Eigen::VectorXd> zs(n, z);
    for (Eigen::Index j = 0; j < n; ++j) {
      hs[j] = z[j] < 0 ? kStep : -kStep;  // towards mid-range, where x moves most
      zs[j][j] += hs[j];
    }
    parallel_for(n, threads_, [&](std::size_t j) { fs[j] = evaluate(zs[j], cols[j]); });
    J.resize(values(), n);
    for (Eigen::Index j = 0; j < n; ++j) {
      J.col(j) = (cols[j] - r0) / hs[j];
      note(zs[j], fs[j]);
    }
    last_.clear();
    return 0;
  }

  // the start, simulated by the caller: the best so far, not counted
  void note_start(const Eigen::VectorXd& z, const std::vector<double>& x, double f) {
    best = f;
    best_z = z;
    best_x = x;
  }

  long evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  Eigen::VectorXd best_z;

 private:
  // counts a simulation and keeps the best (in the order of the calls, so the result does not depend
  // on the threads)
  void note(const Eigen::VectorXd& z, double f) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++evaluations;
    if (f < best) {
      best = f;
      best_x = x_of(z);
      best_z = z;
    }
  }

  const Problem& p_;
  std::vector<std::size_t> layout_;
  unsigned threads_;
  long budget_;
  std::mutex mutex_;
  std::map<std::vector<double>, Eigen::VectorXd> last_;  // residuals of the points since the last Jacobian
};

}  // namespace

PolishResult polish_least_squares(const Problem& p, const std::vector<double>& x0, long budget, double target,
                                  unsigned threads,
                                  const std::function<void(long, double, const std::vector<double>&)>& progress) {
  if (!p.least_squares) throw std::invalid_argument("the least-squares polish needs a problem with residuals");
  const std::size_t n = x0.size();
  Eigen::VectorXd z(n);
  for (std::size_t k = 0; k < n; ++k)
    z[k] = p.upper[k] > p.lower[k] ? z_of((x0[k] - p.lower[k]) / (p.upper[k] - p.lower[k])) : 0.0;
  std::vector<std::vector<double>> blocks;
  const double f0 = p.least_squares(x0, blocks);
  PolishResult res{x0, f0, 1};
  if (blocks.empty()) return res;  // the start itself failed: nothing to linearise
  std::vector<std::size_t> layout;
  for (const auto& b : blocks) layout.push_back(b.size() + b.size() / 4 + 1);
  Residuals fn(p, layout, threads, budget - 1);
  Eigen::VectorXd r0;
  fn.laid_out(f0, blocks, r0);  // the start's residuals: lm's first evaluation, not simulated again
  fn.remember(z, r0);
  fn.note_start(z, x0, f0);
  auto room = [&] { return 1 + fn.evaluations + static_cast<long>(n) <= budget && !(target > 0 && fn.best <= target); };
  // lm ends when its steps stop reducing the residuals; it starts afresh from the best point (with its
  // trust region reset) for as long as the last start gained something
  for (double before = std::numeric_limits<double>::infinity(); room() && fn.best < before;) {
    before = fn.best;
    z = fn.best_z;
    Eigen::LevenbergMarquardt<Residuals> lm(fn);
    lm.setXtol(1e-10);
    lm.setFtol(1e-10);
    lm.setGtol(0);
    lm.setFactor(1.0);
    lm.setMaxfev(std::numeric_limits<int>::max());
    if (lm.minimizeInit(z) != Eigen::LevenbergMarquardtSpace::NotStarted) break;
    while (room()) {
      const auto status = lm.minimizeOneStep(z);
      if (progress) progress(res.evaluations + fn.evaluations, fn.best, fn.best_x);
      if (status != Eigen::LevenbergMarquardtSpace::Running) break;
    }
  }
  res.evaluations += fn.evaluations;
  res.best = fn.best;
  res.best_x = fn.best_x;
  return res;
}

}  // namespace kanegen::fit
