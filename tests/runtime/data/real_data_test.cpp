// the readers on the real recordings of ../shared/data/real (see its README.md): counts checked
// against a second, naive count of the file's lines, bytes decoded a second way, and physics
// (body weight from the static trial, body mass from the sprint's vertical impulse). Skipped
// with a message when the recordings are absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <sstream>

#include "kanegen/data/c3d.h"
#include "kanegen/data/storage.h"
#include "kanegen/data/trc.h"
#include "test_support.h"

using namespace kanegen::data;

namespace {

const double kG = 9.81;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; }

// naive second count of a storage file: labels = tab fields of the line after endheader,
// rows = non-blank lines after that
std::pair<std::size_t, std::size_t> count_storage(const std::string& path) {
  const auto lines = lines_of(path);
  std::size_t i = 0;
  while (i < lines.size() && lines[i] != "endheader") ++i;
  const std::size_t labels = 1 + static_cast<std::size_t>(std::count(lines.at(i + 1).begin(), lines.at(i + 1).end(), '\t'));
  std::size_t rows = 0;
  for (std::size_t k = i + 2; k < lines.size(); ++k) rows += !blank(lines[k]);
  return {labels, rows};
}

std::vector<std::string> files_ending(const std::string& dir, const std::string& tail) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string p = e.path().string();
    if (p.size() >= tail.size() && p.compare(p.size() - tail.size(), tail.size(), tail) == 0) out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// little-endian reads straight from the bytes, for the second decoding of the C3D header
unsigned word_at(const std::vector<std::uint8_t>& b, std::size_t byte) { return b.at(byte) | (b.at(byte + 1) << 8u); }
float float_at(const std::vector<std::uint8_t>& b, std::size_t byte) {
  float f;
  std::memcpy(&f, &b.at(byte), 4);
  return f;
}

double mean(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  return std::accumulate(v.begin() + static_cast<std::ptrdiff_t>(begin), v.begin() + static_cast<std::ptrdiff_t>(end), 0.0) /
         static_cast<double>(end - begin);
}

}  // namespace

TEST(RealData, EveryMotFileMatchesASecondCount) {
  KANEGEN_NEED_REAL_DATA(dir);
  const auto files = files_ending(dir, ".mot");
  ASSERT_EQ(files.size(), 14u);
  for (const auto& path : files) {
    const ChannelTable t = read_storage(path);
    const auto [labels, rows] = count_storage(path);
    EXPECT_EQ(t.channels.size() + 1, labels) << path;
    for (const auto& c : t.channels) ASSERT_EQ(c.v.size(), rows) << path << " " << c.name;
    ASSERT_NE(t.meta("nRows"), nullptr) << path;
    EXPECT_EQ(std::stoul(*t.meta("nRows")), rows) << path;
    EXPECT_NEAR(t.channels[0].rate_hz, 100.0, 1e-6) << path;
  }
}

TEST(RealData, EveryTrcFileMatchesASecondCount) {
  KANEGEN_NEED_REAL_DATA(dir);
  const auto files = files_ending(dir, ".trc");
  ASSERT_EQ(files.size(), 7u);
  for (const auto& path : files) {
    const ChannelTable t = read_trc(path);
    const auto lines = lines_of(path);
    // second count: rows = non-blank lines after the five header lines; NaN gaps = "nan" tokens
    std::size_t rows = 0, nan_tokens = 0;
    for (std::size_t k = 5; k < lines.size(); ++k) {
      rows += !blank(lines[k]);
      for (std::size_t at = lines[k].find("nan"); at != std::string::npos; at = lines[k].find("nan", at + 1)) ++nan_tokens;
    }
    std::size_t nan_values = 0;
    for (const auto& c : t.channels) {
      ASSERT_EQ(c.v.size(), rows) << path;
      nan_values += static_cast<std::size_t>(std::count_if(c.v.begin(), c.v.end(), [](double x) { return std::isnan(x); }));
    }
    EXPECT_EQ(nan_values, nan_tokens) << path;
    EXPECT_EQ(t.channels.size(), 3 * std::stoul(*t.meta("NumMarkers"))) << path;
    EXPECT_EQ(t.channels[0].unit, "m");
    EXPECT_EQ(t.channels[0].rate_hz, 100.0);
  }
  // the README: subject 4 DJ1 has 51 markers over 269 frames, t = 0 to 2.68 s
  const ChannelTable dj1 = read_trc(dir + "/opencap_s4_DJ1_markers.trc");
  EXPECT_EQ(dj1.channels.size(), 153u);
  EXPECT_EQ(dj1.channel("C7.y").v.size(), 269u);
  EXPECT_NEAR(dj1.channel("C7.y").t.back(), 2.68, 1e-9);
}

TEST(RealData, StaticTrialVerticalForceIsBodyWeight) {
  KANEGEN_NEED_REAL_DATA(dir);
  // subject 4 stands still: the two plates' vertical forces carry 62.6 kg (README)
  const ChannelTable grf = read_storage(dir + "/opencap_s4_static1_grf.mot");
  const auto& right = grf.channel("ground_force_1_vy").v;
  const auto& left = grf.channel("ground_force_2_vy").v;
  std::vector<double> total(right.size());
  for (std::size_t i = 0; i < right.size(); ++i) total[i] = right[i] + left[i];
  const double mass = mean(total, 0, total.size()) / kG;
  double spread = 0.0;
  for (double x : total) spread = std::max(spread, std::fabs(x - mass * kG));
  std::printf("static trial: mean vertical GRF %.1f N = %.2f kg x g (scaled model 62.6 kg), largest deviation %.1f N\n",
              mass * kG, mass, spread);
  // found: 588.9 N, 60.0 kg, 4 % under the scaled model's 62.6 kg (the README's drop-jump
  // impulses give 59-63 kg); standing still within a few newtons
  EXPECT_NEAR(mass, 62.6, 0.05 * 62.6);
  EXPECT_LT(spread, 0.02 * mass * kG);
  EXPECT_EQ(grf.channel("ground_force_1_vy").unit, "N");
}

TEST(RealData, DropJumpTouchdownFromTheForceFile) {
  KANEGEN_NEED_REAL_DATA(dir);
  // the README's event table (threshold 20 N on both plates summed): s4 DJ1 lands at 1.42 s
  const ChannelTable grf = read_storage(dir + "/opencap_s4_DJ1_grf.mot");
  const auto& r = grf.channel("ground_force_1_vy");
  const auto& l = grf.channel("ground_force_2_vy");
  std::size_t i = 0;
  while (i < r.v.size() && r.v[i] + l.v[i] <= 20.0) ++i;
  ASSERT_LT(i, r.v.size());
  EXPECT_NEAR(r.t[i], 1.42, 0.011);
}

TEST(RealData, SprintC3dHeaderDecodedTwice) {
  KANEGEN_NEED_REAL_DATA(dir);
  const std::string path = dir + "/dorn2012_JA1Gait35_sprint.c3d";
  const auto bytes = file_bytes(path);
  const C3dFile f = read_c3d(path);

  // second decoding, straight from the bytes: words 2-5, 9-10 and the floats at bytes 12 and 20
  ASSERT_GE(bytes.size(), 1024u);
  EXPECT_EQ(bytes[1], 0x50);
  const std::size_t parameters = (bytes[0] - 1) * 512u;
  EXPECT_EQ(bytes.at(parameters + 3), 84);  // Intel
  EXPECT_EQ(f.processor, 84);
  EXPECT_EQ(word_at(bytes, 2), f.point_labels.size());
  EXPECT_EQ(word_at(bytes, 2), 53u);
  EXPECT_EQ(word_at(bytes, 8) - word_at(bytes, 6) + 1, f.frames);
  EXPECT_EQ(f.frames, 324u);
  EXPECT_EQ(word_at(bytes, 6), 833u);
  EXPECT_EQ(float_at(bytes, 20), f.point_rate_hz);
  EXPECT_EQ(f.point_rate_hz, 250.0);
  EXPECT_LT(float_at(bytes, 12), 0.0f);  // float storage
  EXPECT_TRUE(f.float_storage);
  EXPECT_EQ(word_at(bytes, 18), f.analog_samples_per_frame);
  EXPECT_EQ(word_at(bytes, 4), f.analog_channels * f.analog_samples_per_frame);
  EXPECT_EQ(f.analog_channels, 60u);
  EXPECT_EQ(f.analog_rate_hz, 1500.0);
  EXPECT_NEAR(f.first_time_s, 3.328, 1e-12);  // (833 - 1) / 250
  EXPECT_EQ(f.point_unit, "mm");

  // the file's length: data section from word 9's block, frames of 4 x 53 + 60 x 6 floats
  const std::size_t data = (word_at(bytes, 16) - 1) * 512u;
  EXPECT_GE(bytes.size(), data + 324u * (4 * 53 + 60 * 6) * 4);
  EXPECT_EQ(f.table.channel("C7.z").v.size(), 324u);
  EXPECT_EQ(f.table.channel("Fz1").v.size(), 324u * 6);
  EXPECT_EQ(f.platforms.size(), 8u);
}

TEST(RealData, SprintPlatesGiveBodyMassAndPeakForces) {
  KANEGEN_NEED_REAL_DATA(dir);
  const C3dFile f = read_c3d(dir + "/dorn2012_JA1Gait35_sprint.c3d");
  const std::size_t n = f.table.channel("FP1.Fz").v.size();
  const double dt = 1.0 / f.analog_rate_hz;

  // vertical ground reaction on the runner, all eight plates: the raw Fz channels are negative
  // under load in platform axes (z into the floor), so the lab-frame Fz is up and positive
  std::vector<double> grf(n, 0.0);
  double peak = 0.0;
  std::size_t peak_plate = 0;
  for (std::size_t p = 0; p < f.platforms.size(); ++p) {
    const auto& fz = f.table.channel("FP" + std::to_string(p + 1) + ".Fz").v;
    const auto& raw = f.table.channel("Fz" + std::to_string(p + 1)).v;
    for (std::size_t m = 0; m < n; ++m) {
      ASSERT_NEAR(fz[m], -raw[m], 1e-9);  // horizontal plates: lab Z = -platform z
      grf[m] += fz[m];
      if (fz[m] > peak) peak = fz[m], peak_plate = p;
    }
  }
  // contacts: the total above 50 N for longer than 20 ms (the file also holds a 1 ms blip
  // after the second contact); one stride = first contact onset to third
  std::vector<std::size_t> onsets;
  for (std::size_t m = 0; m < n;) {
    if (grf[m] <= 50.0) {
      ++m;
      continue;
    }
    std::size_t end = m;
    while (end < n && grf[end] > 50.0) ++end;
    if ((end - m) * dt > 0.02) onsets.push_back(m);
    m = end;
  }
  ASSERT_GE(onsets.size(), 3u);
  const double stride_s = (onsets[2] - onsets[0]) * dt;
  // over a stride the CoM's vertical velocity returns to its value: mean GRF = m g
  const double mass = mean(grf, onsets[0], onsets[2]) / kG;
  std::printf("sprint: %zu contacts, onsets at %.4f %.4f %.4f s; stride %.3f s; mass from impulse %.1f kg\n",
              onsets.size(), f.table.channel("FP1.Fz").t[onsets[0]], f.table.channel("FP1.Fz").t[onsets[1]],
              f.table.channel("FP1.Fz").t[onsets[2]], stride_s, mass);
  std::printf("sprint: peak vertical GRF %.0f N on plate FP%zu\n", peak, peak_plate + 1);
  EXPECT_EQ(onsets.size(), 4u);  // README: four foot contacts (R, L, R, L)

  // the lab's own foot strikes (EVENT:TIMES, second row of each (2, n) pair) agree within 5 ms;
  // its fifth strike, at 4.600 s, lands past the plates (the summed force is zero there)
  const C3dParameter* labels = f.parameter("EVENT", "LABELS");
  const C3dParameter* times = f.parameter("EVENT", "TIMES");
  ASSERT_TRUE(labels && times);
  std::vector<double> strikes;
  for (std::size_t k = 0; k < labels->strings.size(); ++k)
    if (labels->strings[k] == "Foot Strike" && times->numbers[2 * k + 1] < 4.5) strikes.push_back(times->numbers[2 * k + 1]);
  std::sort(strikes.begin(), strikes.end());
  ASSERT_EQ(strikes.size(), onsets.size());
  for (std::size_t k = 0; k < strikes.size(); ++k)
    EXPECT_NEAR(f.table.channel("FP1.Fz").t[onsets[k]], strikes[k], 0.005) << k;
  // found: 75.0 kg over the stride 3.681-4.143 s (README: stride-averaged GRF about 75 kg, the
  // scaled model 68.0 kg)
  EXPECT_GT(mass, 68.0 * 0.95);
  EXPECT_LT(mass, 75.0 * 1.05);
  EXPECT_GT(peak, 2100.0);  // README: 2160-2450 N
  EXPECT_LT(peak, 2500.0);

  // the loaded plate's centre of pressure stays on its surface while it carries > 200 N
  const C3dForcePlatform& plate = f.platforms[peak_plate];
  const std::string fp = plate.name;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& c : plate.corners) {
    xmin = std::min(xmin, c[0]), xmax = std::max(xmax, c[0]);
    ymin = std::min(ymin, c[1]), ymax = std::max(ymax, c[1]);
  }
  const auto& fz = f.table.channel(fp + ".Fz").v;
  std::size_t loaded = 0;
  for (std::size_t m = 0; m < n; ++m) {
    if (fz[m] < 200.0) continue;
    ++loaded;
    EXPECT_GE(f.table.channel(fp + ".CoPx").v[m], xmin);
    EXPECT_LE(f.table.channel(fp + ".CoPx").v[m], xmax);
    EXPECT_GE(f.table.channel(fp + ".CoPy").v[m], ymin);
    EXPECT_LE(f.table.channel(fp + ".CoPy").v[m], ymax);
    EXPECT_NEAR(f.table.channel(fp + ".CoPz").v[m], 0.0, 1e-9);
  }
  EXPECT_GT(loaded, 100u);  // a 0.117 s contact at 1500 Hz
}

TEST(RealData, SprintCentreOfPressureUnderTheForefoot) {
  KANEGEN_NEED_REAL_DATA(dir);
  // the plates' centre of pressure against the markers, a check from the kinematics: at each
  // contact's peak vertical force the CoP lies under the forefoot (a forefoot sprint), near
  // the midpoint of the first and fifth metatarsal head markers of one foot
  const C3dFile f = read_c3d(dir + "/dorn2012_JA1Gait35_sprint.c3d");
  std::size_t contacts = 0;
  for (const auto& plate : f.platforms) {
    const auto& fz = f.table.channel(plate.name + ".Fz").v;
    const auto peak = static_cast<std::size_t>(std::max_element(fz.begin(), fz.end()) - fz.begin());
    if (fz[peak] < 1000.0) continue;
    ++contacts;
    const double cx = f.table.channel(plate.name + ".CoPx").v[peak], cy = f.table.channel(plate.name + ".CoPy").v[peak];
    const std::size_t frame = peak / f.analog_samples_per_frame;
    double nearest = 1e300;
    std::string side;
    for (const std::string s : {"L", "R"}) {
      const auto mid = [&](const char* axis) {
        return 0.5 * (f.table.channel(s + "P1MT." + axis).v[frame] + f.table.channel(s + "P5MT." + axis).v[frame]);
      };
      const double d = std::hypot(mid("x") - cx, mid("y") - cy);
      if (d < nearest) nearest = d, side = s;
    }
    std::printf("sprint: %s peak %.0f N at %.3f s, CoP (%.0f, %.0f) mm, %s metatarsal midpoint %.0f mm away\n",
                plate.name.c_str(), fz[peak], f.table.channel(plate.name + ".Fz").t[peak], cx, cy, side.c_str(), nearest);
    EXPECT_LT(nearest, 80.0) << plate.name;
  }
  EXPECT_EQ(contacts, 4u);
}

TEST(RealData, FuzzedSprintHeaderAndParameters) {
  KANEGEN_NEED_REAL_DATA(dir);
  // the first 4 blocks (header and parameters) flipped at random, the file cut at many points
  const auto bytes = file_bytes(dir + "/dorn2012_JA1Gait35_sprint.c3d");
  std::vector<std::uint8_t> head(bytes.begin(), bytes.begin() + 2048);
  std::size_t flips = 0;
  kanegen_test::fuzz(head, 1, 60, [&](const std::vector<std::uint8_t>& h) {
    std::vector<std::uint8_t> copy = h;
    if (copy.size() == head.size()) {
      copy.insert(copy.end(), bytes.begin() + 2048, bytes.end());
      ++flips;
    }
    parse_c3d(copy, "sprint.c3d");
  });
  for (std::size_t cut : {0u, 511u, 600u, 3000u, 16000u, 16896u, 100000u, 757000u}) {
    const std::vector<std::uint8_t> part(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(cut, bytes.size())));
    EXPECT_THROW(parse_c3d(part, "sprint.c3d"), DataError) << cut;
  }
  EXPECT_EQ(flips, 60u);
}
