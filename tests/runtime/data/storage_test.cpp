// .mot/.sto storage files: both header versions, tab or blank separation, units, errors with
// file:line (a header whose nRows disagrees with the data above all), fuzzing
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "kanegen/data/storage.h"
#include "test_support.h"

using namespace kanegen::data;
using kanegen_test::error_of;

namespace {

// version 1, as OpenSim writes inverse kinematics: angles in degrees, pelvis translations in m
const std::string kIk =
    "Coordinates\n"
    "version=1\n"
    "nRows=3\n"
    "nColumns=4\n"
    "inDegrees=yes\n"
    "\n"
    "Units are S.I. units (second, meters, Newtons, ...)\n"
    "endheader\n"
    "time\tpelvis_tilt\tpelvis_ty\tknee_angle_r\n"
    "0\t-5.5\t0.95\t10\n"
    "0.01\t-5.25\t0.96\t12.5\n"
    "0.02\t-5\t0.97\tnan\n";

// the force file form: no name line, version 3, nColumns first
const std::string kGrf =
    "nColumns=5\nnRows=2\nDataType=double\nversion=3\nendheader\n"
    "time\tground_force_vx\tground_force_py\tground_torque_y\tother\n"
    "1.0\t-100.5\t0.25\t1.5\t7\n"
    "1.5\t-90\t0.5\t2\t8\n";

ChannelTable parse(const std::string& text, const std::string& name = "ik.mot") {
  std::istringstream in(text);
  return parse_storage(in, name);
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST(Storage, Version1ExactValuesAndUnits) {
  const ChannelTable t = parse(kIk);
  ASSERT_EQ(t.channels.size(), 3u);
  const Channel& tilt = t.channel("pelvis_tilt");
  EXPECT_EQ(tilt.t, (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(tilt.v, (std::vector<double>{-5.5, -5.25, -5.0}));
  EXPECT_EQ(tilt.unit, "deg");
  EXPECT_NEAR(tilt.rate_hz, 100.0, 1e-9);
  EXPECT_EQ(tilt.source, "ik.mot: column 2 (pelvis_tilt)");
  EXPECT_EQ(t.channel("pelvis_ty").unit, "m");
  EXPECT_TRUE(std::isnan(t.channel("knee_angle_r").v[2]));
  EXPECT_EQ(*t.meta("name"), "Coordinates");
  EXPECT_EQ(*t.meta("inDegrees"), "yes");
  EXPECT_EQ(parse(replace(kIk, "inDegrees=yes", "inDegrees=no")).channel("knee_angle_r").unit, "rad");
}

TEST(Storage, ForceFileUnitsAndNoNameLine) {
  const ChannelTable t = parse(kGrf, "grf.mot");
  EXPECT_EQ(t.channel("ground_force_vx").unit, "N");
  EXPECT_EQ(t.channel("ground_force_py").unit, "m");
  EXPECT_EQ(t.channel("ground_torque_y").unit, "N m");
  EXPECT_EQ(t.channel("other").unit, "");
  EXPECT_EQ(t.channel("ground_force_vx").v, (std::vector<double>{-100.5, -90.0}));
  EXPECT_EQ(t.meta("name"), nullptr);
  EXPECT_EQ(*t.meta("version"), "3");
}

TEST(Storage, Version0HeaderAndBlankSeparatedColumns) {
  const ChannelTable t = parse(
      "walk.sto\ndatacolumns 3\ndatarows 2\nrange 0 0.1\nendheader\n"
      "time   hip_flexion_r  hip_flexion_l\n"
      "0.0    0.1   -0.1\n"
      "0.1 \t 0.2   -0.2\n",
      "walk.sto");
  EXPECT_EQ(t.channel("hip_flexion_l").v, (std::vector<double>{-0.1, -0.2}));
  EXPECT_EQ(*t.meta("datarows"), "2");
  EXPECT_EQ(*t.meta("name"), "walk.sto");
}

TEST(Storage, HeaderThatLiesAboutRowsIsRefused) {
  EXPECT_EQ(error_of([] { parse(replace(kIk, "nRows=3", "nRows=4")); }),
            "ik.mot:3: header says nRows=4 but the file has 3 data rows (lines after the labels)");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "nRows=3", "nRows=2")); }),
            "ik.mot:3: header says nRows=2 but the file has 3 data rows (lines after the labels)");
  EXPECT_EQ(error_of([] { parse(replace(kGrf, "nRows=2", "nRows=20"), "grf.mot"); }),
            "grf.mot:2: header says nRows=20 but the file has 2 data rows (lines after the labels)");
}

TEST(Storage, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of([] { parse(replace(kIk, "nColumns=4", "nColumns=5")); }),
            "ik.mot:9: header says nColumns=5 (line 4) but this line has 4 column labels");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "endheader", "end")); }),
            "ik.mot:12: no 'endheader' line: not an OpenSim storage (.mot/.sto) file");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "time\t", "t\t")); }),
            "ik.mot:9: first column label is 't', expected 'time'");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "\t12.5", "")); }),
            "ik.mot:11: row has 3 values, expected 4 (one per column label)");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "12.5", "12,5")); }),
            "ik.mot:11: value 4 ('12,5') is not a number");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "12.5", "inf")); }), "ik.mot:11: value 4 ('inf') is not a number");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "0.02\t", "0.01\t")); }), "ik.mot:12: time 0.01 does not increase");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "nRows=3", "nRows=three")); }),
            "ik.mot:3: nRows 'three' is not a whole number");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "inDegrees=yes", "inDegrees=maybe")); }),
            "ik.mot:5: inDegrees is 'maybe', expected yes or no");
  EXPECT_EQ(error_of([] { parse(replace(kIk, "knee_angle_r", "pelvis_tilt")); }),
            "ik.mot:9: column label 'pelvis_tilt' repeats");
  EXPECT_EQ(error_of([] { read_storage("/nonexistent/x.mot"); }), "/nonexistent/x.mot: cannot open the file");
}

TEST(Storage, FuzzedCopiesSucceedOrThrowDataError) {
  for (const std::string& text : {kIk, kGrf}) {
    const int rejected = kanegen_test::fuzz(kanegen_test::bytes_of(text), 300, 3000, [](const auto& bytes) {
      parse(kanegen_test::string_of(bytes));
    });
    EXPECT_GT(rejected, 100);
  }
}

namespace {

RecordingChannel channel(const std::string& name, const std::string& unit, double rate, std::vector<double> v) {
  RecordingChannel c{name, unit, rate, {}, std::move(v), {}};
  for (std::size_t i = 0; i < c.v.size(); ++i) c.t.push_back(2.0 + static_cast<double>(i) / rate);
  return c;
}

}  // namespace

// written as OpenSim writes inverse kinematics and read back by the reader: angles in degrees,
// every other value bit for bit, the header counts the reader checks
TEST(StorageWrite, MotionFileReadsBackExactly) {
  const RecordingChannel knee = channel("knee", "rad", 250, {0.1, -0.2, 1.0 / 3.0, std::nan("")});
  const RecordingChannel hip = channel("hip", "rad", 250, {1e-300, 2.5, -7.0, 0.0});
  const ChannelTable ik = parse(format_storage({&knee, &hip}, true, "trial_ik_250hz"), "trial_ik_250hz.mot");
  ASSERT_EQ(ik.channels.size(), 2u);
  EXPECT_EQ(*ik.meta("inDegrees"), "yes");
  EXPECT_EQ(ik.channel("knee").unit, "deg");
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(ik.channel("knee").t[i], knee.t[i]);
    EXPECT_NEAR(ik.channel("knee").v[i], knee.v[i] * 180 / M_PI, 1e-13);
  }
  EXPECT_TRUE(std::isnan(ik.channel("knee").v[3]));
  EXPECT_NEAR(ik.channel("hip").v[0], 1e-300 * 180 / M_PI, 1e-310);

  const RecordingChannel force = channel("ground_force_vy", "N", 1000, {0.1, 1234.5678901234567, -3.0});
  const ChannelTable grf = parse(format_storage({&force}, false, "trial_1000hz"), "trial_1000hz.mot");
  EXPECT_EQ(grf.meta("inDegrees"), nullptr);
  EXPECT_EQ(grf.channel("ground_force_vy").v, force.v);
  EXPECT_EQ(grf.channel("ground_force_vy").t, force.t);
}

TEST(StorageWrite, ChannelsOffTheFirstsGridAreRefused) {
  const RecordingChannel a = channel("a", "N", 1000, {1, 2, 3});
  const RecordingChannel b = channel("b", "N", 500, {1, 2, 3});
  EXPECT_NE(error_of([&] { format_storage({&a, &b}, false, "x"); }).find("channel 'b' is not on the time grid of 'a'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { format_storage({}, false, "x"); }).find("at least one channel"), std::string::npos);
}

// one file per grid and kind: the angles apart from the forces of the same rate, two grids of one
// rate numbered
TEST(StorageWrite, OpenSimMotionsOneFilePerGridAndKind) {
  Recording r;
  r.name = "trial_0";
  r.channels = {channel("grf_vertical", "N", 1000, {1, 2}), channel("knee", "rad", 250, {0.5, 0.25}),
                channel("grf_horizontal", "N", 1000, {3, 4}), channel("marker", "m", 250, {0.1, 0.2})};
  RecordingChannel shifted = channel("late", "N", 1000, {5, 6});
  for (double& t : shifted.t) t += 0.5;
  r.channels.push_back(shifted);
  const std::string dir = ::testing::TempDir() + "/kanegen_storage_write";
  std::filesystem::remove_all(dir);
  const auto paths = write_opensim_motions(r, dir);
  ASSERT_EQ(paths.size(), 4u);
  EXPECT_EQ(std::filesystem::path(paths[0]).filename(), "trial_0_1000hz.mot");
  EXPECT_EQ(std::filesystem::path(paths[1]).filename(), "trial_0_ik_250hz.mot");
  EXPECT_EQ(std::filesystem::path(paths[2]).filename(), "trial_0_250hz.mot");
  EXPECT_EQ(std::filesystem::path(paths[3]).filename(), "trial_0_1000hz_2.mot");
  const ChannelTable forces = read_storage(paths[0]);
  ASSERT_EQ(forces.channels.size(), 2u);
  EXPECT_EQ(forces.channels[1].name, "grf_horizontal");
  EXPECT_EQ(read_storage(paths[1]).channel("knee").v[1], 0.25 * 180 / M_PI);
  EXPECT_EQ(read_storage(paths[3]).channel("late").t[0], 2.5);
}
