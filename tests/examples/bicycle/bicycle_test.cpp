// The Whipple bicycle (examples/bicycle/whipple.toml) derived by kanegen with both wheels rolling
// without slip, linearised about upright straight running, against the benchmark of Meijaard,
// Papadopoulos, Ruina and Schwab (2007), Proc. R. Soc. A 463:1955-1982: the matrices M, C1, K0, K2
// and the eigenvalues of Table 2, printed there with 14 decimals (the eigenvalues as transcribed
// in Dale Peterson's Whipple bicycle tests, which reproduce them), and the weave and capsize speeds.
#include <cmath>
#include <cstdlib>
#include <complex>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "benchmark_form.h"
#include "kanegen/gen/autolev.h"
#include "kanegen/gen/constraints.h"
#include "kanegen/gen/pipeline.h"

namespace kanegen::bicycle {
namespace {

struct Derived {
  gen::System system;
  gen::Equations equations;
  BenchmarkForm form;
};

const Derived& derived() {
  static const Derived d = [] {
    Derived out;
    out.system = gen::build_system(gen::load_model_spec(KANEGEN_BICYCLE_MODEL));
    out.equations = gen::kanes_method(out.system);
    gen::reduce_to_independent_speeds(out.system, out.equations);
    out.form = benchmark_form(out.system, out.equations);
    return out;
  }();
  return d;
}

// significant digits that agree (17 when equal; a zero in the paper needs |ours| < 1e-14)
double digits(double ours, double paper) {
  if (paper == 0) return std::fabs(ours) < 1e-14 ? 17 : 0;
  double rel = std::fabs(ours - paper) / std::fabs(paper);
  return rel == 0 ? 17 : std::min(17.0, -std::log10(rel));
}

// the paper's matrices
const Mat2 kM{{{80.81722, 2.31941332208709}, {2.31941332208709, 0.29784188199686}}};
const Mat2 kC1{{{0, 33.86641391492494}, {-0.85035641456978, 1.68540397397560}}};
const Mat2 kK0{{{-80.95, -2.59951685249872}, {-2.59951685249872, -0.80329488458618}}};
const Mat2 kK2{{{0, 76.59734589573222}, {0, 2.65431523794604}}};

void expect_matrix(const char* name, const Mat2& ours, const Mat2& paper) {
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      double d = digits(ours[i][j], paper[i][j]);
      std::printf("%-2s[%d][%d]  ours % .16e  paper % .14f  digits %.1f\n", name, i, j, ours[i][j], paper[i][j], d);
      // the paper's 14 decimals: within half a unit of the last (and the doubles' own rounding)
      EXPECT_LE(std::fabs(ours[i][j] - paper[i][j]), 0.5e-14 + 4e-16 * std::fabs(paper[i][j]))
          << name << "[" << i << "][" << j << "]";
      EXPECT_GE(d, 12) << name << "[" << i << "][" << j << "]";
    }
}

TEST(Bicycle, MatricesAgreeWithThePaper) {
  const BenchmarkForm& f = derived().form;
  expect_matrix("M", f.M, kM);
  expect_matrix("C1", f.C1, kC1);
  expect_matrix("K0", f.K0, kK0);
  expect_matrix("K2", f.K2, kK2);
}

// Table 2: the eigenvalues at v = 0, 1, ..., 10 m/s
struct Row {
  double v;
  std::vector<std::complex<double>> values;
};
const std::vector<Row>& table2() {
  using C = std::complex<double>;
  static const std::vector<Row> rows = {
      {0, {C(-5.53094371765393), C(-3.13164324790656), C(3.13164324790656), C(5.53094371765393)}},
      {1, {C(-7.11008014637442), C(-3.13423125066578), C(3.52696170990070, -0.8077402751993),
           C(3.52696170990070, 0.8077402751993)}},
      {2, {C(-8.67387984831735), C(-3.07158645641514), C(2.68234517512745, -1.68066296590675),
           C(2.68234517512745, 1.68066296590675)}},
      {3, {C(-10.35101467245920), C(-2.63366137253667), C(1.70675605663975, -2.31582447384325),
           C(1.70675605663975, 2.31582447384325)}},
      {4, {C(-12.15861426576450), C(-1.42944427361326), C(0.41325331521125, -3.07910818603206),
           C(0.41325331521125, 3.07910818603206)}},
      {5, {C(-14.07838969279820), C(-0.77534188219585, -4.46486771378823), C(-0.77534188219585, 4.46486771378823),
           C(-0.32286642900409)}},
      {6, {C(-16.08537123098030), C(-1.52644486584142, -5.87673060598709), C(-1.52644486584142, 5.87673060598709),
           C(-0.00406690076970)}},
      {7, {C(-18.15788466125262), C(-2.13875644258362, -7.19525913329805), C(-2.13875644258362, 7.19525913329805),
           C(0.10268170574766)}},
      {8, {C(-20.27940894394569), C(-2.69348683581097, -8.46037971396931), C(-2.69348683581097, 8.46037971396931),
           C(0.14327879765713)}},
      {9, {C(-22.43788559040858), C(-3.21675402252485, -9.69377351531791), C(-3.21675402252485, 9.69377351531791),
           C(0.15790184030917)}},
      {10, {C(-24.62459635017404), C(-3.72016840437287, -10.90681139476287), C(-3.72016840437287, 10.90681139476287),
            C(0.16105338653172)}},
  };
  return rows;
}

// the computed eigenvalue nearest to each published one, to 12 significant digits: the table's
// 14 decimals are not all significant (the paper's own matrices, rounded to 14 decimals as
// printed, give eigenvalues that differ from the table in the 13th digit, -18.15788466125177 for
// -18.15788466125262 at 7 m/s)
TEST(Bicycle, EigenvaluesAgreeWithTable2) {
  const BenchmarkForm& f = derived().form;
  for (const Row& row : table2()) {
    std::vector<std::complex<double>> ours = eigenvalues(f, row.v);
    for (const auto& paper : row.values) {
      auto nearest = *std::min_element(ours.begin(), ours.end(), [&](const auto& a, const auto& b) {
        return std::abs(a - paper) < std::abs(b - paper);
      });
      double err = std::abs(nearest - paper);
      std::printf("v %4.1f  ours % .14f %+.14fi  paper % .14f %+.14fi  digits %.1f\n", row.v, nearest.real(),
                  nearest.imag(), paper.real(), paper.imag(), err == 0 ? 17 : -std::log10(err / std::abs(paper)));
      // the table's 14 decimals (13 for one entry), and 12 significant digits
      EXPECT_LE(err, 1e-12 * std::max(1.0, std::abs(paper))) << "v = " << row.v << ", " << paper;
    }
  }
}

TEST(Bicycle, WeaveAndCapsizeSpeedsAgreeWithTable2) {
  const BenchmarkForm& f = derived().form;
  double vw = weave_speed(f), vc = capsize_speed(f);
  std::printf("weave %.15f (paper 4.29238253634111), capsize %.15f (paper 6.02426201538837)\n", vw, vc);
  EXPECT_NEAR(vw, 4.29238253634111, 1e-12 * 4.3);
  EXPECT_NEAR(vc, 6.02426201538837, 1e-12 * 6.0);
  // stable in between, unstable just outside
  auto max_real = [&](double v) {
    double m = -1e300;
    for (const auto& l : eigenvalues(f, v)) m = std::max(m, l.real());
    return m;
  };
  EXPECT_GT(max_real(vw - 0.01), 0);
  EXPECT_LT(max_real(0.5 * (vw + vc)), 0);
  EXPECT_GT(max_real(vc + 0.01), 0);
}

// the whole model's linearisation (ten states: the ignorable coordinates and the rear wheel's
// speed give zero eigenvalues) has the benchmark form's four eigenvalues at 5 m/s
TEST(Bicycle, WholeModelLinearisationHasTheFormsEigenvalues) {
  const Derived& d = derived();
  gen::Linearization l = upright(d.system, d.equations, 5);
  ASSERT_EQ(l.A.size(), 10u);
  int zeros = 0;
  for (const auto& x : l.eigenvalues) zeros += std::abs(x) < 1e-9;
  EXPECT_EQ(zeros, 6);
  for (const auto& want : eigenvalues(d.form, 5)) {
    double best = 1e300;
    for (const auto& x : l.eigenvalues) best = std::min(best, std::abs(x - want));
    EXPECT_LT(best, 1e-11) << want;
  }
  // upright straight running is a steady motion: no acceleration
  for (double a : l.udot) EXPECT_LT(std::fabs(a), 1e-14);
}

// A second formulation: J. K. Moore's Autolev listing of the Whipple bicycle (Whipple.al, from
// his dissertation's code; not in the repository, read from KANEGEN_SHARED_DIR/autolev when
// present; the environment's KANEGEN_SHARED_DIR first): eight coordinates, DEPENDENT rows for both contacts' velocities and the pitch
// constraint's rate, CONSTRAIN(DEPENDENT[u1, u2, u3, u5, u8]); the frame c pitched onto the steer
// axis. Imported by kanegen import-autolev and linearised about upright running with the
// benchmark's values converted to Moore's parameters (d1, d2, d3: offsets along and across the
// steer axis; l1..l4: mass centres in the c and e frames; inertias rotated by the tilt lambda).
TEST(Bicycle, MooresAutolevListingImportedAgreesWithThePaper) {
  const char* shared = std::getenv("KANEGEN_SHARED_DIR");
  const std::string path = std::string(shared ? shared : KANEGEN_SHARED_DIR) + "/autolev/Whipple.al";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (Moore's Whipple.al listing)";
  gen::ModelSpec spec = gen::imported_model_spec(gen::import_autolev(path, gen::AutolevOptions{true}));
  gen::System s = gen::build_system(spec);
  gen::Equations eq = gen::kanes_method(s);
  gen::reduce_to_independent_speeds(s, eq);
  const double w = 1.02, c = 0.08, lam = M_PI / 10, rR = 0.3, rF = 0.35, sl = std::sin(lam), cl = std::cos(lam);
  const double xB = 0.3, zB = -0.9, xH = 0.9, zH = -0.7;
  // a benchmark inertia (xx, zz, xz in the upright axes) in a frame pitched by lambda
  auto rotated = [&](double xx, double zz, double xz) {
    return std::array<double, 3>{xx * cl * cl - 2 * xz * sl * cl + zz * sl * sl, xx * sl * sl + 2 * xz * sl * cl + zz * cl * cl,
                                 (xx - zz) * sl * cl + xz * (cl * cl - sl * sl)};
  };
  auto B = rotated(9.2, 2.8, 2.4), H = rotated(0.05892, 0.00708, -0.00756);
  const std::map<std::string, double> values = {
      {"rf", rF}, {"rr", rR}, {"d1", (w + c) * cl - rR * sl}, {"d2", w * sl + (rR - rF) * cl}, {"d3", -c * cl + rF * sl},
      {"l1", xB * cl - (zB + rR) * sl}, {"l2", xB * sl + (zB + rR) * cl}, {"l3", (xH - w) * cl - (zH + rF) * sl},
      {"l4", (xH - w) * sl + (zH + rF) * cl}, {"g", 9.81}, {"mc", 85}, {"md", 2}, {"me", 4}, {"mf", 3},
      {"ic11", B[0]}, {"ic22", 11}, {"ic33", B[1]}, {"ic31", B[2]}, {"id11", 0.0603}, {"id22", 0.12},
      {"ie11", H[0]}, {"ie22", 0.06}, {"ie33", H[1]}, {"ie31", H[2]}, {"if11", 0.1405}, {"if22", 0.28}};
  std::vector<double> p = s.p_defaults;
  for (const auto& [name, value] : values) p[index_of(s.p_names, name)] = value;
  Names n;
  n.roll = "q4";
  n.steer = "q7";
  n.roll_rate = "u4";
  n.steer_rate = "u7";
  n.rear_wheel_rate = "u6";
  n.rear_radius = "rr";
  n.upright_q = {{"q5", lam}};
  BenchmarkForm f = benchmark_form(s, eq, n, p);
  expect_matrix("M", f.M, kM);
  expect_matrix("C1", f.C1, kC1);
  expect_matrix("K0", f.K0, kK0);
  expect_matrix("K2", f.K2, kK2);
}

}  // namespace
}  // namespace kanegen::bicycle
