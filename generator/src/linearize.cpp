// Linearisation about an operating point: forward-mode derivatives through the intermediates.
#include "kanegen/gen/linearize.h"

#include <algorithm>
#include <chrono>

#include <Eigen/Eigenvalues>

#include "dual.h"
#include "kanegen/gen/constraints.h"
#include "linear_solve.h"

namespace kanegen::gen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// GiNaC's working precision for one scope
struct Precision {
  explicit Precision(long digits) : saved(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~Precision() { GiNaC::Digits = saved; }
  long saved;
};

std::vector<numeric> numbers(const std::vector<double>& x) {
  std::vector<numeric> out;
  for (double v : x) out.push_back(working_number(v));
  return out;
}

Matrix to_double(const NumMatrix& m) {
  Matrix out(m.size());
  for (size_t i = 0; i < m.size(); ++i)
    for (const auto& x : m[i]) out[i].push_back(x.to_double());
  return out;
}

NumMatrix zeros(size_t rows, size_t cols) { return NumMatrix(rows, std::vector<numeric>(cols, 0)); }

NumMatrix product(const NumMatrix& a, const NumMatrix& b) {
  NumMatrix c = zeros(a.size(), b.empty() ? 0 : b[0].size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t k = 0; k < b.size(); ++k)
      if (!a[i][k].is_zero())
        for (size_t j = 0; j < c[i].size(); ++j) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// columns [from, from + n) of a
NumMatrix columns(const NumMatrix& a, size_t from, size_t n) {
  NumMatrix out(a.size());
  for (size_t i = 0; i < a.size(); ++i) out[i].assign(a[i].begin() + from, a[i].begin() + from + n);
  return out;
}

std::vector<std::complex<double>> eigenvalues(const Matrix& a) {
  const Eigen::Index n = static_cast<Eigen::Index>(a.size());
  std::vector<std::complex<double>> out;
  if (n == 0) return out;
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = a[i][j];
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
  for (Eigen::Index i = 0; i < n; ++i) out.push_back(es.eigenvalues()(i));
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return out;
}

class Linearizer {
 public:
  Linearizer(const System& s, const Equations& eq, const OperatingPoint& at) : s_(s), eq_(eq), at_(at) {
    std::vector<bool> dependent(s.q.size(), false);
    for (int d : eq.dependent_coordinates) dependent[d] = true;
    for (size_t i = 0; i < s.q.size(); ++i)
      (dependent[i] ? qd_ : qi_).push_back(static_cast<int>(i));
  }

  Linearization run() {
    Linearization out;
    for (int i : qi_) out.q_names.push_back(s_.q_names[i]);
    out.u_names = s_.u_names;
    out.r_names = s_.r_names;
    q_ = solve_configuration(s_, eq_, numbers(at_.q), working_number(at_.t), numbers(at_.p));
    for (const auto& x : q_) out.q.push_back(x.to_double());
    evaluate();
    out.udot.clear();
    for (const auto& x : udot_) out.udot.push_back(x.to_double());
    for (const auto& x : u_dependent_) out.u_dependent.push_back(x.to_double());
    assemble(out);
    out.eigenvalues = eigenvalues(out.A);
    return out;
  }

 private:
  size_t nq() const { return s_.q.size(); }
  size_t nu() const { return s_.u.size(); }
  size_t nr() const { return s_.r.size(); }

  // values and derivatives by (q, u, r) of M, F, G and the configuration constraints
  void evaluate() {
    std::map<ex, numeric, GiNaC::ex_is_less> leaves;
    std::vector<ex> vars;
    for (size_t i = 0; i < nq(); ++i) leaves[s_.q[i]] = q_[i], vars.push_back(s_.q[i]);
    for (size_t i = 0; i < nu(); ++i) leaves[s_.u[i]] = working_number(at_.u[i]), vars.push_back(s_.u[i]);
    for (size_t i = 0; i < nr(); ++i) leaves[s_.r[i]] = working_number(at_.r[i]), vars.push_back(s_.r[i]);
    for (size_t i = 0; i < s_.p.size(); ++i) leaves[s_.p[i]] = working_number(at_.p[i]);
    for (const auto& ud : s_.udot) leaves[ud] = 0;
    leaves[s_.t] = working_number(at_.t);
    DualEvaluator f(eq_, leaves, vars);
    const size_t n = nu(), nx = vars.size();
    NumMatrix M = zeros(n, n), Fv = zeros(n, 1);
    std::vector<Dual> Md(n * n), Fd(n);
    for (size_t k = 0; k < n * n; ++k) {
      Md[k] = f(eq_.mass_matrix[k]);
      M[k / n][k % n] = Md[k].v;
    }
    for (size_t i = 0; i < n; ++i) {
      Fd[i] = f(eq_.forcing[i]);
      Fv[i][0] = Fd[i].v;
    }
    NumMatrix ud = solve_linear(M, Fv);
    udot_.clear();
    for (size_t i = 0; i < n; ++i) udot_.push_back(ud[i][0]);
    // dF - dM u0'
    JF_ = zeros(n, nx);
    for (size_t i = 0; i < n; ++i)
      for (size_t x = 0; x < nx; ++x) {
        numeric v = Fd[i].d[x];
        for (size_t j = 0; j < n; ++j) v -= Md[i * n + j].d[x] * udot_[j];
        JF_[i][x] = v;
      }
    M_ = M;
    JG_ = zeros(nq(), nx);
    for (size_t i = 0; i < nq(); ++i) JG_[i] = f(eq_.kinematics[i]).d;
    Jc_ = zeros(eq_.configuration_constraints.size(), nx);
    for (size_t k = 0; k < Jc_.size(); ++k) Jc_[k] = f(eq_.configuration_constraints[k]).d;
    u_dependent_.clear();
    for (const auto& u : s_.u_dependent) u_dependent_.push_back(f(u).v);
  }

  // P (nq x nqi): dq = P dq_i on the configuration constraints
  NumMatrix tangent() const {
    NumMatrix P = zeros(nq(), qi_.size());
    for (size_t c = 0; c < qi_.size(); ++c) P[qi_[c]][c] = 1;
    if (qd_.empty()) return P;
    NumMatrix Jd = zeros(Jc_.size(), qd_.size()), Ji = zeros(Jc_.size(), qi_.size());
    for (size_t k = 0; k < Jc_.size(); ++k) {
      for (size_t c = 0; c < qd_.size(); ++c) Jd[k][c] = Jc_[k][qd_[c]];
      for (size_t c = 0; c < qi_.size(); ++c) Ji[k][c] = -Jc_[k][qi_[c]];
    }
    NumMatrix S = solve_linear(Jd, Ji);
    for (size_t k = 0; k < qd_.size(); ++k) P[qd_[k]] = S[k];
    return P;
  }

  void assemble(Linearization& out) const {
    const size_t n = nu(), ni = qi_.size(), nx = ni + n;
    NumMatrix P = tangent();
    NumMatrix Fq = product(columns(JF_, 0, nq()), P), Fu = columns(JF_, nq(), n), Fr = columns(JF_, nq() + n, nr());
    NumMatrix Gi(ni);
    for (size_t c = 0; c < ni; ++c) Gi[c] = JG_[qi_[c]];
    NumMatrix Gq = product(columns(Gi, 0, nq()), P), Gu = columns(Gi, nq(), n), Gr = columns(Gi, nq() + n, nr());
    NumMatrix Aq = solve_linear(M_, Fq), Au = solve_linear(M_, Fu), Ar = solve_linear(M_, Fr);
    NumMatrix A = zeros(nx, nx), B = zeros(nx, nr());
    for (size_t i = 0; i < ni; ++i) {
      for (size_t j = 0; j < ni; ++j) A[i][j] = Gq[i][j];
      for (size_t j = 0; j < n; ++j) A[i][ni + j] = Gu[i][j];
      for (size_t j = 0; j < nr(); ++j) B[i][j] = Gr[i][j];
    }
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < ni; ++j) A[ni + i][j] = Aq[i][j];
      for (size_t j = 0; j < n; ++j) A[ni + i][ni + j] = Au[i][j];
      for (size_t j = 0; j < nr(); ++j) B[ni + i][j] = Ar[i][j];
    }
    out.A = to_double(A);
    out.B = to_double(B);
    out.M = to_double(M_);
    NumMatrix C = Fu, K = Fq;
    for (auto& row : C)
      for (auto& x : row) x = -x;
    for (auto& row : K)
      for (auto& x : row) x = -x;
    out.C = to_double(C);
    out.K = to_double(K);
    out.H = to_double(Fr);
  }

  const System& s_;
  const Equations& eq_;
  const OperatingPoint& at_;
  std::vector<int> qi_, qd_;
  std::vector<numeric> q_, udot_, u_dependent_;
  NumMatrix M_, JF_, JG_, Jc_;
};

}  // namespace

Linearization linearize(const System& system, const Equations& equations, const OperatingPoint& at) {
  auto start = std::chrono::steady_clock::now();
  Precision digits(40);
  Linearization out = Linearizer(system, equations, at).run();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace kanegen::gen
