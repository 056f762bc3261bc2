// Autolev vector algebra: exact decimals, rotations against closed forms, angular velocities of
// a chain of SIMPROTs, derivatives in rotating frames.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

#include "autolev/algebra.h"

namespace kanegen::gen::autolev {
namespace {

using GiNaC::realsymbol;

// equal at a few values of the symbols (trigonometric identities included)
bool equal(const ex& a, const ex& b) {
  std::set<ex, GiNaC::ex_is_less> syms;
  std::function<void(const ex&)> collect = [&](const ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) syms.insert(e);
    for (size_t i = 0; i < e.nops(); ++i) collect(e.op(i));
  };
  collect(a);
  collect(b);
  for (double x : {0.3, 1.1, -0.7}) {
    GiNaC::exmap m;
    double v = x;
    for (const ex& s : syms) m[s] = (v += 0.37);
    ex d = (a - b).subs(m).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(d) || std::abs(GiNaC::ex_to<GiNaC::numeric>(d).to_double()) > 1e-13) return false;
  }
  return true;
}

TEST(AutolevAlgebra, DecimalsAreExact) {
  EXPECT_TRUE(decimal("1.0e-08").is_equal(GiNaC::numeric(1, 100000000)));
  EXPECT_TRUE(decimal("9.81").is_equal(GiNaC::numeric(981, 100)));
  EXPECT_TRUE(decimal(".5E2").is_equal(GiNaC::numeric(50)));
  EXPECT_THROW(decimal("1.2.3"), AlgebraError);
  EXPECT_THROW(decimal("1e99999"), AlgebraError);
}

// a three-frame chain: A from N about z by qa, B from A about x by qb
struct Chain : ::testing::Test {
  realsymbol qa{"qa"}, qb{"qb"}, qa1{"qa'"}, qb1{"qb'"};
  FrameTree tree;
  int N = 0, A = 0, B = 0;
  TimeDerivative dt = [this](const ex& e) { return e.diff(qa) * qa1 + e.diff(qb) * qb1; };
  void SetUp() override {
    N = tree.add_frame("N");
    A = tree.add_frame("A");
    B = tree.add_frame("B");
    ASSERT_TRUE(tree.rotate(N, A, 2, qa));
    ASSERT_TRUE(tree.rotate(A, B, 0, qb));
  }
};

TEST_F(Chain, DirectionCosines) {
  // a1> in N components is (cos qa, sin qa, 0); b3> is (sin qa sin qb, -cos qa sin qb, cos qb)
  V3 a1 = tree.in_frame(unit(A, 0), N);
  EXPECT_TRUE(equal(a1[0], GiNaC::cos(qa)) && equal(a1[1], GiNaC::sin(qa)) && equal(a1[2], 0));
  V3 b3 = tree.in_frame(unit(B, 2), N);
  EXPECT_TRUE(equal(b3[0], GiNaC::sin(qa) * GiNaC::sin(qb)));
  EXPECT_TRUE(equal(b3[1], -GiNaC::cos(qa) * GiNaC::sin(qb)));
  EXPECT_TRUE(equal(b3[2], GiNaC::cos(qb)));
  EXPECT_TRUE(equal(tree.dot(unit(B, 1), unit(N, 2)), GiNaC::sin(qb)));
  EXPECT_EQ(tree.parent(B), A);
  EXPECT_FALSE(tree.rotate(B, N, 1, qa));  // a loop
}

TEST_F(Chain, AngularVelocityAndDerivatives) {
  // w_B_N> = qa' n3> + qb' a1>
  Vec w = tree.angular_velocity(B, dt);
  V3 wn = tree.in_frame(w, N);
  EXPECT_TRUE(equal(wn[0], qb1 * GiNaC::cos(qa)) && equal(wn[1], qb1 * GiNaC::sin(qa)) && equal(wn[2], qa1));
  // d/dt b2> in N = w x b2>
  V3 d = tree.in_frame(tree.dt(unit(B, 1), N, dt), N);
  V3 c = tree.in_frame(tree.cross(w, unit(B, 1)), N);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(equal(d[k], c[k])) << k;
  // ... and zero in B
  EXPECT_TRUE(is_zero(tree.dt(unit(B, 1), B, dt)));
}

TEST(AutolevAlgebra, AnUnorientedFrameIsAnError) {
  FrameTree tree;
  tree.add_frame("N");
  tree.add_frame("C");
  try {
    tree.dcm(0, 1);
    FAIL() << "no error";
  } catch (const AlgebraError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 'C' has no orientation"), std::string::npos);
  }
}

}  // namespace
}  // namespace kanegen::gen::autolev
