#include "kanegen/report/diagnosis_sections.h"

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

}  // namespace
}  // namespace kanegen::report
