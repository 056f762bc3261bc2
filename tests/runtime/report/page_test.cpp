#include "kanegen/report/page.h"

#include <gtest/gtest.h>

#include "kanegen/report/folder.h"
#include "test_support.h"

namespace kanegen::report {
namespace {

// the JSON between the data element's tags
Json data_of(const std::string& page) {
  const std::string open = "<script id=\"report-data\" type=\"application/json\">";
  const std::size_t a = page.find(open) + open.size(), b = page.find("</script>", a);
  return Json::parse(page.substr(a, b - a));
}

TEST(Page, InlinesTheDataUplotAndItsLicence) {
  const Json doc = {{"title", "a < b & c"}, {"sections", Json::array({section("s", "</script><b>", Json::array())})}};
  const std::string page = page_html(doc);
  EXPECT_NE(page.find("<title>a &lt; b &amp; c</title>"), std::string::npos);
  EXPECT_EQ(data_of(page), doc);  // a '<' in the data cannot end its element
  EXPECT_NE(page.find("uPlot"), std::string::npos);
  EXPECT_NE(page.find("Copyright (c) 2022 Leon Sorokin"), std::string::npos);
  EXPECT_EQ(page.find("@@"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

TEST(Page, SaysWhichFolderItCannotReport) {
  const std::string dir = test::fresh_folder();
  try {
    folder_document(dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir + ": not an output folder of kanegen run, match or diagnose "
                                           "(no diagnosis.json, score.json or timeseries.csv)");
  }
  test::write(dir + "/score.json", "{\"trials\": {}\n,}");
  try {
    folder_document(dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, dir.size() + 17), dir + "/score.json:2:2: ");
  }
}

TEST(Page, IsWrittenWholeOrNotAtAll) {
  const std::string dir = test::fresh_folder();
  test::write(dir + "/timeseries.csv", "time_s,grf_y_N\n0,1\n0.5,x\n");
  EXPECT_THROW(write_report(dir, dir + "/report.html"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir + "/report.html"));
  test::write(dir + "/timeseries.csv", "time_s,grf_y_N\n0,1\n0.5,2\n");
  const std::size_t bytes = write_report(dir, dir + "/report.html");
  EXPECT_EQ(std::filesystem::file_size(dir + "/report.html"), bytes);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 2);
}

}  // namespace
}  // namespace kanegen::report
