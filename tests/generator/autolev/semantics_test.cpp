// Autolev semantics: declarations with values, kinematics, loads, settings, and what is refused
// (constraints, unknown commands, undefined names) with its location.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>

#include "autolev/semantics.h"
#include "located_error.h"

namespace kanegen::gen::autolev {
namespace {

std::unique_ptr<Listing> read(const std::string& text, bool permissive = false) {
  auto l = std::make_unique<Listing>("s.al", permissive);
  StatementReader r(*l);
  for (const auto& st : read_statements(text, "s.al"))
    if (!r.read(st)) break;
  return l;
}

double number(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double(); }

void expect_error(const std::string& text, const std::string& where, const std::string& what, bool permissive = false) {
  testing::expect_located_error([&] { read(text, permissive); }, where, what);
}

const std::string kPendulum = "newtonian n\nbodies a\nconstants l\nmotionvariables' q', u'\nq' = u\nsimprot(n, a, 3, q)\n";

TEST(AutolevSemantics, ValuesInDeclarations) {
  auto l = read("Bodies A\nNewtonian N\nConstants g = 9.81, k{2} = 3\nMass A = mA = 10\n"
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

TEST(AutolevSemantics, FrameOriginsAndMassCentresArePoints) {
  auto l = read(kPendulum + "points p\np_no_ao> = l*a1>\np_ao_p> = l*a2>\n");
  ASSERT_EQ(l->points.size(), 3u);  // no, ao, p
  EXPECT_EQ(l->points[l->root].name, "no");  // the newtonian origin is fixed in n
  EXPECT_TRUE(l->vel.at(l->root).v.empty());
  EXPECT_EQ(l->points[l->bodies[0].point].name, "ao");
}

TEST(AutolevSemantics, SimprotAboutANegativeAxisIsMinusTheAngle) {
  auto l = read("newtonian n\nframes a\nmotionvariables' q'\nsimprot(n, a, -2, q)\n");
  auto [axis, angle] = l->frames.rotation_from_parent(1);
  EXPECT_EQ(axis, 1);
  EXPECT_TRUE(angle.is_equal(-l->scalar("q")->sym));
}

TEST(AutolevSemantics, InputsWithUnitsAndDerivatives) {
  auto l = read("constants g, m\nmotionvariables' q''\n"
                "input g = 9.81 m/sec^2, q = 30 deg, q' = 2 rad/sec, m = 3 kg, tfinal = 2;\n");
  EXPECT_DOUBLE_EQ(l->inputs.at("g").value, 9.81);
  EXPECT_NEAR(l->inputs.at("q").value, M_PI / 6, 1e-15);
  EXPECT_DOUBLE_EQ(l->inputs.at("q'").value, 2);  // an initial rate
  EXPECT_EQ(l->settings, std::vector<std::string>{"tfinal = 2"});
  EXPECT_TRUE(l->warnings.empty());
  auto w = read("constants x\ninput x = 2 cm\n");
  ASSERT_EQ(w->warnings.size(), 1u);
  EXPECT_NE(w->warnings[0].what.find("unit 'cm' is not converted"), std::string::npos);
}

TEST(AutolevSemantics, OutputsWithUnits) {
  auto l = read("constants a\nb = 2*a\noutput t sec, b joules, a\n");
  ASSERT_EQ(l->outputs.size(), 2u);
  EXPECT_EQ(l->outputs[0].first, "b");
  EXPECT_EQ(l->outputs[1].second.column, 25);
}

TEST(AutolevSemantics, GravityOnSomeBodiesIsTheirWeight) {
  auto l = read(kPendulum + "bodies b\nmass a = 2, b = 3\ngravity(-9.81*n2>, b)\n");
  EXPECT_FALSE(l->has_gravity);
  ASSERT_EQ(l->loads.size(), 1u);
  EXPECT_EQ(l->points[l->loads[0].on].name, "bo");
  EXPECT_NEAR(number(l->loads[0].v.at(0)[1]), -3 * 9.81, 1e-14);
}

TEST(AutolevSemantics, ForceAssignmentAddsOrReplaces) {
  auto l = read(kPendulum + "points p\nforce_p> += a1>\nforce_p> += 2*a1>\n");
  EXPECT_EQ(l->loads.size(), 2u);
  l = read(kPendulum + "points p\nforce_p> += a1>\nforce_p> = 2*a1>\n");
  ASSERT_EQ(l->loads.size(), 1u);
  EXPECT_TRUE(l->loads[0].v.at(1)[0].is_equal(ex(2)));
}

TEST(AutolevSemantics, MatricesAreNamedElements) {
  auto l = read("constants a, b\nX = [a; 2*b]\nY = [a, b; b, a]\nencode X\n");
  EXPECT_TRUE(l->scalar("X_2")->value.is_equal(2 * l->scalar("b")->sym));
  EXPECT_TRUE(l->scalar("Y_2_1")->value.is_equal(l->scalar("b")->sym));
  ASSERT_EQ(l->outputs.size(), 2u);
  EXPECT_EQ(l->outputs[1].first, "X_2");
}

TEST(AutolevSemantics, KaneAndSolveAreNotes) {
  auto l = read(kPendulum + "zero = fr() + frstar()\nzero := -arrange(zero, 1, l)\nsolve(zero, u')\nkane()\n");
  EXPECT_EQ(l->zero_at.line, 7);
  EXPECT_TRUE(l->warnings.empty());  // a rearrangement is not a constraint
  EXPECT_EQ(l->notes.size(), 3u);
}

TEST(AutolevSemantics, InertiaInAnotherFrame) {
  // a disc spinning about b2: its inertia in the non-spinning frame b is its inertia in c
  auto l = read("newtonian n\nframes b\nbodies c\nmotionvariables' q', s'\nconstants I, J\n"
                "simprot(n, b, 1, q)\nsimprot(b, c, 2, s)\ninertia c(b), I, J, I\n");
  EXPECT_TRUE(l->bodies[0].inertia[0].is_equal(l->scalar("I")->sym)) << l->bodies[0].inertia[0];
  EXPECT_TRUE(l->bodies[0].inertia[1].is_equal(l->scalar("J")->sym));
  EXPECT_TRUE(l->bodies[0].inertia[5].is_zero()) << l->bodies[0].inertia[5];
  // an inertia that is not symmetric about the spin axis would change: refused
  expect_error("newtonian n\nframes b\nbodies c\nmotionvariables' q', s'\nconstants I, J, K\n"
               "simprot(n, b, 1, q)\nsimprot(b, c, 2, s)\ninertia c(b), I, J, K\n",
               "s.al:8:11", "the components in 'b' change as 'c' turns");
}

TEST(AutolevSemantics, ExitEndsTheListing) {
  auto l = read("constants a\nexit\nthis is not read\n");
  EXPECT_EQ(l->notes.size(), 1u);
}

TEST(AutolevSemantics, MisspeltCommandsAreErrors) {
  expect_error("newtonian n\nGravty(-9.81*n2>)\n", "s.al:2:1", "unknown command 'Gravty' (did you mean GRAVITY?)");
  expect_error("newtonian n\nV2PTZ(n, n, o, p)\n", "s.al:2:1", "did you mean V2PTS?");
  expect_error("Constans g = 9.81\n", "s.al:1:1", "unknown command 'Constans' (did you mean CONSTANTS?)");
  expect_error("Simprott(n, a, 3, q)\n", "s.al:1:1", "did you mean SIMPROT?");
  // with --permissive a warning, and the statement is not imported
  auto l = read("newtonian n\nGravty(-9.81*n2>)\n", true);
  ASSERT_EQ(l->warnings.size(), 1u);
  EXPECT_NE(l->warnings[0].what.find("not imported (--permissive)"), std::string::npos);
  EXPECT_FALSE(l->has_gravity);
}

TEST(AutolevSemantics, UndefinedNamesAreErrors) {
  expect_error("newtonian n\nconstants g\ngravity(-gg*n2>)\n", "s.al:3:10", "'gg' is not declared");
  expect_error(kPendulum + "p_no_ao> = l*b1>\n", "s.al:7:14", "'b1>' is not a known vector");
  expect_error(kPendulum + "x = dot(p_no_zz>, n1>)\n", "s.al:7:9", "its two points are not declared");
  expect_error("newtonian n\nmass a = 3\n", "s.al:2:6", "'a' is not a body or particle");
}

TEST(AutolevSemantics, ConstraintsAreRefusedEvenWhenPermissive) {
  for (bool permissive : {false, true}) {
    expect_error(kPendulum + "dependent[1] = u\n", "s.al:7:1", "constraints are not supported", permissive);
    expect_error(kPendulum + "constrain(dependent[u])\n", "s.al:7:1", "constraints are not supported", permissive);
    expect_error(kPendulum + "zee_not = [u]\n", "s.al:7:1", "constraints are not supported", permissive);
    expect_error(kPendulum + "zero[2] = u - l\n", "s.al:7:1", "equations written by hand", permissive);
  }
}

TEST(AutolevSemantics, StatementsThatLeaveTheEquationsAloneNeedPermissive) {
  const std::string lin = kPendulum + "zero = fr() + frstar()\nA[1,1] = d(u', q)\n";
  expect_error(lin, "s.al:8:1", "matrix elements (such as a linearisation) are not supported");
  auto l = read(lin, true);
  ASSERT_EQ(l->warnings.size(), 1u);
  EXPECT_EQ(l->warnings[0].at.line, 8);
  expect_error(kPendulum + "solve(zero, u')\n", "s.al:7:7", "only SOLVE(ZERO, <the speeds' derivatives>)");
}

TEST(AutolevSemantics, WhatCannotBeFormedIsAnErrorWhereItIs) {
  expect_error("constants a\nx = a/0\n", "s.al:2:6", "division by zero");
  expect_error("newtonian n\nframes b\nx = dot(b1>, n1>)\n", "s.al:3:5", "frame 'b' has no orientation");
  expect_error("newtonian n\nnewtonian m\n", "s.al:2:11", "a second NEWTONIAN");
  expect_error("constants a\nx = a + n1>\n", "s.al:2:9", "'n1>' is not a known vector");
  expect_error("newtonian n\nx = 2 + n1>\n", "s.al:2:7", "adding a scalar and a vector");
  expect_error("constants a\nx = sin(a, a)\n", "s.al:2:5", "sin() takes 1 argument, found 2");
  expect_error("constants a\nx = taylor(a, 1)\n", "s.al:2:5", "function 'taylor' is not supported");
  expect_error("newtonian n\nbodies a\nw_a_n>> = 0>\n", "s.al:3:1", "dyadics are not supported");
}


// a macro file next to the listing: NAME(args) reads NAME.a with #1#, #2# replaced
TEST(AutolevSemantics, MacroFilesAreExpandedAtTheCall) {
  std::string dir = ::testing::TempDir();
  {
    std::ofstream m(dir + "spring.a");
    m << "% spring(P, k): a vertical spring under P\nF#1#> = -#2#*dot(P_NO_#1#>, n2>)*n2>\nForce_#1#> += F#1#>\n";
  }
  Listing l(dir + "main.al", false);
  StatementReader r(l);
  for (const auto& st : read_statements(kPendulum + "points p\np_no_p> = l*a1>\nspring(p, 2*l)\n", l.path)) r.read(st);
  ASSERT_EQ(l.loads.size(), 1u);
  EXPECT_EQ(l.points[l.loads[0].on].name, "p");
  EXPECT_EQ(l.loads[0].at.line, 9);  // placed at the call
  // an error inside names the macro file's line, at the call
  Listing bad(dir + "main.al", false);
  StatementReader rb(bad);
  try {
    for (const auto& st : read_statements(kPendulum + "spring(zz, 1)\n", bad.path)) rb.read(st);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(e.what_only().find("in spring(zz, 1), " + dir + "spring.a:2: '"), std::string::npos) << e.what();
  }
}


TEST(AutolevSemantics, PermissiveLeavesOutAssignmentsAndWhatUsesThem) {
  const std::string text = kPendulum + "e = nicheck()\nf = 2*e\noutput e\nx = 2*l\n";
  expect_error(text, "s.al:7:5", "function 'nicheck' is not supported");
  auto l = read(text, true);
  ASSERT_EQ(l->warnings.size(), 2u);  // e, and f which uses it
  EXPECT_EQ(l->warnings[1].at.line, 8);
  EXPECT_TRUE(l->skipped.count("e") && l->skipped.count("f"));
  EXPECT_FALSE(l->scalar("f"));
  EXPECT_TRUE(l->scalar("x")->assigned);
}

TEST(AutolevSemantics, TheDerivativeOfANamedQuantityAsWritten) {
  auto l = read(kPendulum + "specified s'\ns = l*q\ns' = 3*u\n");
  const Scalar* d = l->scalar("s_dt");
  ASSERT_TRUE(d && d->assigned);
  EXPECT_TRUE(d->value.is_equal(3 * l->scalar("u")->sym));
}

}  // namespace
}  // namespace kanegen::gen::autolev
