#include "kanegen/signal/csv_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace ks = kanegen::signal;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace {

ks::CsvTable parse(const std::string& text) {
  std::istringstream in(text);
  return ks::parse_csv_table(in, "in.csv");
}

// the message of the std::runtime_error that parsing `text` throws
std::string parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CsvTable, ParsesSimulateStyleOutput) {
  const ks::CsvTable t = parse("time,q1,q2\r\n0,1,2\r\n\r\n0.01, 1.5 ,-2e-3\n0.02,2,3\n");
  ASSERT_EQ(t.names, (std::vector<std::string>{"time", "q1", "q2"}));
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.column("q1")[1], 1.5);
  EXPECT_DOUBLE_EQ(t.column("q2")[1], -2e-3);
  EXPECT_EQ(t.row_line, (std::vector<std::size_t>{2, 4, 5}));
  EXPECT_NEAR(ks::uniform_sampling_rate_hz(t), 100.0, 1e-9);
  EXPECT_EQ(ks::first_row_at_or_after(t, 0.005), 1u);
  EXPECT_EQ(ks::first_row_at_or_after(t, 0.00999999), 1u);
  EXPECT_EQ(ks::first_row_at_or_after(t, -1), 0u);
  EXPECT_THROW(ks::first_row_at_or_after(t, 0.5), std::runtime_error);
  EXPECT_EQ(parse("\"time\",\"a b\"\n0,1\n1,2\n").names[1], "a b");
}

TEST(CsvTable, ErrorsNameFileAndLine) {
  EXPECT_THAT(parse_error(""), StartsWith("in.csv:0: empty file"));
  EXPECT_THAT(parse_error("\n\n"), StartsWith("in.csv:2: empty file"));
  EXPECT_THAT(parse_error("t,a\n0,1\n1,2\n"), StartsWith("in.csv:1: first column must be 'time'"));
  EXPECT_THAT(parse_error("time\n0\n1\n"), StartsWith("in.csv:1: no signal columns"));
  EXPECT_THAT(parse_error("time,a,a\n0,1,1\n"), StartsWith("in.csv:1: column 'a' appears twice"));
  EXPECT_THAT(parse_error("time,,a\n0,1,1\n"), StartsWith("in.csv:1: empty column name"));
  EXPECT_THAT(parse_error("time,a,b\n0,1,2\n0.1,1\n"), StartsWith("in.csv:3: expected 3 fields as in the header, found 2"));
  EXPECT_THAT(parse_error("time,a\n0,1\n0.1,2,\n"), StartsWith("in.csv:3: expected 2 fields"));
  EXPECT_THAT(parse_error("time,a\n0,1\n0.1,2\n0.2,abc\n"), StartsWith("in.csv:4: column 'a': cannot read 'abc' as a number"));
  EXPECT_THAT(parse_error("time,a\n0,1\n0.1,2x\n"), StartsWith("in.csv:3: column 'a': cannot read '2x'"));
  EXPECT_THAT(parse_error("time,a\n0,1\n0.1,\n"), StartsWith("in.csv:3: column 'a': cannot read ''"));
  EXPECT_THAT(parse_error("time,a\n0,1\n0.1,nan\n"), StartsWith("in.csv:3: column 'a': value 'nan' is not a finite number"));
  EXPECT_THAT(parse_error("time,a\n0,1\n"), StartsWith("in.csv:2: needs at least 2 data rows, has 1"));
}

TEST(CsvTable, TimeMustBeUniform) {
  auto rate_error = [](const std::string& text) {
    try {
      ks::uniform_sampling_rate_hz(parse(text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(rate_error("time,a\n0,1\n0.01,1\n0.025,1\n0.03,1\n"), StartsWith("in.csv:4: time 0.025 s is off the uniform step 0.01 s"));
  // a missing row is found at its own line, however long the file
  std::string missing = "time,a\n";
  for (int i = 0; i < 400; ++i)
    if (i != 300) missing += std::to_string(i * 0.01) + ",1\n";
  EXPECT_THAT(rate_error(missing), StartsWith("in.csv:302: time 3.01 s is off the uniform step 0.01 s of the file (2 steps"));
  EXPECT_THAT(rate_error("time,a\n0,1\n0.01,1\n0.01,1\n0.03,1\n"), StartsWith("in.csv:4: time 0.01 does not increase"));
  EXPECT_THAT(rate_error("time,a\n0,1\n0,1\n"), StartsWith("in.csv:3: time 0 does not increase"));
  // printed with 6 significant digits, as text output often is: still uniform
  EXPECT_EQ(rate_error("time,a\n0,1\n0.00333333,1\n0.00666667,1\n0.01,1\n"), "(no error)");
}

TEST(CsvTable, MissingColumnAndFile) {
  const ks::CsvTable t = parse("time,ax,ay\n0,1,2\n1,2,3\n");
  try {
    t.column("az");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("in.csv: no column 'az' (columns: time, ax, ay)"));
  }
  try {
    ks::read_csv_table("/nonexistent/file.csv");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/file.csv: cannot open file");
  }
}
