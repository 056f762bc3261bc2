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

TEST(SpectralSections, LeavesAFolderWithoutSpectraAlone) {
  const std::string dir = test::fresh_folder();
  test::write(dir + "/timeseries.csv", "time_s,x\n0,1\n");
  EXPECT_TRUE(spectral_sections(dir, "").empty());
}

}  // namespace
}  // namespace kanegen::report
