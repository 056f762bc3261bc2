// Autolev declarations: values in CONSTANTS, MASS and INERTIA, NEWTONIAN after other names, an
// inertia given in another frame.
#include <gtest/gtest.h>

#include "read_listing.h"

namespace kanegen::gen::autolev {
namespace {

TEST(AutolevDeclarations, ValuesInDeclarations) {
  auto l = read_listing("Bodies A\nNewtonian N\nConstants g = 9.81, k{2} = 3\nMass A = mA = 10\n"
                "Inertia A, I1 = 1, 2, I3 = 0.5\nVariables h = 2*g\nSpecified F = 4*t\n");
  EXPECT_EQ(l->frame_name(0), "N");  // NEWTONIAN after BODIES is still the newtonian frame
  EXPECT_DOUBLE_EQ(*l->scalar("g")->default_value, 9.81);
  EXPECT_DOUBLE_EQ(*l->scalar("k2")->default_value, 3);
  EXPECT_DOUBLE_EQ(*l->scalar("mA")->default_value, 10);
  EXPECT_EQ(l->scalar("mA")->kind, ScalarKind::constant);
  EXPECT_TRUE(l->bodies[0].mass.is_equal(l->scalar("mA")->sym));
  EXPECT_DOUBLE_EQ(*l->scalar("I1")->default_value, 1);
  EXPECT_TRUE(l->bodies[0].inertia[1].is_equal(ex(2)));
  EXPECT_TRUE(l->scalar("h")->assigned);
  EXPECT_TRUE(l->scalar("F")->assigned);
  EXPECT_EQ(l->scalar("F")->kind, ScalarKind::specified);
}

TEST(AutolevDeclarations, InertiaInAnotherFrame) {
  // a disc spinning about b2: its inertia in the non-spinning frame b is its inertia in c
  auto l = read_listing("newtonian n\nframes b\nbodies c\nmotionvariables' q', s'\nconstants I, J\n"
                "simprot(n, b, 1, q)\nsimprot(b, c, 2, s)\ninertia c(b), I, J, I\n");
  EXPECT_TRUE(l->bodies[0].inertia[0].is_equal(l->scalar("I")->sym)) << l->bodies[0].inertia[0];
  EXPECT_TRUE(l->bodies[0].inertia[1].is_equal(l->scalar("J")->sym));
  EXPECT_TRUE(l->bodies[0].inertia[5].is_zero()) << l->bodies[0].inertia[5];
  // an inertia that is not symmetric about the spin axis would change: refused
  expect_error("newtonian n\nframes b\nbodies c\nmotionvariables' q', s'\nconstants I, J, K\n"
               "simprot(n, b, 1, q)\nsimprot(b, c, 2, s)\ninertia c(b), I, J, K\n",
               "s.al:8:11", "the components in 'b' change as 'c' turns");
}

}  // namespace
}  // namespace kanegen::gen::autolev
