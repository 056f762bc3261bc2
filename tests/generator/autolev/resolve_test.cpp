// Autolev resolution: coordinates paired with speeds whatever the speeds are called, derivatives
// of named quantities, and two-point kinematics compared with the derivative of the position.
#include <gtest/gtest.h>

#include <memory>

#include "autolev/resolve.h"
#include "autolev/semantics.h"
#include "located_error.h"

namespace kanegen::gen::autolev {
namespace {

std::unique_ptr<Listing> resolved(const std::string& text) {
  auto l = std::make_unique<Listing>("r.al", false);
  StatementReader r(*l);
  for (const auto& st : read_statements(text, "r.al"))
    if (!r.read(st)) break;
  resolve(*l);
  return l;
}

// body-fixed rates: every kinematic equation has two or three speeds
const char* kRates = R"(newtonian n
frames a, c
bodies b
variables q{3}'
motionvariables' %s
simprot(n, a, 1, q1)
simprot(a, c, 2, q2)
simprot(c, b, 3, q3)
q1' = (%s*cos(q3) - %s*sin(q3))/cos(q2)
q2' = %s*sin(q3) + %s*cos(q3)
q3' = %s - tan(q2)*(%s*cos(q3) - %s*sin(q3))
)";

std::string rates(const std::string& x, const std::string& y, const std::string& z) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kRates, (z + "', " + y + "', " + x + "'").c_str(), x.c_str(), y.c_str(), x.c_str(),
                y.c_str(), z.c_str(), x.c_str(), y.c_str());
  return buf;
}

TEST(AutolevResolve, SpeedsArePairedInDeclarationOrderWhateverTheirNames) {
  // declared z, y, x: the coordinates q1, q2, q3 take them in that order, one each
  for (auto names : {std::vector<std::string>{"u1", "u2", "u3"}, std::vector<std::string>{"wx", "wy", "wz"},
                     std::vector<std::string>{"c", "b", "a"}}) {
    auto l = resolved(rates(names[0], names[1], names[2]));
    ASSERT_EQ(l->order, (std::vector<std::string>{"q1", "q2", "q3"}));
    EXPECT_EQ(l->speed_of.at("q1"), names[2]);
    EXPECT_EQ(l->speed_of.at("q2"), names[1]);
    EXPECT_EQ(l->speed_of.at("q3"), names[0]);
  }
}

TEST(AutolevResolve, AnExactSpeedIsPairedFirst) {
  auto l = resolved("newtonian n\nvariables q{2}'\nmotionvariables' u{2}'\nq1' = u2 + u1\nq2' = u1\n");
  EXPECT_EQ(l->speed_of.at("q2"), "u1");
  EXPECT_EQ(l->speed_of.at("q1"), "u2");
}

TEST(AutolevResolve, MoreSpeedsThanCoordinatesIsAnError) {
  testing::expect_located_error([] { resolved("newtonian n\nvariables q'\nmotionvariables' u{2}'\nq' = u1 + u2\n"); },
                                "r.al:3:18", "more speeds than coordinates");
}

TEST(AutolevResolve, SecondOrderVariablesHaveTheirOwnSpeeds) {
  auto l = resolved("newtonian n\npoints p\nmotionvariables' x'', y'', z''\np_no_p> = x*n1> + y*n2>\n");
  EXPECT_EQ(l->speed_of.at("x"), "u_x");
  EXPECT_TRUE(l->fin(l->scalar("x")->d2).is_equal(l->implicit_dot.at("x")));
  // z is used nowhere: left out, with a warning
  EXPECT_EQ(l->order, (std::vector<std::string>{"x", "y"}));
  ASSERT_EQ(l->warnings.size(), 1u);
  EXPECT_NE(l->warnings[0].what.find("'z' is used nowhere"), std::string::npos);
}

// a slider: V2PTS over a distance that changes with q2 ignores its rate
const char* kSlider = R"(newtonian n
bodies a
points o, p
constants l
motionvariables' q{2}''
variables len
simprot(n, a, 3, q1)
v_o_n> = 0>
p_o_p> = %s*a1>
v2pts(n, a, o, p)
x = q2
)";

TEST(AutolevResolve, TwoPointVelocityOverAVaryingDistanceIsKeptAsWritten) {
  char buf[512];
  std::snprintf(buf, sizeof buf, kSlider, "q2");
  auto l = resolved(buf);
  ASSERT_EQ(l->warnings.size(), 1u);
  EXPECT_EQ(l->warnings[0].at.line, 10);
  EXPECT_NE(l->warnings[0].what.find("depends on q2"), std::string::npos) << l->warnings[0].what;
  EXPECT_FALSE(l->exact[1]);
  // over a never assigned variable (a parameter) it is exact
  std::snprintf(buf, sizeof buf, kSlider, "len");
  auto m = resolved(buf);
  EXPECT_TRUE(m->warnings.empty()) << m->warnings[0].what;
  EXPECT_TRUE(m->exact[1]);
}

TEST(AutolevResolve, DerivativesOfNamedQuantities) {
  auto l = resolved("newtonian n\nmotionvariables' q''\nconstants k\nx = k*q^2\ny = dt(x)\n");
  const ex& y = l->scalar("y")->value;
  // y = x_dt, and x_dt = 2 k q u_q
  ASSERT_TRUE(l->scalar("x_dt"));
  EXPECT_TRUE(y.is_equal(l->scalar("x_dt")->sym));
  ex expected = 2 * l->scalar("k")->sym * l->scalar("q")->sym * l->implicit_speed.at("q");
  EXPECT_TRUE((l->scalar("x_dt")->value - expected).expand().is_zero()) << l->scalar("x_dt")->value;
}

TEST(AutolevResolve, NoNewtonianFrame) {
  testing::expect_located_error([] { resolved("constants a\n"); }, "r.al:1:1", "no NEWTONIAN frame");
}


TEST(AutolevResolve, AFrameAtRestWithoutSimprotIsAlignedWithN) {
  auto l = resolved("newtonian n\nbodies a\nw_a_n> = 0>\n");
  EXPECT_TRUE(l->frames.oriented(1));
  EXPECT_TRUE(l->frames.rotation_from_parent(1).second.is_zero());
  ASSERT_EQ(l->notes.size(), 1u);
  EXPECT_EQ(l->notes[0].at.line, 3);
}

TEST(AutolevResolve, AFrameKnownOnlyByItsAngularVelocityIsRefused) {
  testing::expect_located_error([] { resolved("newtonian n\nbodies a\nmotionvariables' w'\nw_a_n> = w*a3>\n"); },
                                "r.al:4:1", "known only by its angular velocity");
}

}  // namespace
}  // namespace kanegen::gen::autolev
