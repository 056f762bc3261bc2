#include "kanegen/report/diagnosis_sections.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.h"

namespace kanegen::report {
namespace {

TEST(DiagnosisSections, SumsTheBandsIntoChannelByPhase) {
  const Json t = Json::parse(R"({"phases": [{"name": "impact"}, {"name": "push"}],
      "cells": [{"channel": "knee", "phase": "impact", "band": "low", "score_share": 0.25},
                {"channel": "knee", "phase": "impact", "band": "rest", "score_share": 0.125},
                {"channel": "grf", "phase": "push", "band": "low", "score_share": 0.5}]})");
  const Json h = where_heatmap("trial_0", t);
  EXPECT_EQ(h["rows"], Json({"knee", "grf"}));
  EXPECT_EQ(h["columns"], Json({"impact", "push"}));
  EXPECT_EQ(h["values"], Json({{0.375, nullptr}, {nullptr, 0.5}}));
}

TEST(DiagnosisSections, RanksCandidatesByTheirHeldOutGain) {
  const std::string dir = test::fresh_folder();
  test::write(dir + "/diagnosis.json", R"({"summary": "The base model lacks knee.", "rule": {"per_parameter": 0.05},
      "rounds": [{"round": 1, "control": {"fit": 3.0, "held_out_mean": 3.2},
        "candidates": [{"mechanism": "heel", "new_numbers": 2, "fit": 2.9, "held_out_improvement": 0.1, "passed": false},
                       {"mechanism": "knee", "new_numbers": 2, "fit": 2.6, "held_out_improvement": 1.2, "passed": true}],
        "accepted": "knee"}]})");
  const std::vector<Json> ss = diagnosis_sections(dir);
  ASSERT_EQ(ss.size(), 2u);
  EXPECT_EQ(ss[0]["items"][0]["text"], "The base model lacks knee.");
  const Json& rows = ss[1]["items"][0]["rows"];
  EXPECT_EQ(rows[0][0], "knee");
  EXPECT_EQ(rows[0][8], "yes");
  EXPECT_EQ(rows[0][9], "accepted");
  EXPECT_EQ(rows[1][0], "heel");
  EXPECT_EQ(rows[2][0], "(control)");
}

TEST(DiagnosisSections, OverlaysEachTrialBeforeAndAfter) {
  const std::string dir = test::fresh_folder();
  test::write(dir + "/diagnosis.json", R"({"summary": "", "rule": {"seeds": [1, 2]},
      "base": {"seeds": [3.0, 2.9], "held_out": {"trial_1": 3.1}}, "where": {"trials": {"trial_0": {}, "trial_1": {}}},
      "after": {"fit_files": ")" + dir + R"(/round_1/control/fit"}})");
  // the base fit is seed 2's; the after fit's simulation has another time base
  test::write(dir + "/base/seed_2/trial_0/comparison.csv", "time_s,knee_rad_simulated,knee_rad_recorded\n0,1,1.5\n0.5,2,2.5\n1,3,3.5\n");
  test::write(dir + "/round_1/control/fit/trial_0/comparison.csv", "time_s,knee_rad_simulated,knee_rad_recorded\n0,10,1.5\n0.75,40,3\n");
  test::write(dir + "/base/held_out_trial_1/fit/trial_1/comparison.csv", "time_s,grf_N_simulated,grf_N_recorded\n0,1,2\n1,3,4\n");
  test::write(dir + "/round_1/control/held_out_trial_1/fit/trial_1/comparison.csv", "time_s,grf_N_simulated,grf_N_recorded\n0,5,2\n1,6,4\n");
  const std::vector<Json> ss = diagnosis_sections(dir);
  ASSERT_EQ(ss.size(), 3u);
  EXPECT_EQ(ss[1]["title"], "Fitted trial trial_0: before and after");
  const Json& knee = ss[1]["items"][0];
  EXPECT_EQ(knee["x"], Json({0, 0.5, 1}));
  const double deg = 180 / M_PI;
  // in degrees, to the 6 digits kept
  EXPECT_NEAR(knee["series"][0]["y"][2].get<double>(), 3 * deg, 5e-6 * 3 * deg);
  EXPECT_NEAR(knee["series"][1]["y"][1].get<double>(), 30 * deg, 5e-6 * 30 * deg);  // 10 + (40 - 10) * 0.5 / 0.75
  EXPECT_TRUE(knee["series"][1]["y"][2].is_null());                                  // after its simulation ended
  EXPECT_NEAR(knee["series"][2]["y"][1].get<double>(), 2.5 * deg, 5e-6 * 2.5 * deg);
  EXPECT_EQ(ss[2]["title"], "Held-out trial trial_1: before and after");
  EXPECT_EQ(ss[2]["items"][0]["series"][1]["y"], Json({5, 6}));
}

}  // namespace
}  // namespace kanegen::report
