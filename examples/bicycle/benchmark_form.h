// The Whipple bicycle's linearised equations in the form of Meijaard et al. (2007), eq. (3.9):
//   M q'' + v C1 q' + (g K0 + v^2 K2) q = f,   q = (roll phi, steer delta)
// from kanegen's linearisation of the model (examples/bicycle/whipple.toml) about upright straight
// running: the mechanical form M, C(v), K(v) in the independent speeds (roll, rear wheel, steer
// rates, each its coordinate's rate), its roll and steer rows and columns, C(v) = v C1 and
// K(v) = g K0 + v^2 K2 separated by linearising at v = 0 and v = 1 m/s.
#pragma once

#include <array>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "kanegen/gen/linearize.h"

namespace kanegen::bicycle {

using Mat2 = std::array<std::array<double, 2>, 2>;

struct BenchmarkForm {
  Mat2 M, C1, K0, K2;
  double g = 9.81;
  double linearize_seconds = 0;  // the two linearisations
};

inline int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  throw std::runtime_error("the bicycle model has no independent '" + name + "'");
}

// the names a bicycle model gives its roll, steer and rear wheel (whipple.toml's by default), and
// coordinates that are not zero upright (a pitch measured from the steer axis, say)
struct Names {
  std::string roll = "phi", steer = "delta", roll_rate = "u_phi", steer_rate = "u_delta";
  std::string rear_wheel_rate = "u_thetaR", rear_radius = "rR", gravity = "g";
  std::vector<std::pair<std::string, double>> upright_q;
};

// upright straight running at forward speed v: the rear wheel turns at -v / rR (y to the right);
// p (np): the parameters (empty: the model's defaults)
inline gen::Linearization upright(const gen::System& s, const gen::Equations& eq, double v, const Names& n = {},
                                  const std::vector<double>& p = {}) {
  gen::OperatingPoint at;
  at.q.assign(s.q.size(), 0.0);
  for (const auto& [name, value] : n.upright_q) at.q[index_of(s.q_names, name)] = value;
  at.u.assign(s.u.size(), 0.0);
  at.r.assign(s.r.size(), 0.0);
  at.p = p.empty() ? s.p_defaults : p;
  at.u[index_of(s.u_names, n.rear_wheel_rate)] = -v / at.p[index_of(s.p_names, n.rear_radius)];
  return gen::linearize(s, eq, at);
}

inline BenchmarkForm benchmark_form(const gen::System& s, const gen::Equations& eq, const Names& n = {},
                                    const std::vector<double>& p = {}) {
  gen::Linearization at0 = upright(s, eq, 0, n, p), at1 = upright(s, eq, 1, n, p);
  BenchmarkForm f;
  f.g = (p.empty() ? s.p_defaults : p)[index_of(s.p_names, n.gravity)];
  f.linearize_seconds = at0.seconds + at1.seconds;
  const int u[2] = {index_of(at0.u_names, n.roll_rate), index_of(at0.u_names, n.steer_rate)};
  const int q[2] = {index_of(at0.q_names, n.roll), index_of(at0.q_names, n.steer)};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      f.M[i][j] = at0.M[u[i]][u[j]];
      f.C1[i][j] = at1.C[u[i]][u[j]];
      f.K0[i][j] = at0.K[u[i]][q[j]] / f.g;
      f.K2[i][j] = at1.K[u[i]][q[j]] - at0.K[u[i]][q[j]];
    }
  return f;
}

// the eigenvalues of the form's first-order system at speed v, by real part then imaginary part
inline std::vector<std::complex<double>> eigenvalues(const BenchmarkForm& f, double v) {
  Eigen::Matrix2d M, C, K;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      M(i, j) = f.M[i][j];
      C(i, j) = v * f.C1[i][j];
      K(i, j) = f.g * f.K0[i][j] + v * v * f.K2[i][j];
    }
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity();
  A.bottomLeftCorner<2, 2>() = -M.inverse() * K;
  A.bottomRightCorner<2, 2>() = -M.inverse() * C;
  Eigen::EigenSolver<Eigen::Matrix4d> es(A, false);
  std::vector<std::complex<double>> out;
  for (int i = 0; i < 4; ++i) out.push_back(es.eigenvalues()(i));
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

// coefficients a0..a4 of det(s^2 M + s v C1 + g K0 + v^2 K2)
inline std::array<long double, 5> characteristic(const BenchmarkForm& f, long double v) {
  auto det = [](long double a, long double b, long double c, long double d) { return a * d - b * c; };
  Mat2 C, K;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      C[i][j] = static_cast<double>(v) * f.C1[i][j];
      K[i][j] = f.g * f.K0[i][j] + static_cast<double>(v * v) * f.K2[i][j];
    }
  auto mixed = [](const Mat2& a, const Mat2& b) {
    return static_cast<long double>(a[0][0]) * b[1][1] + static_cast<long double>(a[1][1]) * b[0][0] -
           static_cast<long double>(a[0][1]) * b[1][0] - static_cast<long double>(a[1][0]) * b[0][1];
  };
  const auto& M = f.M;
  return {det(K[0][0], K[0][1], K[1][0], K[1][1]), mixed(C, K), mixed(M, K) + det(C[0][0], C[0][1], C[1][0], C[1][1]),
          mixed(M, C), det(M[0][0], M[0][1], M[1][0], M[1][1])};
}

// the root of h in [lo, hi] by bisection (h changes sign there)
template <class H>
double bisect(H h, double lo, double hi) {
  long double hl = h(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    double mid = 0.5 * (lo + hi);
    long double hm = h(mid);
    if ((hm < 0) == (hl < 0)) {
      lo = mid;
      hl = hm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// the weave speed: a complex pair crosses the imaginary axis (Hurwitz determinant a1 a2 a3 -
// a0 a3^2 - a1^2 a4 = 0), the first such speed above the bifurcation of the real roots
inline double weave_speed(const BenchmarkForm& f, double lo = 3, double hi = 5) {
  return bisect([&](double v) {
    auto a = characteristic(f, v);
    return a[1] * a[2] * a[3] - a[0] * a[3] * a[3] - a[1] * a[1] * a[4];
  }, lo, hi);
}

// the capsize speed: a real root crosses zero (a0 = det K(v) = 0)
inline double capsize_speed(const BenchmarkForm& f, double lo = 5, double hi = 8) {
  return bisect([&](double v) { return characteristic(f, v)[0]; }, lo, hi);
}

}  // namespace kanegen::bicycle
