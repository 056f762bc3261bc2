#include "kanegen/report/csv_columns.h"

#include <cmath>

#include <gtest/gtest.h>

namespace kanegen::report {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_csv_columns(text, "f.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(CsvColumns, ReadsColumnsByName) {
  const CsvColumns c = parse_csv_columns("time_s,a,\"b\"\r\n0,1.5,-2e-3\n\n0.001,nan,4\n", "f.csv");
  ASSERT_EQ(c.names, (std::vector<std::string>{"time_s", "a", "b"}));
  EXPECT_EQ(c.rows(), 2u);
  EXPECT_EQ(*c.find("time_s"), (std::vector<double>{0, 0.001}));
  EXPECT_EQ((*c.find("a"))[0], 1.5);
  EXPECT_TRUE(std::isnan((*c.find("a"))[1]));
  EXPECT_EQ(*c.find("b"), (std::vector<double>{-2e-3, 4}));
  EXPECT_EQ(c.find("c"), nullptr);
}

TEST(CsvColumns, PlacesErrorsAtLineAndColumn) {
  EXPECT_EQ(error_of(""), "f.csv:1:1: empty file: expected a header row");
  EXPECT_EQ(error_of("t,a,a\n"), "f.csv:1:5: column 'a' repeats");
  EXPECT_EQ(error_of("t,,a\n"), "f.csv:1:3: empty column name");
  EXPECT_EQ(error_of("t,a\n0,1\n1,x2\n"), "f.csv:3:3: 'x2' is not a number");
  EXPECT_EQ(error_of("t,a\n0,1,2\n"), "f.csv:2:1: 3 fields, the header has 2");
}

TEST(CsvColumns, NamesAFileItCannotRead) {
  EXPECT_THROW(read_csv_columns("/nonexistent/timeseries.csv"), std::runtime_error);
}

}  // namespace
}  // namespace kanegen::report
