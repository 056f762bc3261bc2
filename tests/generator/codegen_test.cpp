// Code emission: deterministic text; the printed code computes what the symbolic equations say.
#include <gtest/gtest.h>

#include <random>

#include "jit.h"
#include "kanegen/dynamics.h"
#include "kanegen/gen/pipeline.h"
#include "numeric_eval.h"

#ifndef KANEGEN_SOURCE_DIR
#error "KANEGEN_SOURCE_DIR must be defined"
#endif

namespace kanegen::gen {
namespace {

std::string model_path(const std::string& name) {
  return std::string(KANEGEN_SOURCE_DIR) + "/models/" + name + "/" + name + ".toml";
}

TEST(Codegen, DeterministicAcrossSymbolOrder) {
  std::string a = generate_model(model_path("double_pendulum")).code.source;
  // perturb GiNaC's symbol serial numbers and memory layout, then generate again
  std::vector<GiNaC::symbol> junk;
  for (int i = 0; i < 1000; ++i) junk.emplace_back("junk" + std::to_string(i));
  GiNaC::ex sink = 0;
  for (auto& s : junk) sink += GiNaC::sin(s) * s;
  std::string b = generate_model(model_path("double_pendulum")).code.source;
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("do not edit"), std::string::npos);
}

// compiled code == GiNaC's numeric evaluation of the same equations, at random states
void check_against_symbolic(const std::string& name) {
  GeneratedModel g = generate_model(model_path(name));
  auto lib = cli::compile_and_load(g.code.source, g.system.name);
  Model m(lib->abi());
  Data d(m);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> q(m.nq()), u(m.nu()), r(m.nr()), p = m.default_parameters();
    for (auto& x : q) x = U(rng);
    for (auto& x : u) x = U(rng);
    for (auto& x : r) x = U(rng);
    ASSERT_TRUE(forward_dynamics(m, d, 0.3, q.data(), u.data(), r.data(), p.data()));
    std::vector<double> udot(d.udot.data(), d.udot.data() + m.nu());
    m.abi().outputs(0.3, q.data(), u.data(), udot.data(), r.data(), p.data(), d.y.data());
    auto n = testing::evaluate(g.system, g.equations, 0.3, q, u, udot, r, p);
    auto close = [](double a, double b) { return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(b)); };
    for (int i = 0; i < m.nu() * m.nu(); ++i) EXPECT_PRED2(close, d.M.data()[i], n.M[i]) << name << " M " << i;
    for (int i = 0; i < m.nu(); ++i) EXPECT_PRED2(close, d.F[i], n.F[i]) << name << " F " << i;
    for (int i = 0; i < m.nq(); ++i) EXPECT_PRED2(close, d.qdot[i], n.G[i]) << name << " G " << i;
    for (int i = 0; i < m.ny(); ++i) EXPECT_PRED2(close, d.y[i], n.y[i]) << name << " y " << m.output_names()[i];
  }
}

// the unrolled sparse Cholesky against Eigen's dense one, and its failure on a matrix that is not
// positive definite
TEST(Codegen, UnrolledCholeskySolveMatchesDenseSolve) {
  for (const char* name : {"double_pendulum", "rigid_body_3d", "drop_jump/compliant", "drop_jump/pin"}) {
    std::string n = name;
    std::string path = std::string(KANEGEN_SOURCE_DIR) + "/models/" +
                       (n.find('/') == std::string::npos ? n + "/" + n + ".toml" : n + ".toml");
    GeneratedModel g = generate_model(path);
    auto lib = cli::compile_and_load(g.code.source, g.system.name);
    Model m(lib->abi());
    ASSERT_NE(m.abi().solve_mass_matrix, nullptr);
    Data d(m);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-0.5, 0.5);
    // both are backward stable: compare backward errors |M x - b| / (|M| |x| + |b|), which do not
    // depend on the conditioning of M (the drop-jump models' M spans masses from 0.05 to 30 kg)
    double worst = 0, worst_eigen = 0, worst_forward = 0;
    auto backward = [](const Eigen::MatrixXd& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
      return (A * x - b).cwiseAbs().maxCoeff() /
             (A.cwiseAbs().maxCoeff() * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff());
    };
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> q(m.nq()), u(m.nu()), r(m.nr(), 0.0), p = m.default_parameters();
      for (auto& x : q) x = U(rng);
      for (auto& x : u) x = U(rng);
      m.abi().mass_matrix_forcing(0, q.data(), u.data(), r.data(), p.data(), d.M.data(), d.F.data());
      Eigen::MatrixXd M = d.M;
      // the M-only entry point gives the same M
      std::vector<double> M_only(m.nu() * m.nu());
      m.abi().mass_matrix(0, q.data(), p.data(), M_only.data());
      for (int k = 0; k < m.nu() * m.nu(); ++k) ASSERT_EQ(M_only[k], d.M.data()[k]) << name << " " << k;
      Eigen::VectorXd want = M.llt().solve(d.F), got = d.F;
      ASSERT_EQ(m.abi().solve_mass_matrix(d.M.data(), got.data()), 0);
      worst = std::max(worst, backward(M, got, d.F));
      worst_eigen = std::max(worst_eigen, backward(M, want, d.F));
      worst_forward = std::max(worst_forward, (got - want).cwiseAbs().maxCoeff() / want.cwiseAbs().maxCoeff());
    }
    std::printf("%s: backward error unrolled %.2e, Eigen LLT %.2e; largest difference of the solutions %.2e\n",
                name, worst, worst_eigen, worst_forward);
    EXPECT_LE(worst, 1e-15) << name;
    // -I is not positive definite
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> bad =
        -Eigen::MatrixXd::Identity(m.nu(), m.nu());
    Eigen::VectorXd x = Eigen::VectorXd::Ones(m.nu());
    EXPECT_EQ(m.abi().solve_mass_matrix(bad.data(), x.data()), 1) << name;
  }
}

// an output group gives exactly what the full outputs function gives for its outputs (the same
// expressions, emitted on their own): the drop-jump "contact" group and a group in a text model
// that lists outputs out of order and uses an expression output built from another output
TEST(Codegen, OutputGroupsEqualTheFullOutputs) {
  auto check = [](const GeneratedModel& g, const char* group, int expect_n) {
    auto lib = cli::compile_and_load(g.code.source, g.system.name);
    Model m(lib->abi());
    const int gi = m.output_group_index(group);
    ASSERT_GE(gi, 0) << group;
    const kanegen_output_group& grp = m.output_group(gi);
    ASSERT_EQ(grp.n, expect_n);
    EXPECT_EQ(m.output_group_index("no_such_group"), -1);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-0.7, 0.7);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> q(m.nq()), u(m.nu()), ud(m.nu()), r(m.nr()), p = m.default_parameters(), y(m.ny()),
          yg(grp.n);
      for (auto* v : {&q, &u, &ud, &r})
        for (auto& x : *v) x = U(rng);
      m.abi().outputs(0.3, q.data(), u.data(), ud.data(), r.data(), p.data(), y.data());
      grp.evaluate(0.3, q.data(), u.data(), ud.data(), r.data(), p.data(), yg.data());
      for (int k = 0; k < grp.n; ++k)
        EXPECT_EQ(yg[k], y[grp.outputs[k]]) << group << " " << m.output_names()[grp.outputs[k]];
    }
  };
  check(generate_model(std::string(KANEGEN_SOURCE_DIR) + "/models/drop_jump/compliant.toml"), "contact", 12);
  const char* text = R"toml(gravity = ["0", "-g", "0"]
[[parameter]]
name = "g"
value = 9.81
[[coordinate]]
name = "q1"
[[body]]
name = "B"
mass = "2"
mass_centre = ["0", "-1", "0"]
[[joint]]
name = "pin"
type = "pin"
parent = "N"
child = "B"
coordinate = "q1"
[[output]]
name = "c"
quantity = "position"
point = "B"
components = ["x", "y"]
[[output]]
name = "e"
quantity = "kinetic_energy"
[[output]]
name = "twice"
expr = "2*c_y + e"
[[output_group]]
name = "some"
outputs = ["twice", "c_x"]
)toml";
  check(generate_model_from_spec(load_model_spec_from_string(text, "group.toml"), "group.toml"), "some", 2);
}

// compiled code == symbolic evaluation for a model given as text
void check_text_model(const std::string& text, const std::vector<double>& q, const std::vector<double>& u) {
  GeneratedModel g = generate_model_from_spec(load_model_spec_from_string(text, "text_model.toml"), "text_model.toml");
  auto lib = cli::compile_and_load(g.code.source, g.system.name);
  Model m(lib->abi());
  Data d(m);
  std::vector<double> r(m.nr(), 0.0), p = m.default_parameters();
  ASSERT_TRUE(forward_dynamics(m, d, 0.2, q.data(), u.data(), r.data(), p.data()));
  std::vector<double> udot(d.udot.data(), d.udot.data() + m.nu());
  m.abi().outputs(0.2, q.data(), u.data(), udot.data(), r.data(), p.data(), d.y.data());
  auto n = testing::evaluate(g.system, g.equations, 0.2, q, u, udot, r, p);
  for (int i = 0; i < m.nu(); ++i) EXPECT_NEAR(d.F[i], n.F[i], 1e-12 * std::max(1.0, std::fabs(n.F[i])));
  for (int i = 0; i < m.ny(); ++i)
    EXPECT_NEAR(d.y[i], n.y[i], 1e-12 * std::max(1.0, std::fabs(n.y[i]))) << m.output_names()[i];
}

TEST(Codegen, PrinterEdgeCases) {
  // a quotient inside a denominator (1/(q1/w)); abs, differentiated; names that are C++ keywords or
  // macros; a description over two lines
  check_text_model(R"toml(description = """two
lines"""
gravity = ["0", "-1", "0"]
[[parameter]]
name = "w"
value = 2.0
[[parameter]]
name = "and"
value = 0.3
[[parameter]]
name = "M_PI"
value = 0.1
[[coordinate]]
name = "q1"
[[body]]
name = "B"
mass = "1/w"
mass_centre = ["abs(q1)*and", "M_PI*q1^3", "0"]
[[joint]]
name = "s"
type = "slider"
parent = "N"
child = "B"
axis = "y"
coordinate = "q1"
[[output]]
name = "inv"
expr = "1/gravity_energy"
[[output]]
name = "ratio"
expr = "(q1 - w)^(-2)*sqrt(abs(q1))/(and - q1)"
)toml",
                   {3.0}, {0.7});
}

TEST(Codegen, PrintedCodeMatchesSymbolicEquations) {
  for (const char* name : {"pendulum", "double_pendulum", "mass_spring_damper", "rigid_body_3d"}) check_against_symbolic(name);
}

}  // namespace
}  // namespace kanegen::gen
