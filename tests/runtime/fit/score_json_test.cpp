// a breakdown as JSON: totals, the nested components and the penalties, in the definition's order
#include <cmath>

#include "kanegen/fit/score_json.h"
#include "test_support.h"

namespace kanegen::fit::test {
namespace {

TEST(ScoreJson, NestedComponentsAndPenalties) {
  const ScoreDefinition d = definition(R"(
[score]
total = "g"
[[score.component]]
name = "g"
kind = "rms_of"
of = ["b", "a"]
[[score.component]]
name = "a"
kind = "scalar"
scalar = "a"
[[score.component]]
name = "b"
kind = "scalar"
scalar = "b"
[[score.penalty]]
name = "p"
kind = "per_unit"
scalar = "a"
weight = 0.5
)");
  Comparison c;
  c.simulated_scalars = {{"a", 3}, {"b", 4}};
  c.recorded_scalars = {{"a", 0}, {"b", 0}};
  const nlohmann::ordered_json j = to_json(evaluate(d, c));
  const double m = std::sqrt(12.5);
  EXPECT_EQ(j.dump(), nlohmann::ordered_json::parse(R"({"total": )" + nlohmann::ordered_json(m + 1.5).dump() +
                                                    R"(, "match": )" + nlohmann::ordered_json(m).dump() +
                                                    R"(, "penalty": 1.5, "components": {"g": {"kind": "rms_of", "value": )" +
                                                    nlohmann::ordered_json(m).dump() +
                                                    R"(, "of": {"b": {"kind": "scalar", "value": 4.0}, "a": {"kind": "scalar", "value": 3.0}}}},
                                                    "penalties": {"p": {"kind": "per_unit", "measured": 3.0, "value": 1.5}}})")
                          .dump());
}

TEST(ScoreJson, PenaltiesGiveTheirThresholds) {
  const ScoreDefinition d = definition(R"(
[score]
total = "a"
[[score.component]]
name = "a"
kind = "scalar"
scalar = "a"
[[score.penalty]]
name = "slip"
kind = "over_limit"
scalar = "a"
scale = 1000
limit = 26.5
weight = 0.1
[[score.penalty]]
name = "rom"
kind = "outside_range"
scalar = "a"
range = [45, 180]
)");
  Comparison c;
  c.simulated_scalars = {{"a", 0.03}};
  c.recorded_scalars = {{"a", 0}};
  const nlohmann::ordered_json p = to_json(evaluate(d, c))["penalties"];
  EXPECT_EQ(p["slip"]["measured"].get<double>(), 30.0);
  EXPECT_EQ(p["slip"]["limit"].get<double>(), 26.5);
  EXPECT_FALSE(p["slip"].contains("range"));
  EXPECT_EQ(p["rom"]["range"], nlohmann::ordered_json({45.0, 180.0}));
  EXPECT_FALSE(p["rom"].contains("limit"));
}

TEST(ScoreJson, NonFiniteValuesAreNull) {
  const ScoreDefinition d = definition("[score]\ntotal = \"a\"\n[[score.component]]\nname = \"a\"\nkind = \"scalar\"\nscalar = \"a\"\n");
  Comparison c;
  c.simulated_scalars = {{"a", NAN}};
  c.recorded_scalars = {{"a", 0}};
  const nlohmann::ordered_json j = to_json(evaluate(d, c));
  EXPECT_TRUE(j["total"].is_null());
  EXPECT_TRUE(j["components"]["a"]["value"].is_null());
}

}  // namespace
}  // namespace kanegen::fit::test
