// CsvWriter: every number reads back to the same double; the file appears only when closed
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "kanegen/csv.h"

namespace fs = std::filesystem;

namespace {

std::string scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / "kanegen_csv_test";
  fs::create_directories(d);
  return (d / name).string();
}

}  // namespace

TEST(CsvWriter, NumbersReadBackExactly) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 200; ++i)
    rows.push_back({i * 1e-3, std::ldexp(mantissa(rng), exponent(rng)), mantissa(rng), 1.0 / 3.0, -0.0});
  const std::string path = scratch("exact.csv");
  kanegen::CsvWriter w(path, {"time", "a", "b", "third", "zero"});
  for (const auto& r : rows) w.row(r);
  w.close();
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,a,b,third,zero");
  for (const auto& r : rows) {
    ASSERT_TRUE(std::getline(in, line));
    std::stringstream ss(line);
    std::string field;
    for (double want : r) {
      ASSERT_TRUE(std::getline(ss, field, ','));
      EXPECT_EQ(std::strtod(field.c_str(), nullptr), want) << field;
    }
  }
}

TEST(CsvWriter, UnclosedWriterLeavesNoFile) {
  const std::string path = scratch("unclosed.csv");
  fs::remove(path);
  {
    kanegen::CsvWriter w(path, {"time"});
    w.row({1.0});
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(kanegen::CsvWriter(path, {"time", "x"}).row({1.0}), std::invalid_argument);
}
