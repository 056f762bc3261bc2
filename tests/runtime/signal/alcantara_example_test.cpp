// Regression check of the Alcantara 2022 real-data example (examples/spectral/alcantara): reruns
// it and compares its output with the committed expected/ files. The toolkit's correctness rests
// on the known-answer tests; this guards the example's numbers. Skipped without ../shared.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> read_rows(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line, field;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream fields(line);
    while (std::getline(fields, field, ',')) row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

bool as_number(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0';
}

// same shape and text; numbers equal within 1e-6 relative (plus 1e-12 absolute)
void expect_same_table(const fs::path& actual, const fs::path& expected) {
  const auto a = read_rows(actual), e = read_rows(expected);
  ASSERT_FALSE(e.empty()) << expected << " missing or empty";
  ASSERT_EQ(a.size(), e.size()) << actual;
  for (std::size_t i = 0; i < e.size(); ++i) {
    ASSERT_EQ(a[i].size(), e[i].size()) << actual << " row " << i + 1;
    for (std::size_t j = 0; j < e[i].size(); ++j) {
      double x = 0, y = 0;
      if (as_number(e[i][j], y) && as_number(a[i][j], x))
        EXPECT_NEAR(x, y, 1e-6 * std::abs(y) + 1e-12) << actual << " row " << i + 1 << " column " << j + 1;
      else
        EXPECT_EQ(a[i][j], e[i][j]) << actual << " row " << i + 1 << " column " << j + 1;
    }
  }
}

}  // namespace

TEST(AlcantaraExample, RerunMatchesCommittedOutput) {
  const char* env = std::getenv("KANEGEN_SHARED_DIR");
  const fs::path shared = env && *env ? env : KANEGEN_SHARED_DIR_DEFAULT;
  if (!fs::exists(shared / "data/real/alcantara2022_sacral_accel_running.csv"))
    GTEST_SKIP() << "reference material absent: " << (shared / "data/real").string()
                 << "/alcantara2022_* not found (set KANEGEN_SHARED_DIR)";

  const fs::path out = KANEGEN_ALCANTARA_OUT;
  fs::remove_all(out);
  const std::string command = "KANEGEN_SHARED_DIR='" + shared.string() + "' KANEGEN_ALCANTARA_SPECTRAL='" +
                              KANEGEN_ALCANTARA_PROGRAM + "' bash '" KANEGEN_ALCANTARA_RUN "' '" +
                              out.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const fs::path expected = KANEGEN_ALCANTARA_EXPECTED;
  expect_same_table(out / "band_summary.csv", expected / "band_summary.csv");
  expect_same_table(out / "ensemble_psd.csv", expected / "ensemble_psd.csv");
  EXPECT_TRUE(fs::exists(out / "windows/window_31.csv"));
}
