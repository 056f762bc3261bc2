#include "kanegen/report/match_sections.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace kanegen::report {
namespace {

const Json* find_section(const std::vector<Json>& ss, const std::string& id) {
  for (const Json& s : ss)
    if (s["id"] == id) return &s;
  return nullptr;
}

class MatchSections : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::fresh_folder();
    test::write(dir + "/score.json", R"({"trials": {
        "a": {"fitted": true, "total": 1.5, "match": 1.25, "penalty": 0.25, "failed": false, "values": {"k": 2.5}},
        "b": {"fitted": false, "total": 1000, "match": 0, "penalty": 0, "failed": true, "values": {}}},
      "fitted_mean": 1.5, "simulations": 40, "rounds": 2, "failed_simulations": 1, "parameters": ["k"]})");
    test::write(dir + "/convergence.csv", "round,simulations,best_score,wall_s\n1,20,3.5,0.1\n2,40,1.5,0.2\n");
    test::write(dir + "/a/score.json", R"({"total": 1.5, "match": 1.25, "penalty": 0.25,
        "components": {"score": {"kind": "rms_of", "value": 1.25, "of": {"grf": {"kind": "rms", "value": 1.0},
                                                                         "angles": {"kind": "rms", "value": 1.5}}}},
        "penalties": {"slip": {"kind": "over_limit", "measured": 0.03, "value": 0.25, "limit": 0.0265},
                      "rom": {"kind": "outside_range", "measured": 0, "value": 0, "range": [45, 180]}}, "fitted": true})");
    test::write(dir + "/a/timeseries.csv", "time_s,grf_y_N\n0,1\n0.5,2\n");
    test::write(dir + "/a/comparison.csv", "time_s,grf_vertical_N_simulated,grf_vertical_N_recorded\n0,1,1.5\n0.5,2,2.5\n");
    test::write(dir + "/b/score.json", R"({"total": 1000, "error": "CVODE failed at t = 0.1", "fitted": false})");
  }
  std::string dir;
};

TEST_F(MatchSections, ShowsTrialsCountsAndConvergence) {
  const std::vector<Json> ss = match_sections(dir, "", "");
  const Json& items = (*find_section(ss, "score"))["items"];
  EXPECT_EQ(items[0]["rows"][0], Json({"fitted_mean", 1.5}));
  EXPECT_EQ(items[0]["rows"][3], Json({"failed_simulations", 1}));
  EXPECT_EQ(items[1]["rows"][0], Json({"a", "yes", 1.5, 1.25, 0.25, "no"}));
  EXPECT_EQ(items[1]["rows"][1], Json({"b", "no", 1000, 0, 0, "yes"}));
  const Json& conv = items[2];
  EXPECT_EQ(conv["type"], "plot");
  EXPECT_TRUE(conv["log_y"].get<bool>());
  EXPECT_EQ(conv["x"], Json({20, 40}));
  EXPECT_EQ(conv["series"][0]["y"], Json({3.5, 1.5}));
}

TEST_F(MatchSections, BreaksEachTrialsScoreDown) {
  const std::vector<Json> ss = match_sections(dir, "", "");
  const Json& a = (*find_section(ss, "a-breakdown"))["items"];
  EXPECT_EQ(a[0]["rows"], Json({{"score", "rms_of", 1.25}, {"  grf", "rms", 1.0}, {"  angles", "rms", 1.5}}));
  EXPECT_EQ(a[1]["rows"][0], Json({"slip", "over_limit", 0.03, 0.0265, 0.25}));
  EXPECT_EQ(a[1]["rows"][1], Json({"rom", "outside_range", 0, "[45,180]", 0}));
  const Json& b = (*find_section(ss, "b-breakdown"))["items"];
  EXPECT_EQ(b[0]["text"], "failed: CVODE failed at t = 0.1");
  EXPECT_EQ((*find_section(ss, "values"))["items"][0]["rows"][0], Json({"a", "k", 2.5}));
}

TEST_F(MatchSections, ShowsEachSimulatedTrialAgainstItsRecording) {
  const std::vector<Json> ss = match_sections(dir, "", "");
  const Json* grf = find_section(ss, "a-grf");
  ASSERT_NE(grf, nullptr);
  EXPECT_EQ((*grf)["items"][0]["series"][1]["y"], Json({1.5, 2.5}));
  EXPECT_EQ(find_section(ss, "b-grf"), nullptr);  // the failed trial has no simulation
}

}  // namespace
}  // namespace kanegen::report
