// the penalty kinds at and beyond their thresholds, against hand-computed numbers
#include <cmath>
#include <stdexcept>

#include "test_support.h"

namespace kanegen::fit::test {
namespace {

// a definition whose match score is 0 (a scalar compared with itself) and the given penalties
ScoreDefinition with_penalties(const std::string& penalties) {
  return definition(R"(
[score]
total = "zero"
[[score.component]]
name = "zero"
kind = "scalar"
scalar = "zero"
)" + penalties);
}

Comparison base() {
  Comparison c;
  c.simulated_scalars["zero"] = c.recorded_scalars["zero"] = 0;
  return c;
}

const char* const kSlip = R"(
[[score.penalty]]
name = "slip"
kind = "over_limit"
scalar = "slip_m"
scale = 1000
limit = 26.5
weight = 0.1
)";

TEST(Penalties, OverLimitOfAScalar) {
  const ScoreDefinition d = with_penalties(kSlip);
  Comparison c = base();
  c.simulated_scalars["slip_m"] = 0.0265;
  EXPECT_NEAR(evaluate(d, c).total, 0.0, 1e-12);  // exactly at the limit
  c.simulated_scalars["slip_m"] = 0.0200;
  EXPECT_EQ(evaluate(d, c).total, 0.0);
  c.simulated_scalars["slip_m"] = 0.0285;  // 2 mm beyond
  const Breakdown b = evaluate(d, c);
  EXPECT_NEAR(b.total, 0.2, 1e-12);
  EXPECT_NEAR(b.penalty, 0.2, 1e-12);
  EXPECT_EQ(b.match, 0.0);
  ASSERT_EQ(b.penalties.size(), 1u);
  EXPECT_EQ(b.penalties[0].name, "slip");
  EXPECT_NEAR(b.penalties[0].measured, 28.5, 1e-12);
}

TEST(Penalties, OverLimitOfAChannelTakesItsLargestValue) {
  const ScoreDefinition d = with_penalties(R"(
[[score.penalty]]
name = "d"
kind = "over_limit"
channel = "def_m"
scale = 1000
limit = 7.5
weight = 0.1
[[score.penalty]]
name = "d_abs"
kind = "over_limit"
channel = "def_m"
scale = 1000
absolute = true
limit = 7.5
weight = 0.1
)");
  Comparison c = base();
  c.simulated_only["def_m"] = Series{{0, 0.001, 0.002}, {0.002, 0.0085, -0.0105}};
  const Breakdown b = evaluate(d, c);
  EXPECT_NEAR(b.penalties[0].value, 0.1, 1e-12);  // 8.5 mm: 1 mm beyond
  EXPECT_NEAR(b.penalties[1].value, 0.3, 1e-12);  // |-10.5| mm: 3 mm beyond
  EXPECT_NEAR(b.total, 0.4, 1e-12);
}

TEST(Penalties, OutsideRangeTakesTheLargestExcursionEitherSide) {
  // a knee flexion (rad) as Table 7.5's included angle 180 - flexion (deg), range [45, 180]
  const ScoreDefinition d = with_penalties(R"(
[[score.penalty]]
name = "knee"
kind = "outside_range"
channel = "knee_flexion_rad"
scale = -57.29577951308232
offset = 180
range = [45, 180]
weight = 1.0
)");
  Comparison c = base();
  auto knee = [&](std::vector<double> deg) {
    Series s;
    for (std::size_t i = 0; i < deg.size(); ++i) {
      s.t.push_back(0.001 * i);
      s.v.push_back(deg[i] * kDeg);
    }
    c.simulated_only["knee_flexion_rad"] = s;
    return evaluate(d, c).total;
  };
  EXPECT_NEAR(knee({0, 60, 135}), 0.0, 1e-12);    // at both limits
  EXPECT_NEAR(knee({-3, 60, 130}), 3.0, 1e-12);   // 183 deg: 3 beyond the upper limit
  EXPECT_NEAR(knee({-1, 60, 140}), 5.0, 1e-12);   // 40 deg: 5 below the lower limit, the larger
}

TEST(Penalties, OutsideRangeReadsTheSimulatedHalfOfAChannelPair) {
  const ScoreDefinition d = with_penalties(R"(
[[score.penalty]]
name = "x"
kind = "outside_range"
channel = "x"
range = [0, 1]
weight = 2
)");
  Comparison c = base();
  c.channels["x"] = {Series{{0, 1}, {0.5, 1.25}}, Series{{0, 1}, {9, 9}}};
  EXPECT_NEAR(evaluate(d, c).total, 0.5, 1e-15);
}

TEST(Penalties, PerUnitOfAScalar) {
  const ScoreDefinition d = with_penalties(R"(
[[score.penalty]]
name = "premature_take_off"
kind = "per_unit"
scalar = "flight_time_before_min_s"
scale = 1000
weight = 1.0
)");
  Comparison c = base();
  c.simulated_scalars["flight_time_before_min_s"] = 0;
  EXPECT_EQ(evaluate(d, c).total, 0.0);
  c.simulated_scalars["flight_time_before_min_s"] = 0.005;
  EXPECT_NEAR(evaluate(d, c).total, 5.0, 1e-12);  // 1.0 per ms
  c.simulated_scalars["flight_time_before_min_s"] = 0.0005;
  EXPECT_NEAR(evaluate(d, c).total, 0.5, 1e-12);  // in proportion, not whole ms
}

TEST(Penalties, PenaltiesAddToTheMatchScore) {
  const ScoreDefinition d = definition(std::string(R"(
[score]
total = "jh"
[[score.component]]
name = "jh"
kind = "scalar"
scalar = "jump_height_m"
scale = 100
)") + kSlip);
  Comparison c;
  c.simulated_scalars = {{"jump_height_m", 0.30}, {"slip_m", 0.0365}};
  c.recorded_scalars = {{"jump_height_m", 0.33}};
  const Breakdown b = evaluate(d, c);
  EXPECT_NEAR(b.match, 3.0, 1e-12);
  EXPECT_NEAR(b.penalty, 1.0, 1e-12);
  EXPECT_NEAR(b.total, 4.0, 1e-12);
}

TEST(Penalties, MissingInputNamesThePenalty) {
  try {
    evaluate(with_penalties(kSlip), base());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "score penalty 'slip': the comparison has no simulated scalar 'slip_m'");
  }
}

TEST(Penalties, NonFiniteInputGivesANonFinitePenalty) {
  Comparison c = base();
  c.simulated_scalars["slip_m"] = NAN;
  const Breakdown b = evaluate(with_penalties(kSlip), c);
  EXPECT_TRUE(std::isnan(b.penalties[0].value));
  EXPECT_TRUE(std::isnan(b.total));
}

}  // namespace
}  // namespace kanegen::fit::test
