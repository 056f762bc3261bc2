// Autolev statements read and sent on: EXIT, misspelt commands (errors, with --permissive
// warnings), the constraints kanegen has and those it refuses, --permissive leaving statements
// out, macro files.
#include <gtest/gtest.h>

#include <fstream>

#include "read_listing.h"

namespace kanegen::gen::autolev {
namespace {

TEST(AutolevSemantics, ExitEndsTheListing) {
  auto l = read_listing("constants a\nexit\nthis is not read\n");
  EXPECT_EQ(l->notes.size(), 1u);
}

TEST(AutolevSemantics, MisspeltCommandsAreErrors) {
  expect_error("newtonian n\nGravty(-9.81*n2>)\n", "s.al:2:1", "unknown command 'Gravty' (did you mean GRAVITY?)");
  expect_error("newtonian n\nV2PTZ(n, n, o, p)\n", "s.al:2:1", "did you mean V2PTS?");
  expect_error("Constans g = 9.81\n", "s.al:1:1", "unknown command 'Constans' (did you mean CONSTANTS?)");
  expect_error("Simprott(n, a, 3, q)\n", "s.al:1:1", "did you mean SIMPROT?");
  // with --permissive a warning, and the statement is not imported
  auto l = read_listing("newtonian n\nGravty(-9.81*n2>)\n", true);
  ASSERT_EQ(l->warnings.size(), 1u);
  EXPECT_NE(l->warnings[0].what.find("not imported (--permissive)"), std::string::npos);
  EXPECT_FALSE(l->has_gravity);
}

TEST(AutolevSemantics, ConstraintsKanegenHasNotAreRefusedEvenWhenPermissive) {
  for (bool permissive : {false, true}) {
    expect_error(kPendulum + "auxiliary[1] = u\n", "s.al:7:1", "constraints are not supported", permissive);
    expect_error(kPendulum + "kindiffs(n, u)\n", "s.al:7:1", "constraints are not supported", permissive);
    expect_error(kPendulum + "zero[2] = u - l\n", "s.al:7:1", "equations written by hand", permissive);
    expect_error(kPendulum + "dependent = u\n", "s.al:7:1", "expected dependent[i] = expression", permissive);
    expect_error(kPendulum + "constrain(u)\n", "s.al:7:1", "expected CONSTRAIN(DEPENDENT[speeds])", permissive);
  }
}

TEST(AutolevSemantics, DependentAndConstrainAreRecorded) {
  auto l = read_listing(kPendulum + "dependent[1] = u\nconstrain(dependent[u])\nzee_not = [u]\n", false);
  ASSERT_EQ(l->dependent_rows.size(), 1u);
  EXPECT_EQ(l->dependent_rows[0].first, "dependent_1");
  ASSERT_EQ(l->dependent_speeds.size(), 1u);
  EXPECT_EQ(l->dependent_speeds[0].first, "u");
  ASSERT_EQ(l->notes.size(), 1u);  // ZEE_NOT: no effect
}

TEST(AutolevSemantics, StatementsThatLeaveTheEquationsAloneNeedPermissive) {
  const std::string lin = kPendulum + "zero = fr() + frstar()\nA[1,1] = d(u', q)\n";
  expect_error(lin, "s.al:8:1", "matrix elements (such as a linearisation) are not supported");
  auto l = read_listing(lin, true);
  ASSERT_EQ(l->warnings.size(), 1u);
  EXPECT_EQ(l->warnings[0].at.line, 8);
  expect_error(kPendulum + "solve(zero, u')\n", "s.al:7:7", "only SOLVE(ZERO, <the speeds' derivatives>)");
}

// a macro file next to the listing: NAME(args) reads NAME.a with #1#, #2# replaced
TEST(AutolevSemantics, MacroFilesAreExpandedAtTheCall) {
  std::string dir = ::testing::TempDir();
  {
    std::ofstream m(dir + "spring.a");
    m << "% spring(P, k): a vertical spring under P\nF#1#> = -#2#*dot(P_NO_#1#>, n2>)*n2>\nForce_#1#> += F#1#>\n";
  }
  auto l = read_listing(kPendulum + "points p\np_no_p> = l*a1>\nspring(p, 2*l)\n", false, dir + "main.al");
  ASSERT_EQ(l->loads.size(), 1u);
  EXPECT_EQ(l->points[l->loads[0].on].name, "p");
  EXPECT_EQ(l->loads[0].at.line, 9);  // placed at the call
  // an error inside names the macro file's line, at the call
  try {
    read_listing(kPendulum + "spring(zz, 1)\n", false, dir + "main.al");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(e.what_only().find("in spring(zz, 1), " + dir + "spring.a:2: '"), std::string::npos) << e.what();
  }
}

TEST(AutolevSemantics, PermissiveLeavesOutAssignmentsAndWhatUsesThem) {
  const std::string text = kPendulum + "e = nicheck()\nf = 2*e\noutput e\nx = 2*l\n";
  expect_error(text, "s.al:7:5", "function 'nicheck' is not supported");
  auto l = read_listing(text, true);
  ASSERT_EQ(l->warnings.size(), 2u);  // e, and f which uses it
  EXPECT_EQ(l->warnings[1].at.line, 8);
  EXPECT_TRUE(l->skipped.count("e") && l->skipped.count("f"));
  EXPECT_FALSE(l->scalar("f"));
  EXPECT_TRUE(l->scalar("x")->assigned);
}

}  // namespace
}  // namespace kanegen::gen::autolev
