// C3D files the test writes (c3d_writer.h): integer and float storage, residual words, analog
// scaling with several samples per frame, force platforms of TYPE 2, 3 and 4 against loads
// worked out by hand, refused processor types, byte-offset errors and fuzzing
#include <gtest/gtest.h>

#include <cmath>

#include "c3d_writer.h"
#include "kanegen/data/c3d.h"
#include "test_support.h"

using namespace kanegen::data;
using kanegen_test::C3dWriter;
using kanegen_test::error_of;
using kanegen_test::TestParameter;

namespace {

// two points over three frames from raw frame 11 at 100 Hz, integer storage with POINT:SCALE
// 0.1; two analog channels sampled twice per frame
C3dWriter integer_file() {
  C3dWriter w;
  w.first_frame = 11;
  w.samples_per_frame = 2;
  w.point_labels = {"HEEL", "TOE"};
  w.analog_labels = {"EMG1", "FZ"};
  w.analog_units = {"V", "N"};
  w.analog_scale = {0.5, 2.0};
  w.analog_offset = {10, -3};
  w.gen_scale = 0.25;
  // fourth word 0x0305: camera mask 3, residual 5 (x scale); -1 marks an invalid point
  w.points = {{{{100, 200, 300, 0x0305}}, {{-10, -20, -30, 2}}},
              {{{110, 210, 310, 0x0305}}, {{0, 0, 0, -1}}},
              {{{120, 220, 320, 7}}, {{-12, -22, -32, 0}}}};
  w.analog = {{14, 1, 18, 5}, {10, -3, 2, 0}, {-6, 7, 30, 100}};
  return w;
}

// lab frame of the test platforms: corner 1 (+x +y of the platform) at (0, 900, 0), corner 2
// at (600, 900, 0), ... so platform x = -lab X, y = +lab Y, z = -lab Z (down into the floor)
std::vector<double> corners_at(double x0) {
  return {x0 + 0, 900, 0, x0 + 600, 900, 0, x0 + 600, 0, 0, x0 + 0, 0, 0};
}
std::array<double, 3> plate_to_lab(const std::array<double, 3>& v) { return {-v[0], v[1], -v[2]}; }

std::array<double, 3> cross3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// a load in platform axes: force F applied at P' (from the centre of the working surface, on
// the surface) with free moment Tz; r0 = ORIGIN (platform origin -> surface centre). F is the
// reaction on the subject, as platforms report it: up, so -z in platform axes.
struct Load {
  std::array<double, 3> force{30, -50, -700};
  std::array<double, 3> cop{100, -200, 0};
  double tz = 5;
  // the six TYPE-2 channels: force and moment about the platform origin, M = (r0 + P') x F + Tz
  std::array<double, 6> channels(const std::array<double, 3>& r0) const {
    const std::array<double, 3> p{r0[0] + cop[0], r0[1] + cop[1], r0[2] + cop[2]};
    const auto m = cross3(p, force);
    return {force[0], force[1], force[2], m[0], m[1], m[2] + tz};
  }
};

// four platforms side by side: TYPE 2; TYPE 2 with the old (positive z) ORIGIN sign; TYPE 4
// with an off-diagonal calibration term; TYPE 3 (Kistler). Float storage, frame 2 unloaded.
const std::array<double, 3> kOrigin{2, -3, -40};
const std::array<double, 8> kKistler{11, 13, -17, 19, -150, -210, -190, -230};  // fx12 fx34 fy14 fy23 fz1..fz4
const double kA = 210, kB = 350, kAz0 = -45;                                // Kistler a, b, az0

C3dWriter platform_file() {
  C3dWriter w;
  w.float_storage = true;
  w.scale = 0.05;
  w.rate_hz = 200;
  w.point_labels = {"M1"};
  w.points = {{{{1, 2, 3, 4}}}, {{{5, 6, 7, 0}}}};
  for (int c = 0; c < 26; ++c) {
    w.analog_labels.push_back("A" + std::to_string(c + 1));
    w.analog_units.push_back(c % 6 < 3 ? "N" : "Nmm");
    w.analog_scale.push_back(1.0);
    w.analog_offset.push_back(0.0);
  }
  const Load load;
  const auto v = load.channels(kOrigin);
  std::vector<double> frame;
  for (int p = 0; p < 2; ++p) frame.insert(frame.end(), v.begin(), v.end());
  // TYPE 4: C has C(1,1) ... C(6,6) = 2 and C(1,2) = 0.5; stored channels V = C^-1 W
  const double w1 = v[0], w2 = v[1];
  frame.push_back((w1 - 0.5 * w2 / 2) / 2);
  for (int k = 1; k < 6; ++k) frame.push_back(v[k] / 2);
  frame.insert(frame.end(), kKistler.begin(), kKistler.end());
  w.analog = {frame, std::vector<double>(26, 0.0)};

  std::vector<double> corners;
  for (int p = 0; p < 4; ++p) {
    const auto c = corners_at(1000.0 * p);
    corners.insert(corners.end(), c.begin(), c.end());
  }
  std::vector<double> cal;
  for (int p = 0; p < 4; ++p)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) cal.push_back(p == 2 ? (i == j ? 2.0 : (i == 0 && j == 1 ? 0.5 : 0.0)) : (i == j));
  std::vector<double> channels;
  for (int p = 0; p < 4; ++p)
    for (int k = 0; k < 8; ++k) channels.push_back(p < 3 ? (k < 6 ? 6 * p + k + 1 : 0) : 19 + k);
  w.extra = {
      {"FORCE_PLATFORM", "USED", 2, {}, {4}, {}},
      {"FORCE_PLATFORM", "TYPE", 2, {4}, {2, 2, 4, 3}, {}},
      {"FORCE_PLATFORM", "CORNERS", 4, {3, 4, 4}, corners, {}},
      {"FORCE_PLATFORM", "ORIGIN", 4, {3, 4}, {kOrigin[0], kOrigin[1], kOrigin[2], -kOrigin[0], -kOrigin[1], -kOrigin[2],
                                               kOrigin[0], kOrigin[1], kOrigin[2], kA, kB, kAz0}, {}},
      {"FORCE_PLATFORM", "CHANNEL", 2, {8, 4}, channels, {}},
      {"FORCE_PLATFORM", "CAL_MATRIX", 4, {6, 6, 4}, cal, {}},
  };
  return w;
}

C3dFile parse(const std::vector<std::uint8_t>& bytes, const C3dOptions& options = {}) {
  return parse_c3d(bytes, "t.c3d", options);
}

// value of channel `name` at sample k
double at(const C3dFile& f, const std::string& name, std::size_t k) { return f.table.channel(name).v.at(k); }

// the twelve lab-frame channels of platform `fp` at sample 0; the file stores floats, so values
// agree to float precision
void expect_platform(const C3dFile& f, const std::string& fp, const std::array<double, 3>& force,
                     const std::array<double, 3>& moment, const std::array<double, 3>& cop, const std::array<double, 3>& free) {
  const auto near = [&](const std::string& channel, double expected) {
    EXPECT_NEAR(at(f, fp + "." + channel, 0), expected, 2e-6 * (1 + std::fabs(expected))) << fp << "." << channel;
  };
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const std::string a = axis[k];
    near("F" + a, force[k]);
    near("M" + a, moment[k]);
    near("CoP" + a, cop[k]);
    near("T" + a, free[k]);
  }
}

}  // namespace

TEST(C3d, IntegerPointsResidualsAndAnalogScaling) {
  const C3dFile f = parse(integer_file().bytes());
  EXPECT_FALSE(f.float_storage);
  EXPECT_EQ(f.frames, 3u);
  EXPECT_EQ(f.point_rate_hz, 100.0);
  EXPECT_EQ(f.analog_rate_hz, 200.0);
  EXPECT_NEAR(f.first_time_s, 0.10, 1e-12);
  EXPECT_EQ(f.point_labels, (std::vector<std::string>{"HEEL", "TOE"}));
  const Channel& hx = f.table.channel("HEEL.x");
  EXPECT_EQ(hx.unit, "mm");
  ASSERT_EQ(hx.v.size(), 3u);
  EXPECT_NEAR(hx.v[0], 10.0, 1e-6);  // 100 x 0.1
  EXPECT_NEAR(hx.t[2], 0.12, 1e-12);
  EXPECT_NEAR(at(f, "HEEL.z", 2), 32.0, 1e-6);
  EXPECT_NEAR(at(f, "HEEL.residual", 0), 0.5, 1e-6);  // low byte 5 x 0.1
  EXPECT_NEAR(at(f, "HEEL.residual", 2), 0.7, 1e-6);
  EXPECT_NEAR(at(f, "TOE.y", 0), -2.0, 1e-6);
  for (const char* c : {"TOE.x", "TOE.y", "TOE.z", "TOE.residual"}) EXPECT_TRUE(std::isnan(at(f, c, 1))) << c;
  EXPECT_EQ(at(f, "TOE.residual", 2), 0.0);  // 0: interpolated or filtered, still valid

  // analog: (stored - OFFSET) x SCALE x GEN_SCALE, samples interleaved per frame
  const Channel& emg = f.table.channel("EMG1");
  EXPECT_EQ(emg.unit, "V");
  ASSERT_EQ(emg.v.size(), 6u);
  const double emg_stored[6] = {14, 18, 10, 2, -6, 30}, fz_stored[6] = {1, 5, -3, 0, 7, 100};
  for (int m = 0; m < 6; ++m) {
    EXPECT_DOUBLE_EQ(emg.v[m], (emg_stored[m] - 10) * 0.5 * 0.25) << m;
    EXPECT_DOUBLE_EQ(at(f, "FZ", m), (fz_stored[m] + 3) * 2.0 * 0.25) << m;
    EXPECT_NEAR(emg.t[m], 0.10 + m * 0.005, 1e-12);
  }
  EXPECT_EQ(emg.rate_hz, 200.0);
}

TEST(C3d, FloatStorageGivesTheSameValues) {
  C3dWriter w = integer_file();
  w.float_storage = true;
  for (auto& frame : w.points)
    for (auto& p : frame)
      for (int k = 0; k < 3; ++k) p[k] *= w.scale;  // float files store scaled coordinates
  const C3dFile fi = parse(integer_file().bytes()), ff = parse(w.bytes());
  EXPECT_TRUE(ff.float_storage);
  ASSERT_EQ(ff.table.channels.size(), fi.table.channels.size());
  for (std::size_t c = 0; c < fi.table.channels.size(); ++c)
    for (std::size_t k = 0; k < fi.table.channels[c].v.size(); ++k) {
      const double a = fi.table.channels[c].v[k], b = ff.table.channels[c].v[k];
      if (std::isnan(a)) EXPECT_TRUE(std::isnan(b)) << fi.table.channels[c].name;
      else EXPECT_NEAR(a, b, 1e-5) << fi.table.channels[c].name << " " << k;
    }
}

TEST(C3d, UnsignedAnalogFormat) {
  C3dWriter w = integer_file();
  w.analog_offset = {2048, -25536};  // the second stored as int16, meaning 40000 unsigned
  w.analog = {{40000, 40010, 2048, 40000}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  w.extra = {{"ANALOG", "FORMAT", -1, {8}, {}, {"UNSIGNED"}}};
  const C3dFile f = parse(w.bytes());
  EXPECT_DOUBLE_EQ(at(f, "EMG1", 0), (40000.0 - 2048) * 0.5 * 0.25);
  EXPECT_DOUBLE_EQ(at(f, "FZ", 0), (40010.0 - 40000) * 2.0 * 0.25);
  EXPECT_DOUBLE_EQ(at(f, "FZ", 1), 0.0);
}

TEST(C3d, ParametersAreKeptWithTheirGroups) {
  const C3dFile f = parse(platform_file().bytes());
  const C3dParameter* corners = f.parameter("FORCE_PLATFORM", "CORNERS");
  ASSERT_NE(corners, nullptr);
  EXPECT_EQ(corners->type, 4);
  EXPECT_EQ(corners->dims, (std::vector<int>{3, 4, 4}));
  EXPECT_EQ(corners->numbers.size(), 48u);
  ASSERT_NE(f.parameter("ANALOG", "LABELS"), nullptr);
  EXPECT_EQ(f.parameter("ANALOG", "LABELS")->strings.at(25), "A26");
  EXPECT_EQ(f.parameter("POINT", "NOPE"), nullptr);
}

TEST(C3d, ForcePlatformsType2And4InTheLabFrame) {
  const C3dFile f = parse(platform_file().bytes());
  ASSERT_EQ(f.platforms.size(), 4u);
  EXPECT_EQ(f.platforms[0].force_unit, "N");
  EXPECT_EQ(f.platforms[0].moment_unit, "Nmm");
  EXPECT_EQ(f.table.channel("FP1.CoPx").unit, "mm");
  EXPECT_EQ(f.table.channel("FP1.Fz").rate_hz, 200.0);

  // worked by hand: platform axes x = -X, y = +Y, z = -Z; surface centre of plate p at
  // (300 + 1000 p, 450, 0); moment about the centre = P' x F + Tz in platform axes
  const Load load;
  const auto F = plate_to_lab(load.force);
  const auto ms = cross3(load.cop, load.force);
  const auto M = plate_to_lab({ms[0], ms[1], ms[2] + load.tz});
  const auto T = plate_to_lab({0, 0, load.tz});
  EXPECT_EQ(F[2], 700.0);  // the reaction on the subject points up
  for (int p = 0; p < 3; ++p) {
    const std::array<double, 3> cop{300 + 1000.0 * p - load.cop[0], 450 + load.cop[1], 0};
    expect_platform(f, "FP" + std::to_string(p + 1), F, M, cop, T);
  }
  // frame 2 is unloaded: force zero, CoP and free moment undefined
  EXPECT_EQ(at(f, "FP1.Fz", 1), 0.0);
  EXPECT_TRUE(std::isnan(at(f, "FP1.CoPx", 1)));
  EXPECT_TRUE(std::isnan(at(f, "FP1.Tz", 1)));
}

TEST(C3d, ForcePlatformType3KistlerEquations) {
  const C3dFile f = parse(platform_file().bytes());
  // Kistler's equations, written out: forces, moments about the sensor plane, then moved to
  // the top surface (az0) for the centre of pressure
  const auto& v = kKistler;
  const double fx = v[0] + v[1], fy = v[2] + v[3], fz = v[4] + v[5] + v[6] + v[7];
  const double mx = kB * (v[4] + v[5] - v[6] - v[7]);
  const double my = kA * (-v[4] + v[5] + v[6] - v[7]);
  const double mz = kB * (-v[0] + v[1]) + kA * (v[2] - v[3]);
  const double mx1 = mx + fy * kAz0, my1 = my - fx * kAz0;
  const double ax = -my1 / fz, ay = mx1 / fz;
  const double tz = mz - fy * ax + fx * ay;
  const std::array<double, 3> cop{3300 - ax, 450 + ay, 0};
  expect_platform(f, "FP4", plate_to_lab({fx, fy, fz}), plate_to_lab({mx1, my1, mz}), cop, plate_to_lab({0, 0, tz}));
}

TEST(C3d, PlatformsCanBeLeftOut) {
  C3dOptions options;
  options.force_platforms = false;
  const C3dFile f = parse(platform_file().bytes(), options);
  EXPECT_TRUE(f.platforms.empty());
  EXPECT_FALSE(f.table.has("FP1.Fz"));
  EXPECT_TRUE(f.table.has("A26"));
}

TEST(C3d, ProcessorTypesOtherThanIntelAreRefused) {
  C3dWriter w = integer_file();
  w.processor = 85;
  EXPECT_EQ(error_of([&] { parse(w.bytes()); }),
            "t.c3d: byte 515: processor type 85 (DEC floating point) is not supported; only Intel (84) files are read");
  w.processor = 86;
  EXPECT_EQ(error_of([&] { parse(w.bytes()); }),
            "t.c3d: byte 515: processor type 86 (SGI/MIPS, big-endian) is not supported; only Intel (84) files are read");
}

TEST(C3d, ErrorsGiveTheByteOffset) {
  auto bytes = integer_file().bytes();
  EXPECT_EQ(error_of([&] { parse({bytes.begin(), bytes.begin() + 100}); }),
            "t.c3d: byte 0: file has 100 bytes, less than the 512-byte C3D header");
  auto bad_key = bytes;
  bad_key[1] = 0x51;
  EXPECT_EQ(error_of([&] { parse(bad_key); }), "t.c3d: byte 1: second byte is 81, not 80 (0x50): not a C3D file");

  // the data section starts at block bytes[16] (1-based); cut the file inside it
  const std::size_t data = (bytes[16] - 1) * 512u;
  EXPECT_EQ(error_of([&] { parse({bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(data + 20)}); }),
            "t.c3d: byte " + std::to_string(data) +
                ": 3 frames of 24 bytes do not fit: the file has 20 bytes from the data section start (truncated file?)");

  C3dWriter w = integer_file();
  w.extra = {{"ANALOG", "USED", 2, {}, {3}, {}}};
  EXPECT_EQ(error_of([&] { parse(w.bytes()); }),
            "t.c3d: byte 4: header word 3 gives 4 analog values per frame, but ANALOG:USED x word 10 = 3 x 2");
  w.extra = {{"POINT", "USED", 2, {}, {3}, {}}};
  EXPECT_EQ(error_of([&] { parse(w.bytes()); }), "t.c3d: byte 2: header word 2 gives 2 points per frame, POINT:USED 3");
  EXPECT_EQ(error_of([] { read_c3d("/nonexistent/x.c3d"); }), "/nonexistent/x.c3d: cannot open the file");
}

TEST(C3d, BadForcePlatformParametersAreReported) {
  C3dWriter w = platform_file();
  w.extra[1].numbers = {1, 2, 4, 3};  // TYPE 1
  const std::string type_error = error_of([&] { parse(w.bytes()); });
  EXPECT_NE(type_error.find(": FP1: FORCE_PLATFORM:TYPE 1 is not supported (2, 3 and 4 are)"), std::string::npos) << type_error;
  EXPECT_EQ(type_error.rfind("t.c3d: byte ", 0), 0u) << type_error;

  w = platform_file();
  w.extra[4].numbers[0] = 27;  // CHANNEL beyond the 26 analog channels
  const std::string channel_error = error_of([&] { parse(w.bytes()); });
  EXPECT_NE(channel_error.find("FP1: FORCE_PLATFORM:CHANNEL names analog channel 27 but there are 26"), std::string::npos)
      << channel_error;

  w = platform_file();
  w.extra[2].numbers.resize(36);  // CORNERS short of the fourth platform
  w.extra[2].dims = {3, 4, 3};
  const std::string corners_error = error_of([&] { parse(w.bytes()); });
  EXPECT_NE(corners_error.find("FORCE_PLATFORM:CORNERS has 36 values, 48 are needed"), std::string::npos) << corners_error;
}

TEST(C3d, FuzzedCopiesSucceedOrThrowDataError) {
  for (const auto& bytes : {integer_file().bytes(), platform_file().bytes()}) {
    const int rejected = kanegen_test::fuzz(bytes, 400, 3000, [](const auto& b) { parse(b); });
    EXPECT_GT(rejected, 100);
  }
}
