// Autolev commands: SIMPROT about negative axes, INPUT and OUTPUT with units, GRAVITY on some
// bodies, SOLVE and KANE as notes.
#include <gtest/gtest.h>

#include <cmath>

#include "read_listing.h"

namespace kanegen::gen::autolev {
namespace {

TEST(AutolevCommands, SimprotAboutANegativeAxisIsMinusTheAngle) {
  auto l = read_listing("newtonian n\nframes a\nmotionvariables' q'\nsimprot(n, a, -2, q)\n");
  auto [axis, angle] = l->frames.rotation_from_parent(1);
  EXPECT_EQ(axis, 1);
  EXPECT_TRUE(angle.is_equal(-l->scalar("q")->sym));
}

TEST(AutolevCommands, InputsWithUnitsAndDerivatives) {
  auto l = read_listing("constants g, m\nmotionvariables' q''\n"
                "input g = 9.81 m/sec^2, q = 30 deg, q' = 2 rad/sec, m = 3 kg, tfinal = 2;\n");
  EXPECT_DOUBLE_EQ(l->inputs.at("g").value, 9.81);
  EXPECT_NEAR(l->inputs.at("q").value, M_PI / 6, 1e-15);
  EXPECT_DOUBLE_EQ(l->inputs.at("q'").value, 2);  // an initial rate
  EXPECT_EQ(l->settings, std::vector<std::string>{"tfinal = 2"});
  EXPECT_TRUE(l->warnings.empty());
  auto w = read_listing("constants x\ninput x = 2 cm\n");
  ASSERT_EQ(w->warnings.size(), 1u);
  EXPECT_NE(w->warnings[0].what.find("unit 'cm' is not converted"), std::string::npos);
}

TEST(AutolevCommands, OutputsWithUnits) {
  auto l = read_listing("constants a\nb = 2*a\noutput t sec, b joules, a\n");
  ASSERT_EQ(l->outputs.size(), 2u);
  EXPECT_EQ(l->outputs[0].first, "b");
  EXPECT_EQ(l->outputs[1].second.column, 25);
}

TEST(AutolevCommands, GravityOnSomeBodiesIsTheirWeight) {
  auto l = read_listing(kPendulum + "bodies b\nmass a = 2, b = 3\ngravity(-9.81*n2>, b)\n");
  EXPECT_FALSE(l->has_gravity);
  ASSERT_EQ(l->loads.size(), 1u);
  EXPECT_EQ(l->points[l->loads[0].on].name, "bo");
  EXPECT_NEAR(as_double(l->loads[0].v.at(0)[1]), -3 * 9.81, 1e-14);
}

TEST(AutolevCommands, KaneAndSolveAreNotes) {
  auto l = read_listing(kPendulum + "zero = fr() + frstar()\nzero := -arrange(zero, 1, l)\nsolve(zero, u')\nkane()\n");
  EXPECT_EQ(l->zero_at.line, 7);
  EXPECT_TRUE(l->warnings.empty());  // a rearrangement is not a constraint
  EXPECT_EQ(l->notes.size(), 3u);
}

}  // namespace
}  // namespace kanegen::gen::autolev
