// Constraints: rolling contact rows, the reduction to independent speeds, consistent configurations.
#include "kanegen/gen/constraints.h"

#include <random>

#include <fmt/format.h>

#include "chain_rule.h"
#include "dual.h"
#include "linear_solve.h"
#include "vec3.h"

namespace kanegen::gen {

using GiNaC::ex;
using GiNaC::numeric;
using namespace vec3;

RollingContact rolling_contact(const Constraint& c, const Mat3& R, const Vec3& w, const Vec3& r_centre,
                               const Vec3& v_centre) {
  // the disc's axis a and the plane's downward normal n, newtonian; e = (n - (n.a) a) / |...|
  Vec3 a{R[0][c.axis], R[1][c.axis], R[2][c.axis]};
  Vec3 n = zero3();
  n[c.normal_axis] = -c.normal_sign;
  ex na = dot(n, a);
  Vec3 e = scale(1 / GiNaC::sqrt(1 - na * na), sub(n, scale(na, a)));
  Vec3 re = scale(c.radius, e);
  return {add(r_centre, re), add(v_centre, cross(mul(R, w), re))};
}

namespace {

using Leaves = std::map<ex, numeric, GiNaC::ex_is_less>;

// every leaf symbol of the system at the model's values: q, u (and u') as given, t, r = 0, p
Leaves leaves_at(const System& s, const std::vector<numeric>& q, const numeric& t, const std::vector<numeric>& p) {
  Leaves v;
  for (size_t i = 0; i < s.q.size(); ++i) v[s.q[i]] = q[i];
  for (size_t i = 0; i < s.u.size(); ++i) v[s.u[i]] = working_number(s.u_initial[i]);
  for (const auto& ud : s.udot) v[ud] = 0;
  for (const auto& r : s.r) v[r] = 0;
  for (size_t i = 0; i < s.p.size(); ++i) v[s.p[i]] = p[i];
  v[s.t] = t;
  return v;
}

std::vector<numeric> working_numbers(const std::vector<double>& x) {
  std::vector<numeric> out;
  for (double v : x) out.push_back(working_number(v));
  return out;
}

// Gaussian elimination on B u_d = rhs with intermediates for every step; the row pivots are the
// largest entries of Bn, B's values at one state (the same steps in numbers alongside)
std::vector<ex> eliminate(IntermediateTable& table, std::vector<std::vector<ex>> B, std::vector<ex> rhs,
                          NumMatrix Bn) {
  const size_t m = B.size();
  for (size_t col = 0; col < m; ++col) {
    size_t piv = col;
    for (size_t r = col + 1; r < m; ++r)
      if (GiNaC::abs(Bn[r][col]) > GiNaC::abs(Bn[piv][col])) piv = r;
    if (GiNaC::abs(Bn[piv][col]) < numeric(1, 1000000000))
      throw std::runtime_error("the velocity constraints do not determine the dependent speeds at the initial state "
                               "(their rows are dependent there)");
    std::swap(B[piv], B[col]);
    std::swap(rhs[piv], rhs[col]);
    std::swap(Bn[piv], Bn[col]);
    for (size_t r = col + 1; r < m; ++r) {
      if (B[r][col].is_zero()) continue;
      ex f = table.define(B[r][col] / B[col][col]);
      numeric fn = Bn[r][col] / Bn[col][col];
      for (size_t c = col + 1; c < m; ++c) {
        B[r][c] = table.define(B[r][c] - f * B[col][c]);
        Bn[r][c] -= fn * Bn[col][c];
      }
      rhs[r] = table.define(rhs[r] - f * rhs[col]);
      B[r][col] = 0;
      Bn[r][col] = 0;
    }
  }
  std::vector<ex> x(m);
  for (size_t col = m; col-- > 0;) {
    ex s = rhs[col];
    for (size_t j = col + 1; j < m; ++j) s -= B[col][j] * x[j];
    x[col] = table.define(s / B[col][col]);
  }
  return x;
}

// the reduction's steps on one system
class Reduction {
 public:
  Reduction(System& s, Equations& eq) : s_(s), eq_(eq), table_(eq), n_(s.u.size()) {
    std::vector<bool> dep(n_, false);
    for (int d : eq.dependent_speeds) dep[d] = true;
    for (size_t k = 0; k < n_; ++k)
      if (!dep[k]) ind_.push_back(static_cast<int>(k));
    dep_ = eq.dependent_speeds;
  }

  void run() {
    consistent_initial_configuration();
    solve_dependent_speeds();
    dependent_coefficients();
    project();
    reduce_system();
    sort_intermediates(eq_);
  }

 private:
  void consistent_initial_configuration() {
    std::vector<numeric> q = solve_configuration(s_, eq_, working_numbers(s_.q_initial), 0, working_numbers(s_.p_defaults));
    for (size_t i = 0; i < q.size(); ++i) s_.q_initial[i] = q[i].to_double();
  }

  // u_d = solution of B_d u_d = -(velocity constraints at u_d = 0), as intermediates named u_d
  void solve_dependent_speeds() {
    const size_t m = dep_.size();
    std::vector<std::vector<ex>> B(m, std::vector<ex>(m));
    for (size_t c = 0; c < m; ++c) {
      Derivative d(table_, {{s_.u[dep_[c]], 1}});
      for (size_t r = 0; r < m; ++r) B[r][c] = table_.define(d(eq_.velocity_constraints[r]));
    }
    GiNaC::exmap zero;
    for (int d : dep_) zero[s_.u[d]] = 0;
    Substitution at_zero(table_, zero);
    std::vector<ex> rhs(m);
    for (size_t r = 0; r < m; ++r) rhs[r] = table_.define(-at_zero(eq_.velocity_constraints[r]));
    NumMatrix Bn = pivot_values(B);
    std::vector<ex> x = eliminate(table_, B, rhs, Bn);
    for (size_t c = 0; c < m; ++c) table_.add(s_.u[dep_[c]], x[c]);
  }

  // B's values at the initial state; where it cannot be evaluated there (a coordinate at a
  // singular value) or a dependent speed's column is zero, at a fixed pseudo-random state
  NumMatrix pivot_values(const std::vector<std::vector<ex>>& B) {
    auto values = [&](const Leaves& at) {
      DualEvaluator f(eq_, at, {});
      NumMatrix n(B.size(), std::vector<numeric>(B.size()));
      for (size_t r = 0; r < B.size(); ++r)
        for (size_t c = 0; c < B.size(); ++c) n[r][c] = f(B[r][c]).v;
      return n;
    };
    auto zero_column = [&](const NumMatrix& n) -> int {
      for (size_t c = 0; c < B.size(); ++c) {
        bool nonzero = false;
        for (size_t r = 0; r < B.size(); ++r) nonzero = nonzero || !n[r][c].is_zero();
        if (!nonzero) return static_cast<int>(c);
      }
      return -1;
    };
    try {
      NumMatrix n = values(leaves_at(s_, working_numbers(s_.q_initial), 0, working_numbers(s_.p_defaults)));
      if (zero_column(n) < 0) return n;
    } catch (const std::runtime_error&) {
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> d(0.2, 1.3);
    std::vector<double> q(s_.q.size()), p = s_.p_defaults;
    for (auto& x : q) x = d(rng);
    for (auto& x : p)
      if (x == 0) x = d(rng);
    Leaves at = leaves_at(s_, working_numbers(q), 0, working_numbers(p));
    for (const auto& u : s_.u) at[u] = working_number(d(rng));
    NumMatrix n = values(at);
    if (int c = zero_column(n); c >= 0)
      throw std::runtime_error(fmt::format("the dependent speed '{}' is in none of the velocity constraints",
                                           s_.u_names[dep_[c]]));
    return n;
  }

  // A = du_d/du_i and a_d, the velocity part of u_d' (q' = G, u_i' = 0)
  void dependent_coefficients() {
    const size_t m = dep_.size();
    A_.assign(m, std::vector<ex>(ind_.size()));
    for (size_t i = 0; i < ind_.size(); ++i) {
      Derivative d(table_, {{s_.u[ind_[i]], 1}});
      for (size_t c = 0; c < m; ++c) A_[c][i] = table_.define(d(s_.u[dep_[c]]));
    }
    GiNaC::exmap rates{{s_.t, 1}};
    for (size_t j = 0; j < s_.q.size(); ++j) rates[s_.q[j]] = eq_.kinematics[j];
    for (int i : ind_) rates[s_.u[i]] = 0;
    Derivative dt(table_, rates);
    a_.resize(m);
    for (size_t c = 0; c < m; ++c) a_[c] = table_.define(dt(s_.u[dep_[c]]));
    // u_d' for outputs that use the accelerations
    for (size_t c = 0; c < m; ++c) {
      ex e = a_[c];
      for (size_t i = 0; i < ind_.size(); ++i) e += A_[c][i] * s_.udot[ind_[i]];
      table_.add(s_.udot[dep_[c]], e);
    }
  }

  // C^T M C and C^T (F - M a)
  void project() {
    const size_t ni = ind_.size(), m = dep_.size();
    auto M = [&](int r, int c) { return eq_.mass_matrix[r * n_ + c]; };
    std::vector<std::vector<ex>> CtM(ni, std::vector<ex>(n_));
    for (size_t i = 0; i < ni; ++i)
      for (size_t k = 0; k < n_; ++k) {
        ex e = M(ind_[i], static_cast<int>(k));
        for (size_t c = 0; c < m; ++c) e += A_[c][i] * M(dep_[c], static_cast<int>(k));
        CtM[i][k] = table_.define(e);
      }
    std::vector<ex> Mr(ni * ni), Fr(ni);
    for (size_t i = 0; i < ni; ++i) {
      for (size_t j = 0; j <= i; ++j) {
        ex e = CtM[i][ind_[j]];
        for (size_t c = 0; c < m; ++c) e += CtM[i][dep_[c]] * A_[c][j];
        Mr[i * ni + j] = Mr[j * ni + i] = table_.define(e);
      }
      ex f = eq_.forcing[ind_[i]];
      for (size_t c = 0; c < m; ++c) f += A_[c][i] * eq_.forcing[dep_[c]] - CtM[i][dep_[c]] * a_[c];
      Fr[i] = table_.define(f);
    }
    eq_.mass_matrix = std::move(Mr);
    eq_.forcing = std::move(Fr);
  }

  void reduce_system() {
    System& s = s_;
    std::vector<GiNaC::realsymbol> u, udot;
    std::vector<std::string> names;
    std::vector<double> initial;
    for (int i : ind_) {
      u.push_back(s.u[i]);
      udot.push_back(s.udot[i]);
      names.push_back(s.u_names[i]);
      initial.push_back(s.u_initial[i]);
    }
    for (int d : dep_) {
      s.u_dependent.push_back(s.u[d]);
      s.udot_dependent.push_back(s.udot[d]);
      s.u_dependent_names.push_back(s.u_names[d]);
    }
    s.u = std::move(u);
    s.udot = std::move(udot);
    s.u_names = std::move(names);
    s.u_initial = std::move(initial);
  }

  System& s_;
  Equations& eq_;
  IntermediateTable table_;
  size_t n_;
  std::vector<int> ind_, dep_;
  std::vector<std::vector<ex>> A_;
  std::vector<ex> a_;
};

}  // namespace

void reduce_to_independent_speeds(System& system, Equations& equations) {
  if (equations.dependent_speeds.empty()) return;
  try {
    Reduction(system, equations).run();
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const ModelError*>(&e)) throw;
    const SourceLoc at = system.constraints.empty() ? SourceLoc{system.source, 1, 1} : system.constraints.front().loc;
    throw ModelError(at, e.what());
  }
}

std::vector<numeric> solve_configuration(const System& system, const Equations& equations, std::vector<numeric> q,
                                         const numeric& t, const std::vector<numeric>& p) {
  const auto& fc = equations.configuration_constraints;
  const auto& qd = equations.dependent_coordinates;
  if (fc.empty()) return q;
  std::vector<ex> vars;
  for (int i : qd) vars.push_back(system.q[i]);
  const numeric tol = GiNaC::ex_to<numeric>(GiNaC::pow(ex(10), -(static_cast<long>(GiNaC::Digits) * 4 / 5)));
  for (int iter = 0; iter < 60; ++iter) {
    DualEvaluator f(equations, leaves_at(system, q, t, p), vars);
    NumMatrix J(fc.size(), std::vector<numeric>(fc.size())), r(fc.size(), std::vector<numeric>(1));
    numeric worst = 0;
    for (size_t k = 0; k < fc.size(); ++k) {
      Dual d = f(fc[k]);
      r[k][0] = -d.v;
      J[k] = d.d;
      if (GiNaC::abs(d.v) > worst) worst = GiNaC::abs(d.v);
    }
    if (worst < tol) return q;
    NumMatrix dx = solve_linear(J, r);
    for (size_t k = 0; k < qd.size(); ++k) q[qd[k]] += dx[k][0];
  }
  throw std::runtime_error("the configuration constraints have no solution near the given coordinates (Newton's "
                           "method did not converge)");
}

}  // namespace kanegen::gen
