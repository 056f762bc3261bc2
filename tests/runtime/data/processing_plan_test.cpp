// Processing plans read from TOML: errors at file:line:col, and a plan applied to a synthetic
// recording (gap fill, GRF events, phase-wise low-pass) with its steps in the provenance.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "kanegen/data/processing.h"
#include "test_support.h"

using namespace kanegen::data;

namespace {
std::string plan_error(const std::string& name, const std::string& text) {
  const auto path = kanegen_test::write_temp(name, text);
  return kanegen_test::error_of([&] { read_processing_plan(path); });
}
}  // namespace

TEST(ProcessingPlan, ErrorsNameFileLineAndColumn) {
  EXPECT_NE(plan_error("p1.toml", "[[step]]\nop = \"smooth\"\n").find("p1.toml:2:6: unknown op 'smooth'"), std::string::npos);
  EXPECT_NE(plan_error("p2.toml", "[[step]]\nop = \"lowpass\"\n").find("p2.toml:1:1: lowpass needs cutoff_hz"), std::string::npos);
  EXPECT_NE(plan_error("p3.toml", "[[step]]\nop = \"fill_gaps\"\nmax_gap = 3\n").find("p3.toml:3:11: unknown key 'max_gap'"),
            std::string::npos);
  EXPECT_NE(plan_error("p4.toml", "[[step]\n").find("p4.toml:1:"), std::string::npos);
  EXPECT_TRUE(matches_pattern("*.x", "C7.x"));
  EXPECT_FALSE(matches_pattern("*.x", "C7.y"));
  EXPECT_TRUE(matches_pattern("r_?nkle.*", "r_ankle.z"));
}

TEST(ProcessingPlan, AppliesStepsAndRecordsThem) {
  Recording r;
  r.name = "synthetic";
  RecordingChannel f{"fz", "N", 100, {}, {}, {"f.mot", "column 2", {}}}, m{"M.x", "m", 100, {}, {}, {"m.trc", "column 3", {}}};
  for (int i = 0; i < 200; ++i) {
    const double t = i / 100.0;
    f.t.push_back(t), m.t.push_back(t);
    f.v.push_back(t >= 0.5 && t < 1.0 ? 800.0 : t >= 1.5 ? 700.0 : 0.0);
    m.v.push_back(std::sin(2 * M_PI * t));
  }
  m.v[30] = m.v[31] = std::nan("");
  r.put(f), r.put(m);
  const auto path = kanegen_test::write_temp("plan_ok.toml",
                                             "[[step]]\nop = \"fill_gaps\"\nchannels = [\"*.x\"]\n\n"
                                             "[[step]]\nop = \"grf_events\"\nforce = [\"fz\"]\n\n"
                                             "[[step]]\nop = \"lowpass\"\nchannels = [\"M.*\"]\ncutoff_hz = 6\n");
  const auto log = apply_processing(r, read_processing_plan(path));
  ASSERT_EQ(log.size(), 3u);
  EXPECT_DOUBLE_EQ(r.event("touchdown"), 0.5);
  EXPECT_DOUBLE_EQ(r.event("takeoff"), 1.0);
  EXPECT_DOUBLE_EQ(r.event("landing"), 1.5);
  const auto& steps = r.channel("M.x").provenance.steps;
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_NE(steps[0].find("gap fill (cubic, <= 3 samples): 1 filled"), std::string::npos) << steps[0];
  EXPECT_NE(steps[1].find("split at touchdown (0.5 s), takeoff (1 s)"), std::string::npos) << steps[1];
  EXPECT_NEAR(r.channel("M.x").v[100], std::sin(2 * M_PI * 1.0), 0.02);
  // a step that cannot run names its [[step]]
  const auto bad = kanegen_test::write_temp("plan_bad.toml", "[[step]]\nop = \"grf_events\"\nforce = [\"nope\"]\n");
  EXPECT_NE(kanegen_test::error_of([&] { apply_processing(r, read_processing_plan(bad)); }).find("plan_bad.toml:1:1: step 1 (grf_events): recording synthetic: no channel 'nope'"),
            std::string::npos);
  // a flight shorter than min_flight_samples merges the landing into the contact: the 0.5 s flight
  // (50 samples) stays a flight at 50, and at 51 the record ends in one contact
  for (int n : {50, 51}) {
    const auto plan = kanegen_test::write_temp(
        "plan_flight.toml", fmt::format("[[step]]\nop = \"grf_events\"\nforce = [\"fz\"]\nmin_flight_samples = {}\n", n));
    const std::string error = kanegen_test::error_of([&] { apply_processing(r, read_processing_plan(plan)); });
    if (n == 50) EXPECT_DOUBLE_EQ(r.event("landing"), 1.5);
    else EXPECT_NE(error.find("no complete contact"), std::string::npos) << error;
  }
  EXPECT_THROW(apply_processing(r, read_processing_plan(kanegen_test::write_temp(
                   "plan_zero.toml", "[[step]]\nop = \"grf_events\"\nforce = [\"fz\"]\nmin_flight_samples = 0\n"))),
               std::exception);
}
