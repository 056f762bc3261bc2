// the thesis presets (§7.5.3 eqs 7.1-7.5, §7.5.4 penalties, the §7.7.1 variant) on synthetic
// comparisons with known differences, and against the component values the thesis publishes
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "test_support.h"

namespace kanegen::fit::test {
namespace {

constexpr int kN = 301;         // 0 .. 0.3 s every 1 ms
constexpr double kDt = 0.001;
constexpr double kPeak = 2000;  // recorded peak vertical GRF (N)

const char* const kAngles[] = {"mtp_angle_rad", "ankle_plantar_flexion_rad", "knee_flexion_rad",
                               "hip_flexion_rad", "shoulder_flexion_rad", "elbow_flexion_rad"};

// recorded angles inside Table 7.5's range (deg): (from, to) over the contact
const std::map<std::string, std::pair<double, double>> kAngleRange = {
    {"trunk_orientation_rad", {80, 70}}, {"mtp_angle_rad", {0, 20}},   {"ankle_plantar_flexion_rad", {0, 30}},
    {"knee_flexion_rad", {20, 90}},     {"hip_flexion_rad", {10, 60}}, {"shoulder_flexion_rad", {0, 60}},
    {"elbow_flexion_rad", {30, 90}}};

Series recorded_angle(const std::string& name) {
  const auto [a, b] = kAngleRange.at(name);
  return sampled(kN, kDt, [=](double t) { return (a + (b - a) * std::sin(M_PI * t / 0.6)) * kDeg; });
}

// a vertical GRF peaking at kPeak at 0.15 s, and a horizontal one
Series recorded_fz() { return sampled(kN, kDt, [](double t) { return kPeak * std::pow(std::sin(M_PI * t / 0.3), 2); }); }
Series recorded_fy() { return sampled(kN, kDt, [](double t) { return 300 * std::sin(2 * M_PI * t / 0.3); }); }
Series recorded_com(double a, double b) { return sampled(kN, kDt, [=](double t) { return a + b * t; }); }

// every channel and scalar the presets read, simulated = recorded, penalties' scalars within limits
Comparison identical() {
  Comparison c;
  for (const auto& [name, range] : kAngleRange) c.channels[name] = {recorded_angle(name), recorded_angle(name)};
  c.channels["grf_vertical_N"] = {recorded_fz(), recorded_fz()};
  c.channels["grf_horizontal_N"] = {recorded_fy(), recorded_fy()};
  c.channels["com_horizontal_m"] = {recorded_com(0.1, 0.8), recorded_com(0.1, 0.8)};
  c.channels["com_vertical_m"] = {recorded_com(1.1, -1.5), recorded_com(1.1, -1.5)};
  c.simulated_scalars = c.recorded_scalars = {{"contact_time_s", 0.356}, {"jump_height_m", 0.33}};
  for (const char* p : {"toe", "mtp", "heel"}) {
    c.simulated_scalars[std::string("max_horizontal_slip_m.") + p] = 0.01;
    c.simulated_scalars[std::string("max_compression_m.") + p] = 0.01;
  }
  for (const char* p : {"ankle", "knee", "hip", "mid_trunk", "shoulder", "shank_wobble", "thigh_wobble", "trunk_wobble"})
    c.simulated_scalars[std::string("max_deformation_m.") + p] = 0.005;
  c.simulated_scalars["flight_time_before_min_s"] = 0;
  return c;
}

// the named component of a breakdown (depth first)
const ComponentValue* find(const ComponentValue& v, const std::string& name) {
  if (v.name == name) return &v;
  for (const ComponentValue& c : v.of)
    if (const ComponentValue* f = find(c, name)) return f;
  return nullptr;
}
double value(const Breakdown& b, const std::string& name) {
  const ComponentValue* v = find(b.root, name);
  EXPECT_NE(v, nullptr) << name;
  return v ? v->value : NAN;
}

void add_to_simulated(Comparison& c, const std::string& channel, double offset) {
  auto& sim = c.channels.at(channel).first;
  sim = mapped(sim, [=](double, double v) { return v + offset; });
}

TEST(Presets, IdenticalComparisonScoresZero) {
  for (const std::string& name : preset_names()) {
    const Breakdown b = evaluate(preset(name), identical());
    EXPECT_EQ(b.total, 0.0) << name;
    EXPECT_EQ(b.penalties.size(), 21u) << name;
    for (const PenaltyValue& p : b.penalties) EXPECT_EQ(p.value, 0.0) << name << " " << p.name;
  }
}

TEST(Presets, KnownDifferencesGiveEquations71To75) {
  Comparison c = identical();
  add_to_simulated(c, "trunk_orientation_rad", 2 * kDeg);
  for (const char* a : kAngles) add_to_simulated(c, a, 2 * kDeg);  // 2 deg at every joint
  add_to_simulated(c, "grf_vertical_N", 100);                      // 5 % of the recorded peak
  add_to_simulated(c, "grf_horizontal_N", 40);                     // 2 %
  c.simulated_scalars["contact_time_s"] += 0.010;                  // 10 ms
  c.simulated_scalars["jump_height_m"] -= 0.03;                    // 3 cm
  const Breakdown b = evaluate(preset("mcerlain_naylor2017"), c);

  EXPECT_NEAR(value(b, "orientation"), 2.0, 1e-12);
  EXPECT_NEAR(value(b, "joint_angles"), 2.0, 1e-12);  // eq 7.1
  EXPECT_NEAR(value(b, "knee"), 2.0, 1e-12);
  EXPECT_NEAR(value(b, "grf_peak_force"), 5.0, 1e-12);
  EXPECT_EQ(value(b, "grf_peak_time"), 0.0);
  const double peak = std::sqrt((0 + 25.0) / 2);  // eq 7.2
  EXPECT_NEAR(value(b, "grf_vertical_peak"), peak, 1e-12);
  EXPECT_NEAR(value(b, "grf_vertical_rms"), 5.0, 1e-12);
  const double vertical = std::sqrt((peak * peak + 25.0) / 2);  // eq 7.3
  EXPECT_NEAR(value(b, "grf_vertical"), vertical, 1e-12);
  EXPECT_NEAR(value(b, "grf_horizontal"), 2.0, 1e-12);
  const double grf = std::sqrt((4.0 + vertical * vertical) / 2);  // eq 7.4
  EXPECT_NEAR(value(b, "grf"), grf, 1e-12);
  EXPECT_NEAR(value(b, "contact_time"), 1.0, 1e-12);
  EXPECT_NEAR(value(b, "jump_height"), 3.0, 1e-12);
  const double total = std::sqrt((4.0 + 4.0 + grf * grf + 1.0 + 9.0) / 5);  // eq 7.5
  EXPECT_NEAR(b.match, total, 1e-12);
  EXPECT_NEAR(b.total, total, 1e-12);
  EXPECT_EQ(b.penalty, 0.0);
}

TEST(Presets, PeakTimingTenMsIsOnePercent) {
  Comparison c = identical();
  auto& sim = c.channels.at("grf_vertical_N").first;
  sim = mapped(sim, [](double t, double) { return kPeak * std::pow(std::sin(M_PI * (t - 0.02) / 0.3), 2); });
  const Breakdown b = evaluate(preset("mcerlain_naylor2017"), c);
  EXPECT_NEAR(value(b, "grf_peak_time"), 2.0, 1e-9);  // peak 20 ms later
  EXPECT_NEAR(value(b, "grf_peak_force"), 0.0, 1e-9);
}

// Table 7.12 (pin model): the six joint-angle RMS differences and their total 14.98
TEST(Presets, JointAnglesReproduceTable7_12) {
  Comparison c = identical();
  const double rms[] = {5.26, 17.21, 27.95, 4.96, 11.7, 8.94};  // MTP, ankle, knee, hip, shoulder, elbow
  for (int j = 0; j < 6; ++j) add_to_simulated(c, kAngles[j], rms[j] * kDeg);
  EXPECT_NEAR(value(evaluate(preset("mcerlain_naylor2017"), c), "joint_angles"), 14.98, 0.005);
}

// §7.7.1 (pin model): horizontal GRF RMS 11.19 %, vertical RMS 18.10 %, peak force 3.49 %, peak
// timing 0.010 s give the GRF score 12.09 of Table 7.11. The simulated vertical GRF is built to have
// exactly those differences against a recorded one of one peak.
TEST(Presets, GroundReactionForceReproducesTable7_11) {
  Comparison c = identical();
  const int k0 = 150, k1 = 160;  // recorded and simulated peaks, 10 ms apart
  Series rec = sampled(kN, kDt, [](double) { return 0.5 * kPeak; });
  rec.v[k0] = kPeak;
  Series sim = rec;
  sim.v[k1] = 1.0349 * kPeak;
  const double d1 = sim.v[k1] - rec.v[k1];
  // the other samples alternate +-a about the recorded force, for an RMS of 18.10 % in all
  const double a = std::sqrt((0.181 * 0.181 * kPeak * kPeak * kN - d1 * d1) / (kN - 2));
  for (int i = 0, s = 1; i < kN; ++i)
    if (i != k0 && i != k1) sim.v[i] += (s = -s) * a;
  c.channels["grf_vertical_N"] = {sim, rec};
  add_to_simulated(c, "grf_horizontal_N", 0.1119 * kPeak);
  const Breakdown b = evaluate(preset("mcerlain_naylor2017"), c);
  EXPECT_NEAR(value(b, "grf_vertical_rms"), 18.10, 1e-9);
  EXPECT_NEAR(value(b, "grf_peak_force"), 3.49, 1e-9);
  EXPECT_NEAR(value(b, "grf_peak_time"), 1.0, 1e-9);
  EXPECT_NEAR(value(b, "grf_horizontal"), 11.19, 1e-9);
  EXPECT_NEAR(value(b, "grf"), 12.09, 0.005);
}

// Table 7.6 (compliant model): orientation 2.34, joint angles 5.47, contact time 0.30, jump height
// 2.34, GRF 5.08 give the total 3.66 (to the rounding of the published components)
TEST(Presets, TotalReproducesTable7_6) {
  Comparison c = identical();
  add_to_simulated(c, "trunk_orientation_rad", 2.34 * kDeg);
  for (const char* a : kAngles) add_to_simulated(c, a, 5.47 * kDeg);
  add_to_simulated(c, "grf_horizontal_N", 5.08 * std::sqrt(2.0) / 100 * kPeak);  // vertical identical
  c.simulated_scalars["contact_time_s"] -= 0.0030;
  c.simulated_scalars["jump_height_m"] += 0.0234;
  const Breakdown b = evaluate(preset("mcerlain_naylor2017"), c);
  EXPECT_NEAR(value(b, "grf"), 5.08, 1e-9);
  EXPECT_NEAR(b.total, 3.66, 0.01);
}

// the least-squares form of both presets: the squares of the residuals sum to the match score's
// square, with differences in every channel and scalar (a shifted GRF peak included) and penalties
// that do not enter it; a difference's sign carries over to its residual
TEST(Presets, LeastSquaresResidualsSumToTheScoreSquared) {
  Comparison c = identical();
  int k = 0;
  for (auto& [name, pair] : c.channels) {
    ++k;
    pair.first = mapped(pair.first, [k](double t, double v) { return v * (1 + 0.02 * k * std::sin(7 * t + k)) + 0.01 * k; });
  }
  c.simulated_scalars["contact_time_s"] -= 0.004;
  c.simulated_scalars["jump_height_m"] += 0.02;
  c.simulated_scalars["max_horizontal_slip_m.toe"] = 0.05;  // a penalty
  for (const std::string& name : preset_names()) {
    const Breakdown b = evaluate(preset(name), c);
    double sum = 0;
    std::size_t n = 0;
    const auto blocks = least_squares_residuals(preset(name), c);
    for (const auto& block : blocks)
      for (const double r : block) sum += r * r, ++n;
    EXPECT_GT(b.penalty, 0.0) << name;
    EXPECT_NEAR(sum, b.match * b.match, 1e-12 * b.match * b.match) << name;
    EXPECT_GT(n, 6u * kN) << name;
  }
  // the contact time's residual is the signed difference: -0.4 % x sqrt(1/5) of the root
  const auto blocks = least_squares_residuals(preset("mcerlain_naylor2017"), c);
  bool found = false;
  for (const auto& block : blocks) found = found || std::abs(block[0] - (-0.4 / std::sqrt(5.0))) < 1e-12;
  EXPECT_TRUE(found);
}

TEST(Presets, CentreOfMassVariantReplacesJumpHeight) {
  Comparison c = identical();
  add_to_simulated(c, "com_horizontal_m", 0.01);  // 1 cm
  add_to_simulated(c, "com_vertical_m", -0.02);   // 2 cm
  c.simulated_scalars["jump_height_m"] += 0.5;    // not part of this score
  const ScoreDefinition d = preset("mcerlain_naylor2017_com");
  const Breakdown b = evaluate(d, c);
  EXPECT_NEAR(value(b, "com_horizontal"), 1.0, 1e-12);
  EXPECT_NEAR(value(b, "centre_of_mass"), std::sqrt((1.0 + 4.0) / 2), 1e-12);
  EXPECT_EQ(find(b.root, "jump_height"), nullptr);
  EXPECT_NEAR(b.total, std::sqrt(2.5 / 5), 1e-12);  // the other four components are 0
  EXPECT_EQ(needs(d).scalars.count("jump_height_m"), 0u);
  EXPECT_EQ(needs(d).channels.count("com_vertical_m"), 1u);
}

// §7.5.4's thresholds, read from the thesis: scalar -> (limit in mm, 0.1 per mm)
TEST(Presets, DisplacementPenaltiesHaveTheThesisThresholds) {
  const std::map<std::string, double> limit_mm = {
      {"max_horizontal_slip_m.toe", 26.5},       {"max_horizontal_slip_m.mtp", 26.5},
      {"max_horizontal_slip_m.heel", 26.5},      {"max_compression_m.toe", 11.5},
      {"max_compression_m.mtp", 11.5},           {"max_compression_m.heel", 24.2},
      {"max_deformation_m.shank_wobble", 38},    {"max_deformation_m.thigh_wobble", 49},
      {"max_deformation_m.trunk_wobble", 44},    {"max_deformation_m.ankle", 20.4},
      {"max_deformation_m.knee", 7.5},           {"max_deformation_m.hip", 7.5},
      {"max_deformation_m.mid_trunk", 31.2},     {"max_deformation_m.shoulder", 10.6}};
  std::map<std::string, double> seen;
  for (const Penalty& p : preset("mcerlain_naylor2017").penalties) {
    if (p.kind != Penalty::Kind::over_limit) continue;
    EXPECT_EQ(p.scale, 1000) << p.name;
    EXPECT_EQ(p.weight, 0.1) << p.name;
    seen[p.scalar] = p.limit;
  }
  EXPECT_EQ(seen, limit_mm);
}

TEST(Presets, DisplacementPenaltiesAtAndBeyondTheirThresholds) {
  Comparison c = identical();
  for (auto& [name, v] : c.simulated_scalars) {
    if (name.rfind("max_horizontal_slip_m.", 0) == 0) v = 0.0265;
    if (name.rfind("max_compression_m.", 0) == 0) v = 0.0115;
  }
  c.simulated_scalars["max_compression_m.heel"] = 0.0242;
  c.simulated_scalars["max_deformation_m.shank_wobble"] = 0.038;
  c.simulated_scalars["max_deformation_m.mid_trunk"] = 0.0312;
  c.simulated_scalars["max_deformation_m.shoulder"] = 0.0106;
  EXPECT_NEAR(evaluate(preset("mcerlain_naylor2017"), c).penalty, 0.0, 1e-11);

  c.simulated_scalars["max_horizontal_slip_m.mtp"] = 0.0285;    // 2 mm over: 0.2
  c.simulated_scalars["max_compression_m.heel"] = 0.0252;       // 1 mm: 0.1
  c.simulated_scalars["max_deformation_m.trunk_wobble"] = 0.054;  // 10 mm: 1.0
  c.simulated_scalars["max_deformation_m.knee"] = 0.0085;        // 1 mm: 0.1
  c.simulated_scalars["flight_time_before_min_s"] = 0.003;       // 3 ms: 3.0
  const Breakdown b = evaluate(preset("mcerlain_naylor2017"), c);
  EXPECT_NEAR(b.penalty, 0.2 + 0.1 + 1.0 + 0.1 + 3.0, 1e-11);
  std::map<std::string, double> by_name;
  for (const PenaltyValue& p : b.penalties) by_name[p.name] = p.value;
  EXPECT_NEAR(by_name.at("slip.mtp"), 0.2, 1e-11);
  EXPECT_NEAR(by_name.at("premature_take_off"), 3.0, 1e-11);
  EXPECT_NEAR(by_name.at("wobbling_mass.trunk"), 1.0, 1e-11);
  EXPECT_NEAR(b.total, b.penalty, 1e-15);  // the match itself is 0
}

// Table 7.5 in the anatomical angles: each joint at both limits, then beyond one limit
TEST(Presets, RangeOfMotionAtAndBeyondTable7_5) {
  // anatomical angles (deg) at Table 7.5's lower and upper limits, and a value beyond by `by` deg
  struct Case {
    const char* channel;
    double at_lo, at_hi, beyond, by;
  };
  const double rf = 0.888189 / kDeg;  // the rear-foot angle (deg)
  const Case cases[] = {
      {"mtp_angle_rad", 80 - 180 + rf, 170 - 180 + rf, 170 - 180 + rf + 4, 4},  // MTP 180 + q22
      {"ankle_plantar_flexion_rad", -20, 80, -23, 3},                            // 90 + plantar flexion
      {"knee_flexion_rad", 135, 0, -5, 5},                                       // 180 - flexion
      {"hip_flexion_rad", 135, -20, 137, 2},                                     // 180 - flexion
      {"shoulder_flexion_rad", -60, 150, 151, 1},
      {"elbow_flexion_rad", 160, 0, 161.5, 1.5}};
  const ScoreDefinition d = preset("mcerlain_naylor2017");
  for (const Case& k : cases) {
    Comparison c = identical();
    auto set = [&](std::vector<double> deg) {
      Series s;
      for (std::size_t i = 0; i < deg.size(); ++i) {
        s.t.push_back(i * kDt);
        s.v.push_back(deg[i] * kDeg);
      }
      c.channels[k.channel] = {s, s};
      return evaluate(d, c).penalty;
    };
    EXPECT_NEAR(set({k.at_lo, k.at_hi}), 0.0, 1e-9) << k.channel;
    EXPECT_NEAR(set({k.at_lo, k.beyond}), k.by, 1e-9) << k.channel;  // 1.0 per degree
  }
}

TEST(Presets, NeedsTheDocumentedNames) {
  std::ifstream f(std::string(KANEGEN_DOCS_DIR) + "/score.md");
  ASSERT_TRUE(f) << "docs/score.md";
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string doc = ss.str();
  for (const std::string& name : preset_names()) {
    EXPECT_NE(doc.find("`" + name + "`"), std::string::npos) << name;
    const Needs n = needs(preset(name));
    for (const auto* set : {&n.channels, &n.scalars, &n.simulated_scalars, &n.simulated_channels})
      for (const std::string& s : *set) EXPECT_NE(doc.find("`" + s + "`"), std::string::npos) << s;
  }
}

}  // namespace
}  // namespace kanegen::fit::test
