// The recording's on-disk form: written and read back bit for bit (numbers that need all 17
// significant digits, signed zero, subnormals, NaN, infinities), channels on several grids,
// provenance and events kept; bad files refused with file:line:col; no partial files left.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "kanegen/data/recording_io.h"
#include "test_support.h"

using namespace kanegen::data;

namespace {

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::path(KANEGEN_DATA_TEST_TMP) / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

bool same_bits(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
}

RecordingChannel uniform(const std::string& name, const std::string& unit, double rate, std::vector<double> v) {
  RecordingChannel c{name, unit, rate, {}, std::move(v), {}};
  for (std::size_t i = 0; i < c.v.size(); ++i) c.t.push_back(0.125 + static_cast<double>(i) / rate);
  return c;
}

// a recording whose numbers need 17 digits: random doubles over many magnitudes plus edge cases
Recording awkward_recording() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::vector<double> a, b;
  for (int i = 0; i < 200; ++i) a.push_back(std::ldexp(mantissa(rng), exponent(rng))), b.push_back(mantissa(rng) / 3);
  a[0] = 0.1 + 0.2, a[1] = -0.0, a[2] = std::numeric_limits<double>::denorm_min(), a[3] = std::numeric_limits<double>::max();
  a[4] = std::numeric_limits<double>::quiet_NaN(), a[5] = std::numeric_limits<double>::infinity(), a[6] = -a[5];
  a[7] = std::nextafter(1.0, 2.0), a[8] = 1e22, a[9] = 5e-324;
  Recording r;
  r.name = "trial \"one\"";
  r.subject = {"subject 4", 62.600000000000001, 1.7500000000000002};
  r.events = {{"touchdown", 1.4199999999999999}, {"take off", 2.17}, {"landing", 2.57}};
  r.put(uniform("C7.x", "m", 100, a));
  r.put(uniform("C7.y", "m", 100, b));
  r.channels.back().provenance = {"DJ1.trc", "column 4 (C7 Y)", {"gap fill: cubic, \\ <= 3", "low-pass: 12 Hz, \"phases\"\tsplit"}};
  r.put(uniform("FP1.Fz, total", "N", 1000, std::vector<double>(b.begin(), b.end())));
  RecordingChannel odd{"odd", "", 0, {0.0, 0.1, 0.25, 0.2500000000000001}, {1, 2, 3, 4}, {"", "", {}}};
  r.put(odd);
  r.put(uniform("late", "rad", 100, {1, 2, 3}));
  r.channels.back().t = {5, 5.01, 5.02};  // a second 100 Hz grid
  return r;
}

}  // namespace

TEST(RecordingIo, WriteThenReadIsBitExact) {
  const Recording r = awkward_recording();
  const auto dir = temp_dir("rec_exact");
  write_recording(r, dir);
  const Recording back = read_recording(dir);
  EXPECT_EQ(back.name, r.name);
  EXPECT_EQ(back.subject.id, r.subject.id);
  EXPECT_TRUE(same_bits(*back.subject.mass_kg, *r.subject.mass_kg));
  EXPECT_TRUE(same_bits(*back.subject.height_m, *r.subject.height_m));
  ASSERT_EQ(back.events.size(), r.events.size());
  for (const auto& [k, v] : r.events) EXPECT_TRUE(same_bits(back.event(k), v)) << k;
  ASSERT_EQ(back.channels.size(), r.channels.size());
  for (std::size_t k = 0; k < r.channels.size(); ++k) {
    const auto &a = r.channels[k], &b = back.channels[k];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.unit, a.unit);
    EXPECT_TRUE(same_bits(b.rate_hz, a.rate_hz)) << a.name;
    expect_same_bits(a.t, b.t, a.name + " t");
    expect_same_bits(a.v, b.v, a.name + " v");
    EXPECT_EQ(b.provenance.file, a.provenance.file);
    EXPECT_EQ(b.provenance.column, a.provenance.column);
    EXPECT_EQ(b.provenance.steps, a.provenance.steps);
  }
  // one CSV per grid: 100 Hz (twice), 1000 Hz, irregular; no temporary files left behind
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"recording.toml", "samples_1000hz.csv", "samples_100hz.csv", "samples_100hz_2.csv",
                                             "samples_irregular.csv"}));
  // a second write over the first reads back the same
  write_recording(back, dir);
  EXPECT_EQ(read_recording(dir).channel("C7.y").v, r.channel("C7.y").v);
}

TEST(RecordingIo, RefusesInconsistentChannels) {
  Recording r;
  r.name = "bad";
  r.put(uniform("a", "m", 100, {1, 2, 3}));
  r.channels.back().v.pop_back();
  EXPECT_NE(kanegen_test::error_of([&] { write_recording(r, temp_dir("rec_bad")); }).find("channel 'a' has 3 times and 2 values"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(KANEGEN_DATA_TEST_TMP) / "rec_bad" / "recording.toml"));
}

namespace {

// a valid recording in dir, then recording.toml replaced by `toml` (and the CSV by `csv` if given)
std::string broken(const std::string& name, const std::string& toml, const std::string& csv = "") {
  const auto dir = temp_dir(name);
  Recording r;
  r.name = "x";
  r.put(uniform("a", "m", 100, {1, 2, 3}));
  write_recording(r, dir);
  std::ofstream(dir + "/recording.toml", std::ios::binary) << toml;
  if (!csv.empty()) std::ofstream(dir + "/samples_100hz.csv", std::ios::binary) << csv;
  return kanegen_test::error_of([&] { read_recording(dir); });
}

const char* kGood = "format = \"kanegen.recording/1\"\nname = \"x\"\n\n[[channel]]\nname = \"a\"\nunit = \"m\"\nrate_hz = 100.0\nfile = \"samples_100hz.csv\"\n";

}  // namespace

TEST(RecordingIo, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(broken("e0", kGood), "(no error)");
  EXPECT_NE(broken("e1", "format = \"kanegen.recording/1\"\nname = = 3\n").find("recording.toml:2:8:"), std::string::npos);
  EXPECT_NE(broken("e2", std::string(kGood) + "colour = \"red\"\n").find("recording.toml:9:10: unknown key 'colour'"), std::string::npos)
      << broken("e2", std::string(kGood) + "colour = \"red\"\n");
  EXPECT_NE(broken("e3", "format = \"kanegen.recording/1\"\n[[channel]]\nname = \"a\"\nfile = \"samples_100hz.csv\"\n")
                .find("recording.toml:2:1: missing key 'rate_hz'"),
            std::string::npos);
  EXPECT_NE(broken("e4", std::string(kGood) + "[[channel]]\nname = \"zz\"\nrate_hz = 100\nfile = \"samples_100hz.csv\"\n")
                .find("recording.toml:9:1: channel 'zz' is not a column of"),
            std::string::npos);
  EXPECT_NE(broken("e5", kGood, "time,a\n0.125,1\n0.135,x2\n").find("samples_100hz.csv:3:7: 'x2' is not a number"), std::string::npos);
  EXPECT_NE(broken("e6", kGood, "time,a\n0.125,1\n0.115,2\n").find("samples_100hz.csv:3:1: time does not increase"), std::string::npos);
  EXPECT_NE(broken("e7", kGood, "time,a\n0.125,1,3\n").find("samples_100hz.csv:2:1: row has 3 fields"), std::string::npos);
  EXPECT_NE(broken("e8", "format = \"kanegen.recording/9\"\n").find("recording.toml:1:10: format"), std::string::npos)
      << broken("e8", "format = \"kanegen.recording/9\"\n");
  EXPECT_NE(kanegen_test::error_of([] { read_recording(temp_dir("missing")); }).find("recording.toml"), std::string::npos);
}
