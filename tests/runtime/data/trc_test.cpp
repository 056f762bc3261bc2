// .trc marker files: exact values of a small file, gaps as NaN, errors with file:line, fuzzing
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "kanegen/data/trc.h"
#include "test_support.h"

using namespace kanegen::data;
using kanegen_test::error_of;

namespace {

// two markers, three frames at 50 Hz; frame 2 has a blank LASI y, frame 3 lacks RASI entirely
// and LASI z is "nan"
const std::string kTrc =
    "PathFileType\t4\t(X/Y/Z)\tsmall.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "50\t50\t3\t2\tmm\t50\t1\t3\n"
    "Frame#\tTime\tLASI\t\t\tRASI\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "1\t0\t1.5\t2.5\t3.5\t-1\t-2\t-3\n"
    "2\t0.02\t1.25\t\t3.25\t-1.5\t-2.5\t-3.5\n"
    "3\t0.04\t1.125\t2.125\tnan\n";

ChannelTable parse(const std::string& text, const std::string& name = "small.trc") {
  std::istringstream in(text);
  return parse_trc(in, name);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST(Trc, SmallFileExactValues) {
  const ChannelTable t = parse(kTrc);
  ASSERT_EQ(t.channels.size(), 6u);
  EXPECT_EQ(t.channels[0].name, "LASI.x");
  EXPECT_EQ(t.channels[5].name, "RASI.z");
  const Channel& x = t.channel("LASI.x");
  EXPECT_EQ(x.unit, "mm");
  EXPECT_EQ(x.rate_hz, 50.0);
  EXPECT_EQ(x.t, (std::vector<double>{0.0, 0.02, 0.04}));
  EXPECT_EQ(x.v, (std::vector<double>{1.5, 1.25, 1.125}));
  EXPECT_EQ(x.source, "small.trc: column 3 (LASI X)");
  EXPECT_EQ(t.channel("LASI.y").v[0], 2.5);
  EXPECT_TRUE(std::isnan(t.channel("LASI.y").v[1]));  // blank field
  EXPECT_EQ(t.channel("LASI.y").v[2], 2.125);
  EXPECT_TRUE(std::isnan(t.channel("LASI.z").v[2]));  // "nan"
  EXPECT_EQ(t.channel("RASI.z").v[1], -3.5);
  for (const char* c : {"RASI.x", "RASI.y", "RASI.z"}) EXPECT_TRUE(std::isnan(t.channel(c).v[2])) << c;  // missing
  ASSERT_NE(t.meta("OrigDataStartFrame"), nullptr);
  EXPECT_EQ(*t.meta("OrigDataStartFrame"), "1");
}

TEST(Trc, BlankSeparatedFileWithoutAxisLine) {
  const ChannelTable t = parse(
      "PathFileType 4 (X/Y/Z) b.trc\nDataRate NumFrames NumMarkers Units\n100 2 1 m\nFrame# Time TOE\n"
      "1 0.00 0.1 0.2 0.3\n2 0.01 0.4 0.5 0.6\n");
  EXPECT_EQ(t.channel("TOE.z").v, (std::vector<double>{0.3, 0.6}));
  EXPECT_EQ(t.channel("TOE.z").unit, "m");
}

TEST(Trc, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "PathFileType", "Path")); }),
            "small.trc:1: not a TRC file: line 1 should start with 'PathFileType'");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "50\t50\t3\t2", "50\t50\t3\t3")); }),
            "small.trc:4: NumMarkers is 3 (line 3) but this line names 2 markers");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "50\t50\t3\t2", "50\t50\t4\t2")); }),
            "small.trc:3: NumFrames is 4 but the file has 3 data rows");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "50\t50\t3", "fast\t50\t3")); }),
            "small.trc:3: DataRate 'fast' is not a positive number");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "Units\t", "Unit\t")); }), "small.trc:2: header has no 'Units'");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "1.25", "1.2.5")); }),
            "small.trc:8: field 3 ('1.2.5') is not a number");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "3\t0.04", "3\t0.02")); }), "small.trc:9: Time 0.02 does not increase");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "-3.5\n", "-3.5\t7\n")); }),
            "small.trc:8: row has 9 fields, more than the 8 of Frame#, Time and x y z per marker");
  EXPECT_EQ(error_of([] { parse(replace(kTrc, "RASI", "LASI")); }), "small.trc:4: marker 'LASI' named twice");
  EXPECT_EQ(error_of([] { parse("PathFileType\t4\n"); }),
            "small.trc:2: file ends where the header keys (DataRate, ...) was expected");
  EXPECT_EQ(error_of([] { read_trc("/nonexistent/x.trc"); }), "/nonexistent/x.trc: cannot open the file");
}

TEST(Trc, ReadsFromDisk) {
  const auto path = kanegen_test::write_temp("small.trc", kTrc);
  EXPECT_EQ(read_trc(path).channel("RASI.y").v[0], -2.0);
}

TEST(Trc, FuzzedCopiesSucceedOrThrowDataError) {
  const int rejected = kanegen_test::fuzz(kanegen_test::bytes_of(kTrc), 400, 3000, [](const auto& bytes) {
    parse(kanegen_test::string_of(bytes));
  });
  EXPECT_GT(rejected, 100);  // the header and most cuts are rejected, not silently read
}
