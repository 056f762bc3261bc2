// Autolev model writer: the model file's elements, the header with what the import reported, and
// each TOML line's place in the listing.
#include <gtest/gtest.h>

#include <memory>
#include <sstream>

#include "autolev/resolve.h"
#include "autolev/semantics.h"
#include "autolev/writer.h"
#include "located_error.h"

namespace kanegen::gen::autolev {
namespace {

WrittenModel written(const std::string& text) {
  Listing l("w.al", false);
  StatementReader r(l);
  for (const auto& st : read_statements(text, "w.al"))
    if (!r.read(st)) break;
  resolve(l);
  return write_model(l);
}

const std::string kPendulum = R"(newtonian n
bodies a
constants g = 9.81, l
motionvariables' q', u'
q' = u
simprot(n, a, 3, q)
p_no_ao> = l*a1>
v_ao_n> = dt(p_no_ao>, n)
mass a = m = 2
inertia a, 0, 0, i
gravity(-g*n2>)
input l = 0.5
)";

// the line of the TOML that starts with `text`, and the listing line it comes from
std::pair<int, int> find(const WrittenModel& m, const std::string& text) {
  std::istringstream in(m.toml);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(text, 0) == 0) return {n, m.origin.at(n - 1).line};
  return {0, 0};
}

TEST(AutolevWriter, ParametersTakeInputOrDeclaredValues) {
  WrittenModel m = written(kPendulum);
  EXPECT_NE(m.toml.find("name = \"g\"\nvalue = 9.8100000000000005\n"), std::string::npos) << m.toml;
  EXPECT_NE(m.toml.find("name = \"l\"\nvalue = 0.5\n"), std::string::npos) << m.toml;
  EXPECT_NE(m.toml.find("name = \"m\"\nvalue = 2\n"), std::string::npos) << m.toml;
  // i has neither: default 0, reported in the header
  EXPECT_NE(m.toml.find("#   w.al:10:18: 'i' has no INPUT value: default 0"), std::string::npos) << m.toml;
  EXPECT_NE(m.toml.find("gravity = [\"0\", \"-g\", \"0\"]"), std::string::npos) << m.toml;
}

TEST(AutolevWriter, EveryLineKnowsItsPlaceInTheListing) {
  WrittenModel m = written(kPendulum);
  EXPECT_EQ(m.origin.size(), static_cast<size_t>(std::count(m.toml.begin(), m.toml.end(), '\n')));
  EXPECT_EQ(find(m, "name = \"a\"").second, 2);      // the body: its BODIES line
  EXPECT_EQ(find(m, "name = \"q\"").second, 4);      // the coordinate: its declaration
  EXPECT_EQ(find(m, "name = \"ao\"").second, 7);     // the mass centre: where it is first named
  EXPECT_EQ(find(m, "rotations = ").second, 2);
}

TEST(AutolevWriter, CoordinatesWithSeveralSpeedsGetTheirKinematicEquation) {
  WrittenModel m = written("newtonian n\nvariables q{2}'\nmotionvariables' u{2}'\nq1' = u1 + u2\nq2' = u1\n");
  // (GiNaC's term order varies between runs: only the structure is compared)
  EXPECT_NE(m.toml.find("name = \"q1\"\nspeed = \"u2\"\nqdot = \"u"), std::string::npos) << m.toml;
  size_t q2 = m.toml.find("name = \"q2\"\nspeed = \"u1\"\n");
  ASSERT_NE(q2, std::string::npos) << m.toml;
  EXPECT_EQ(m.toml.find("qdot", q2), std::string::npos) << m.toml;  // q2' = u1: no equation needed
}

TEST(AutolevWriter, AccelerationDependentQuantitiesAreOutputs) {
  WrittenModel m = written(kPendulum + "zero = fr() + frstar()\nacc = u' * l\nx = 2*q\noutput x\n");
  size_t acc = m.toml.find("[[output]]\nname = \"acc\"\nexpr = ");
  ASSERT_NE(acc, std::string::npos) << m.toml;
  EXPECT_NE(m.toml.find("u_dot", acc), std::string::npos) << m.toml;
  EXPECT_NE(m.toml.find("[[variable]]\nname = \"x\"\nexpr = \"2*q\"\noutput = true"), std::string::npos) << m.toml;
}

TEST(AutolevWriter, AMassCentreNeverPlacedIsAnErrorAtTheBody) {
  testing::expect_located_error(
      [] {
        written("newtonian n\nbodies a\npoints o\nv_o_n> = 0>\nmotionvariables' q', u'\nq' = u\nsimprot(n, a, 3, q)\n"
                "mass a = 1\n");
      },
      "w.al:2:8", "'ao' of body 'a' is never placed");
}

}  // namespace
}  // namespace kanegen::gen::autolev
