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
  auto lib = cli::compile_and_load(g.code, g.system.name);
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

TEST(Codegen, PrintedCodeMatchesSymbolicEquations) {
  for (const char* name : {"pendulum", "double_pendulum", "mass_spring_damper", "rigid_body_3d"}) check_against_symbolic(name);
}

}  // namespace
}  // namespace kanegen::gen
