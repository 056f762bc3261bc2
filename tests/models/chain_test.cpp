// Planar n-link chains against recursive Newton-Euler (tests/reference/planar_chain.h), written
// separately from Kane's method: fixed base (n = 12) and the 27-DOF floating compliant chain.
#include <gtest/gtest.h>

#include "reference/chain_models.h"
#include "reference/planar_chain.h"
#include "support.h"

namespace kanegen {
namespace {

constexpr double kTol = 1e-12;

// set the model's link parameters from the chain (names m1.., l1.., c1.., I1.., k<j>, b<j>, g)
std::vector<double> chain_parameters(const Model& m, const reference::PlanarChain& c,
                                     const reference::PlanarChainJoints& j) {
  std::vector<double> p = m.default_parameters();
  auto set = [&](const std::string& name, double v) {
    int i = m.parameter_index(name);
    ASSERT_GE(i, 0) << name;
    p[i] = v;
  };
  for (int i = 0; i < c.links(); ++i) {
    std::string n = std::to_string(i + 1);
    set("m" + n, c.m[i]);
    set("l" + n, c.l[i]);
    set("c" + n, c.c[i]);
    set("I" + n, c.I[i]);
    if (!j.compliant.empty() && j.compliant[i]) {
      set("k" + n, j.k[i]);
      set("b" + n, j.b[i]);
    }
  }
  set("g", c.g);
  return p;
}

// worst relative difference of M and F over random states and random link parameters
std::pair<double, double> compare_with_rnea(const reference::PlanarChainJoints& joints, int links, int trials,
                                            unsigned seed) {
  reference::PlanarChain chain = reference::default_planar_chain(links);
  auto jm = testing::jit_model(reference::planar_chain_toml(chain, joints, "chain_rnea"), "chain_rnea");
  const Model& m = *jm.model;
  Data d(m);
  std::mt19937 rng(seed);
  double worst_M = 0, worst_F = 0;
  for (int t = 0; t < trials; ++t) {
    auto masses = testing::random_vector(rng, links, 0.5, 2.0), lengths = testing::random_vector(rng, links, 0.2, 0.6);
    auto centres = testing::random_vector(rng, links, 0.1, 0.9), inertias = testing::random_vector(rng, links, 0.01, 0.1);
    for (int i = 0; i < links; ++i) {
      chain.m[i] = masses[i];
      chain.l[i] = lengths[i];
      chain.c[i] = centres[i] * lengths[i];
      chain.I[i] = inertias[i];
    }
    std::vector<double> p = chain_parameters(m, chain, joints);
    auto q = testing::random_vector(rng, m.nq(), -1.5, 1.5), u = testing::random_vector(rng, m.nu(), -2, 2);
    EXPECT_TRUE(forward_dynamics(m, d, 0, q.data(), u.data(), nullptr, p.data()));
    Eigen::MatrixXd M;
    Eigen::VectorXd F;
    reference::mass_matrix_forcing(chain, joints, testing::vec(q), testing::vec(u), M, F);
    worst_M = std::max(worst_M, testing::relative_difference(testing::mass_matrix(d), M));
    worst_F = std::max(worst_F, testing::relative_difference(d.F, F));
  }
  return {worst_M, worst_F};
}

TEST(PlanarChain, FixedBase12LinksAgainstRnea) {
  auto [M, F] = compare_with_rnea(reference::PlanarChainJoints{}, 12, 20, 11);
  std::printf("12-link chain vs RNEA: worst relative difference M %.2e, F %.2e\n", M, F);
  EXPECT_LE(M, kTol);
  EXPECT_LE(F, kTol);
}

TEST(PlanarChain, FloatingCompliant27DofAgainstRnea) {
  auto joints = reference::floating_compliant_joints(13, 2);
  auto [M, F] = compare_with_rnea(joints, 13, 10, 12);
  std::printf("27-DOF floating compliant chain vs RNEA: worst relative difference M %.2e, F %.2e\n", M, F);
  EXPECT_LE(M, kTol);
  EXPECT_LE(F, kTol);
}

}  // namespace
}  // namespace kanegen
