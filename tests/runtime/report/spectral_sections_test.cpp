#include "kanegen/report/spectral_sections.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace kanegen::report {
namespace {

TEST(SpectralSections, PlotsEveryFrequencyTableAgainstFrequency) {
  const std::string dir = test::fresh_folder();
  test::write(dir + "/b_psd.csv", "frequency_hz,shank_psd,mtp_psd\n0,1e-3,2e-3\n2,0.5,0.25\n");
  test::write(dir + "/a_transfer.csv", "frequency_hz,gain\n0,0\n2,1.5\n");
  test::write(dir + "/timeseries.csv", "time_s,x\n0,1\n");
  const std::vector<Json> ss = spectral_sections(dir, "");
  ASSERT_EQ(ss.size(), 1u);
  const Json& items = ss[0]["items"];
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0]["title"], "a_transfer.csv");
  EXPECT_FALSE(items[0]["log_y"].get<bool>());  // a zero has no logarithm
  EXPECT_EQ(items[1]["title"], "b_psd.csv");
  EXPECT_TRUE(items[1]["log_y"].get<bool>());
  EXPECT_EQ(items[1]["x_label"], "frequency (Hz)");
  EXPECT_EQ(items[1]["x"], Json({0, 2}));
  EXPECT_EQ(items[1]["series"][1]["label"], "mtp_psd");
  EXPECT_EQ(items[1]["series"][1]["y"], Json({2e-3, 0.25}));
}

TEST(SpectralSections, BandSummaryAsATable) {
  // the shape kanegen spectral --summary writes: a reference signal without a transfer function
  const std::string dir = test::fresh_folder();
  test::write(dir + "/summary.json", R"({"input": "in.csv", "reference": "com", "signals": [
    {"name": "com", "peak": {"value": 3.5, "time_s": 0.01},
     "bands": [{"low_hz": 2, "high_hz": 14, "bins": 7, "power": 0.25, "mean_psd": 0.02, "peak_psd": 0.05,
                "peak_frequency_hz": 6}]},
    {"name": "sacrum", "peak": {"value": 7.0, "time_s": 0.012, "latency_s": 0.002},
     "bands": [{"low_hz": 2, "high_hz": 14, "bins": 7, "power": 0.5, "mean_psd": 0.04, "peak_psd": 0.125,
                "peak_frequency_hz": 8, "tf_db": 3.0103, "mean_tf_db": 2.9}]}]})");
  test::write(dir + "/score.json", R"({"fitted_mean": 1.0})");
  const std::vector<Json> ss = spectral_sections(dir, "");
  ASSERT_EQ(ss.size(), 1u);
  const Json& items = ss[0]["items"];
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0]["type"], "table");
  EXPECT_EQ(items[0]["title"], "summary.json: bands");
  ASSERT_EQ(items[0]["rows"].size(), 2u);
  EXPECT_EQ(items[0]["rows"][0], Json({"com", "2-14", 0.25, 0.02, 0.05, 6, "-"}));
  EXPECT_EQ(items[0]["rows"][1], Json({"sacrum", "2-14", 0.5, 0.04, 0.125, 8, 3.0103}));
}

TEST(SpectralSections, LeavesAFolderWithoutSpectraAlone) {
  const std::string dir = test::fresh_folder();
  test::write(dir + "/timeseries.csv", "time_s,x\n0,1\n");
  EXPECT_TRUE(spectral_sections(dir, "").empty());
}

}  // namespace
}  // namespace kanegen::report
