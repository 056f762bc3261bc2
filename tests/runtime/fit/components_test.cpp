// the component kinds and the rms_of group against hand-computed numbers
#include <cmath>
#include <stdexcept>

#include "test_support.h"

namespace kanegen::fit::test {
namespace {

Series four(double a, double b, double c, double d) { return Series{{0, 0.01, 0.02, 0.03}, {a, b, c, d}}; }

TEST(Components, RmsOfADifferenceTimesTheScale) {
  Comparison c;
  c.channels["x"] = {four(1, 2, 3, 4), four(0, 0, 0, 0)};
  const ScoreDefinition d = definition(R"(
[score]
total = "x"
[[score.component]]
name = "x"
kind = "rms"
channel = "x"
scale = 2
)");
  // sqrt((1 + 4 + 9 + 16) / 4) = sqrt(7.5)
  EXPECT_NEAR(evaluate(d, c).total, 2 * std::sqrt(7.5), 1e-14);
}

TEST(Components, RmsScaledByTheRecordedPeakOfAnotherChannel) {
  Comparison c;
  c.channels["fy"] = {four(60, 40, 50, 50), four(10, -10, 0, 0)};         // differences 50 each
  c.channels["fz"] = {four(0, 0, 0, 0), four(0, 500, -1000, 400)};        // recorded peak |.| 1000
  const ScoreDefinition d = definition(R"(
[score]
total = "fy"
[[score.component]]
name = "fy"
kind = "rms"
channel = "fy"
scale = 100
scale_by_peak_of = "fz"
)");
  EXPECT_NEAR(evaluate(d, c).total, 5.0, 1e-13);
}

TEST(Components, PeakValueAndPeakTime) {
  Comparison c;
  c.channels["fz"] = {four(0, 1100, 900, -5), four(0, 800, 1000, -20)};
  const ScoreDefinition d = definition(R"(
[score]
total = "peak"
[[score.component]]
name = "peak"
kind = "rms_of"
of = ["f", "t", "fmin", "tmin"]
[[score.component]]
name = "f"
kind = "peak_value"
channel = "fz"
scale = 100
scale_by_peak_of = "fz"
[[score.component]]
name = "t"
kind = "peak_time"
channel = "fz"
scale = 100
[[score.component]]
name = "fmin"
kind = "peak_value"
channel = "fz"
peak = "min"
[[score.component]]
name = "tmin"
kind = "peak_time"
channel = "fz"
peak = "min"
)");
  const Breakdown b = evaluate(d, c);
  ASSERT_EQ(b.root.of.size(), 4u);
  EXPECT_NEAR(b.root.of[0].value, 10.0, 1e-13);  // |1100 - 1000| / 1000 * 100
  EXPECT_NEAR(b.root.of[1].value, 1.0, 1e-13);   // |0.01 - 0.02| s * 100
  EXPECT_NEAR(b.root.of[2].value, 15.0, 1e-13);  // |-5 - -20|
  EXPECT_NEAR(b.root.of[3].value, 0.0, 1e-15);   // both minima at 0.03 s
}

TEST(Components, ScalarDifference) {
  Comparison c;
  c.simulated_scalars["contact_time_s"] = 0.346;
  c.recorded_scalars["contact_time_s"] = 0.356;
  const ScoreDefinition d = definition(R"(
[score]
total = "tgc"
[[score.component]]
name = "tgc"
kind = "scalar"
scalar = "contact_time_s"
scale = 100
)");
  EXPECT_NEAR(evaluate(d, c).total, 1.0, 1e-12);  // 10 ms = 1 %
}

// leaves of known values 3, 4 and 12 through scalar differences
Comparison three_four_twelve() {
  Comparison c;
  c.simulated_scalars = {{"a", 3}, {"b", 4}, {"c", 12}};
  c.recorded_scalars = {{"a", 0}, {"b", 0}, {"c", 0}};
  return c;
}

std::string leaf(const std::string& name) {
  return "[[score.component]]\nname = \"" + name + "\"\nkind = \"scalar\"\nscalar = \"" + name + "\"\n";
}

TEST(Components, RmsOfIsTheRootMeanSquareOfTheChildren) {
  const ScoreDefinition d = definition(R"(
[score]
total = "g"
[[score.component]]
name = "g"
kind = "rms_of"
of = ["a", "b"]
)" + leaf("a") + leaf("b"));
  const Breakdown b = evaluate(d, three_four_twelve());
  EXPECT_NEAR(b.total, std::sqrt((9.0 + 16.0) / 2), 1e-14);
  ASSERT_EQ(b.root.of.size(), 2u);
  EXPECT_EQ(b.root.of[0].name, "a");
  EXPECT_EQ(b.root.of[1].value, 4.0);
}

TEST(Components, RmsOfWithWeights) {
  const ScoreDefinition d = definition(R"(
[score]
total = "g"
[[score.component]]
name = "g"
kind = "rms_of"
of = ["a", "b"]
weights = [1, 3]
)" + leaf("a") + leaf("b"));
  EXPECT_NEAR(evaluate(d, three_four_twelve()).total, std::sqrt((9.0 + 3 * 16.0) / 4), 1e-14);
}

TEST(Components, NestedGroups) {
  // sqrt((rms(3, 4)^2 + 12^2) / 2) = sqrt((12.5 + 144) / 2)
  const ScoreDefinition d = definition(R"(
[score]
total = "outer"
[[score.component]]
name = "outer"
kind = "rms_of"
of = ["inner", "c"]
[[score.component]]
name = "inner"
kind = "rms_of"
of = ["a", "b"]
)" + leaf("a") + leaf("b") + leaf("c"));
  const Breakdown b = evaluate(d, three_four_twelve());
  EXPECT_NEAR(b.total, std::sqrt((12.5 + 144.0) / 2), 1e-13);
  EXPECT_NEAR(b.root.of[0].value, std::sqrt(12.5), 1e-14);
  EXPECT_EQ(b.root.of[0].of[1].name, "b");
}

TEST(Components, IdenticalChannelsScoreZero) {
  const Series s = sampled(301, 0.001, [](double t) { return std::sin(20 * t) * 1500; });
  Comparison c;
  c.channels["x"] = {s, s};
  const ScoreDefinition d = definition(R"(
[score]
total = "g"
[[score.component]]
name = "g"
kind = "rms_of"
of = ["r", "p", "t"]
[[score.component]]
name = "r"
kind = "rms"
channel = "x"
scale_by_peak_of = "x"
[[score.component]]
name = "p"
kind = "peak_value"
channel = "x"
[[score.component]]
name = "t"
kind = "peak_time"
channel = "x"
)");
  EXPECT_EQ(evaluate(d, c).total, 0.0);
}

const char* const kRmsOfX = R"(
[score]
total = "x"
[[score.component]]
name = "x"
kind = "rms"
channel = "x"
scale_by_peak_of = "x"
)";

TEST(Components, MissingChannelOrScalarNamesTheComponent) {
  Comparison c;
  try {
    evaluate(definition(kRmsOfX), c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "score component 'x': the comparison has no channel 'x'");
  }
  c.simulated_scalars["a"] = 1;
  EXPECT_THROW(evaluate(definition("[score]\ntotal = \"a\"\n" + leaf("a")), c), std::invalid_argument);
}

TEST(Components, DifferentTimeBasesAreRefused) {
  Comparison c;
  c.channels["x"] = {four(1, 2, 3, 4), Series{{0, 0.01, 0.02}, {1, 2, 3}}};
  EXPECT_THROW(evaluate(definition(kRmsOfX), c), std::invalid_argument);
  c.channels["x"] = {four(1, 2, 3, 4), Series{{0, 0.01, 0.025, 0.03}, {1, 2, 3, 4}}};
  try {
    evaluate(definition(kRmsOfX), c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample 2 at t = 0.02 s simulated but 0.025 s recorded"), std::string::npos)
        << e.what();
  }
  c.channels["x"] = {Series{}, Series{}};
  EXPECT_THROW(evaluate(definition(kRmsOfX), c), std::invalid_argument);
}

TEST(Components, ZeroRecordedPeakIsRefused) {
  Comparison c;
  c.channels["x"] = {four(1, 2, 3, 4), four(0, 0, 0, 0)};
  EXPECT_THROW(evaluate(definition(kRmsOfX), c), std::invalid_argument);
}

TEST(Components, NonFiniteInputGivesANonFiniteTotal) {
  Comparison c;
  c.channels["x"] = {four(1, NAN, 3, 4), four(1, 2, 3, 4)};
  EXPECT_TRUE(std::isnan(evaluate(definition(kRmsOfX), c).total));
  const ScoreDefinition p = definition(R"(
[score]
total = "p"
[[score.component]]
name = "p"
kind = "peak_value"
channel = "x"
)");
  c.channels["x"] = {four(1, 2, NAN, 1), four(1, 2, 3, 4)};
  EXPECT_TRUE(std::isnan(evaluate(p, c).total));
}

}  // namespace
}  // namespace kanegen::fit::test
