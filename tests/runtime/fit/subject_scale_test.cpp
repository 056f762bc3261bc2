// kanegen scale (subject_scale.h, docs/subject-scaling.md): the lengths of a synthetic standing
// posture with known segment lengths come back exactly; unit ratios give the base scenario's
// values unchanged and known ratios the stated rules; the touchdown state of a synthetic flight
// with known angles, rates and velocity; the written overlay read back over the base; and, with
// ../shared present, OpenCap subjects 4 and 11 scaled beside the thesis subject.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <Eigen/Core>

#include "kanegen/data/processing.h"
#include "kanegen/data/recording_io.h"
#include "kanegen/data/sagittal.h"
#include "kanegen/data/storage.h"
#include "kanegen/data/trc.h"
#include "kanegen/fit/subject_scale.h"

#ifndef KANEGEN_SOURCE_DIR
#error "KANEGEN_SOURCE_DIR (the repository) must be defined"
#endif
#ifndef KANEGEN_SHARED_DIR
#define KANEGEN_SHARED_DIR ""
#endif

using namespace kanegen;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180.0;
constexpr double kTheta = 0.888189;  // the model's thetarfoot
const std::string kBase = std::string(KANEGEN_SOURCE_DIR) + "/examples/thesis/drop_jump.toml";

// the test process's scratch folder, removed when the process ends
struct ScratchRoot {
  fs::path dir = fs::temp_directory_path() / ("kanegen_scale_test_" + std::to_string(::getpid()));
  ~ScratchRoot() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string temp_dir(const std::string& name) {
  static const ScratchRoot root;
  const fs::path d = root.dir / name;
  fs::create_directories(d);
  return d.string();
}

// the synthetic subject's lengths (m)
struct Body {
  double heel_toe = 0.25, toe_ahead = 0.07, ankle_height = 0.09, shank = 0.42, thigh = 0.41, hip_neck = 0.55,
         hip_shoulder = 0.46, upper_arm = 0.30, forearm = 0.26;
};

// a posture: anatomical angles (rad, the model's conventions) and trunk orientation
struct Posture {
  double hip = 0, knee = 0, ankle = 0, mtp = 0, shoulder = 0, elbow = 0, trunk = M_PI / 2;
};

Vector2d rot(const Vector2d& d, double a) {
  return {std::cos(a) * d.x() - std::sin(a) * d.y(), std::sin(a) * d.x() + std::cos(a) * d.y()};
}

// sagittal joint centres of posture p with the hip at `hip`; built so that the data library's angle
// definitions (joint_angles.h) give back p's angles
std::map<std::string, Vector2d> joint_centres(const Body& b, const Posture& p, const Vector2d& hip) {
  std::map<std::string, Vector2d> j;
  const Vector2d trunk(std::cos(p.trunk), std::sin(p.trunk));
  const Vector2d thigh = rot(-trunk, p.hip), shank = rot(thigh, -p.knee);
  const Vector2d sole = rot(-shank, -(p.ankle + M_PI / 2));  // forward along the sole
  j["hip"] = hip;
  j["knee"] = hip + b.thigh * thigh;
  j["ankle"] = j["knee"] + b.shank * shank;
  const double lc1 = b.ankle_height / std::sin(kTheta);
  j["mtp"] = j["ankle"] - lc1 * rot(sole, M_PI - kTheta);
  j["toe"] = j["mtp"] + b.toe_ahead * rot(sole, -p.mtp);
  j["heel"] = j["mtp"] - (b.heel_toe - b.toe_ahead) * sole;
  j["neck"] = hip + b.hip_neck * trunk;
  j["shoulder"] = hip + b.hip_shoulder * trunk;
  const Vector2d arm = rot(-trunk, p.shoulder), forearm = rot(arm, p.elbow);
  j["elbow"] = j["shoulder"] + b.upper_arm * arm;
  j["wrist"] = j["elbow"] + b.forearm * forearm;
  return j;
}

// samples every 0.01 s: [0, 20) standing upright on the floor (y = 0), then the flight posture
// translating with velocity (vx, vy - 9.81 t), the knee flexing at knee_rate; touchdown at 0.35 s
data::Recording synthetic(const Body& b, const Posture& flight, double vx, double vy, double knee_rate,
                          std::size_t n = 40, bool standing_only = false, bool plates = true) {
  data::Recording r;
  r.name = "synthetic";
  r.subject.mass_kg = 70;
  if (!standing_only) r.events["touchdown"] = 0.35;
  std::map<std::string, std::vector<Vector3d>> side[2];
  std::vector<Vector3d> neck;
  std::vector<double> t;
  for (std::size_t i = 0; i < n; ++i) {
    t.push_back(0.01 * static_cast<double>(i));
    std::map<std::string, Vector2d> j;
    if (i < 20 || standing_only) {
      // upright, foot flat: the ankle 0.09 above the floor, sole and toe on it
      Posture up;
      up.ankle = 0;
      j = joint_centres(b, up, {0, 0});
      const double dy = -j["heel"].y();
      for (auto& [k, v] : j) v.y() += dy;
    } else {
      const double s = t.back() - 0.20;
      Posture p = flight;
      p.knee += knee_rate * (t.back() - 0.35);
      j = joint_centres(b, p, {0.3 + vx * s, 1.2 + vy * s - 0.5 * 9.81 * s * s});
    }
    for (int k = 0; k < 2; ++k)
      for (const auto& [name, v] : j) {
        const double z = (k == 0 ? 1 : -1) * (name == "shoulder" || name == "elbow" || name == "wrist" ? 0.18 : 0.09);
        side[k][name].push_back(Vector3d(v.x(), v.y(), z));
      }
    neck.push_back(Vector3d(j["neck"].x(), j["neck"].y(), 0));
  }
  data::RecordingChannel like;
  like.name = "grid";
  like.rate_hz = 100;
  like.t = t;
  like.v.assign(t.size(), 0);
  for (int k = 0; k < 2; ++k)
    for (const auto& [name, track] : side[k])
      data::put_point_track(r, name + "_jc_" + (k == 0 ? "r" : "l"), "m", track, like, "synthetic");
  data::put_point_track(r, "neck_jc", "m", neck, like, "synthetic");
  // a plate under the standing feet: its surface (the CoP height) at y = 0
  if (plates) {
    std::vector<double> f(t.size(), 0.0), py(t.size(), 0.0);
    for (std::size_t i = 0; i < t.size(); ++i) f[i] = i < 20 || standing_only ? 600.0 : 0.0;
    r.put(data::derived_channel(like, "ground_force_1_vy", "N", f, "synthetic"));
    r.put(data::derived_channel(like, "ground_force_1_py", "m", py, "synthetic"));
  }
  return r;
}

fit::SubjectLengths base_lengths(const std::map<std::string, double>& p) {
  fit::SubjectLengths L;
  L.heel_toe_m = p.at("la") + p.at("lc2");
  L.ankle_height_m = p.at("lc1") * std::sin(p.at("thetarfoot"));
  L.shank_m = p.at("le");
  L.thigh_m = p.at("lg");
  L.hip_neck_m = p.at("li") + p.at("lj");
  L.hip_shoulder_m = p.at("shdist0");
  L.upper_arm_m = p.at("ll");
  L.forearm_m = 0.27;
  return L;
}

double total_mass(const std::map<std::string, double>& p) {
  double m = 0;
  for (const char* k : {"ma", "mc", "me", "mg", "mi", "mj", "mk", "ml", "mr", "mew", "mgw", "mijw"}) m += p.at(k);
  return m;
}

std::map<std::string, double> as_map(const std::vector<std::pair<std::string, double>>& v) {
  return {v.begin(), v.end()};
}

}  // namespace

TEST(SubjectScale, SyntheticStandingLengthsComeBackExactly) {
  const Body b;
  for (const bool static_trial : {false, true}) {
    const data::Recording r = synthetic(b, Posture{}, 0, 0, 0, static_trial ? 30 : 40, static_trial);
    const fit::SubjectLengths L = fit::measure_standing(r, static_trial, fit::ScaleOptions{});
    EXPECT_NEAR(L.heel_toe_m, b.heel_toe, 1e-12);
    EXPECT_NEAR(L.ankle_height_m, b.ankle_height, 1e-12) << L.sole;
    EXPECT_NEAR(L.shank_m, b.shank, 1e-12);
    EXPECT_NEAR(L.thigh_m, b.thigh, 1e-12);
    EXPECT_NEAR(L.hip_neck_m, b.hip_neck, 1e-12);
    EXPECT_NEAR(L.hip_shoulder_m, b.hip_shoulder, 1e-12);
    EXPECT_NEAR(L.upper_arm_m, b.upper_arm, 1e-12);
    EXPECT_NEAR(L.forearm_m, b.forearm, 1e-12);
  }
  // no plate and no sole height: the ankle height is not measured, the foot ratio stands in for it
  const fit::SubjectLengths no_floor = fit::measure_standing(synthetic(b, Posture{}, 0, 0, 0, 40, false, false), false, {});
  EXPECT_TRUE(std::isnan(no_floor.ankle_height_m)) << no_floor.sole;
  EXPECT_NEAR(no_floor.shank_m, b.shank, 1e-12);
  // a given floor height is used as the sole
  fit::ScaleOptions o;
  o.sole_height_m = -0.01;
  EXPECT_NEAR(fit::measure_standing(synthetic(b, Posture{}, 0, 0, 0), false, o).ankle_height_m, b.ankle_height + 0.01, 1e-12);
  // standing samples that reach the touchdown are refused
  o.standing_samples = 36;
  EXPECT_THROW(fit::measure_standing(synthetic(b, Posture{}, 0, 0, 0), false, o), fit::ScaleError);
}

TEST(SubjectScale, UnitRatiosGiveTheBaseValuesUnchanged) {
  const auto base = simulate::ScenarioFile::load(kBase);
  const auto p = fit::scenario_model_parameters(base);
  EXPECT_DOUBLE_EQ(p.at("ma"), 0.476556);   // compliant.toml default
  EXPECT_DOUBLE_EQ(p.at("ks9"), 5.6e8);     // table_7_10.toml over it
  fit::ScaleOptions o;
  o.mass_kg = total_mass(p);
  const fit::SubjectScale s = fit::scale_subject(base, p, base_lengths(p), o);
  EXPECT_EQ(s.mass_ratio, 1.0);
  EXPECT_EQ(s.strength_factor, 1.0);
  for (const auto& [k, r] : s.length_ratios) EXPECT_EQ(r, 1.0) << k;
  EXPECT_EQ(s.model.size(), 34u + 12u + 12u);  // lengths, masses, inertias
  for (const auto& [k, v] : s.model) EXPECT_EQ(v, p.at(k)) << k;
  EXPECT_EQ(s.actuators.size(), 45u);  // 15 generators x (t0, tmax, sec_stiffness)
  for (const auto& [k, v] : s.actuators) EXPECT_EQ(v, base.find(k)->number) << k;
}

TEST(SubjectScale, KnownRatiosFollowTheRules) {
  const auto base = simulate::ScenarioFile::load(kBase);
  const auto p = fit::scenario_model_parameters(base);
  fit::SubjectLengths L = base_lengths(p);
  L.shank_m *= 1.1;
  L.thigh_m *= 0.9;
  L.heel_toe_m *= 1.2;
  L.ankle_height_m *= 0.8;
  L.upper_arm_m *= 1.05;
  L.hip_neck_m *= 0.95;
  L.hip_shoulder_m *= 0.97;
  fit::ScaleOptions o;
  o.mass_kg = 62.6;
  const double mr = 62.6 / total_mass(p);
  const fit::SubjectScale s = fit::scale_subject(base, p, L, o);
  const auto m = as_map(s.model);
  EXPECT_NEAR(s.mass_ratio, mr, 1e-15);
  EXPECT_NEAR(total_mass(m), 62.6, 1e-9);
  // masses: every share and the rigid/wobbling split kept
  EXPECT_NEAR(m.at("me") / m.at("mew"), p.at("me") / p.at("mew"), 1e-14);
  EXPECT_NEAR(m.at("mijw") / 62.6, p.at("mijw") / total_mass(p), 1e-14);
  // lengths and their mass-centre distances
  EXPECT_NEAR(m.at("le"), 1.1 * p.at("le"), 1e-15);
  EXPECT_NEAR(m.at("leo"), 1.1 * p.at("leo"), 1e-15);
  EXPECT_NEAR(m.at("lgwo"), 0.9 * p.at("lgwo"), 1e-15);
  EXPECT_NEAR(m.at("la") + m.at("lc2"), 1.2 * (p.at("la") + p.at("lc2")), 1e-15);
  EXPECT_NEAR(m.at("lc1") * std::sin(kTheta), 0.8 * p.at("lc1") * std::sin(kTheta), 1e-15);
  EXPECT_NEAR(m.at("lr"), 1.05 * p.at("lr"), 1e-15);  // forearm + hand with the upper arm's ratio
  EXPECT_NEAR(m.at("li") + m.at("lj"), 0.95 * (p.at("li") + p.at("lj")), 1e-15);
  EXPECT_NEAR(m.at("shdist0"), 0.95 * p.at("shdist0"), 1e-15);  // with the trunk (hip-neck)
  EXPECT_EQ(m.count("lijwopercent"), 0u);  // a fraction: unchanged
  // inertias: mass ratio x length ratio squared
  EXPECT_NEAR(m.at("ie"), p.at("ie") * mr * 1.21, 1e-15);
  EXPECT_NEAR(m.at("igw"), p.at("igw") * mr * 0.81, 1e-15);
  EXPECT_NEAR(m.at("ic"), p.at("ic") * mr * 1.2 * 0.8, 1e-15);
  // strength: (mass ratio)^(2/3)
  const auto a = as_map(s.actuators);
  EXPECT_NEAR(a.at("actuator.knee_extension_monoarticular.t0"), 526.06 * std::pow(mr, 2.0 / 3.0), 1e-10);
  EXPECT_NEAR(a.at("actuator.knee_extension_monoarticular.tmax"), 732.97 * std::pow(mr, 2.0 / 3.0), 1e-10);
  o.strength_exponent = 1;
  EXPECT_NEAR(as_map(fit::scale_subject(base, p, L, o).actuators).at("actuator.mtp_flexion.t0"), 23.79 * mr, 1e-12);
  // the segment table
  ASSERT_EQ(s.segments.size(), 8u);
  EXPECT_EQ(s.segments[2].name, "shank");
  EXPECT_NEAR(s.segments[2].mass_kg, (p.at("me") + p.at("mew")) * mr, 1e-12);
  // an unmeasured ankle height: the rear foot scales with the foot length
  fit::SubjectLengths nf = L;
  nf.ankle_height_m = std::nan("");
  const auto mf = as_map(fit::scale_subject(base, p, nf, o).model);
  EXPECT_NEAR(mf.at("lc1"), 1.2 * p.at("lc1"), 1e-15);
  EXPECT_NEAR(mf.at("ic"), p.at("ic") * mr * 1.44, 1e-15);
  // bad input
  o.mass_kg = 0;
  EXPECT_THROW(fit::scale_subject(base, p, L, o), fit::ScaleError);
  o.mass_kg = 70;
  L.shank_m = std::nan("");
  EXPECT_THROW(fit::scale_subject(base, p, L, o), fit::ScaleError);
}

TEST(SubjectScale, TouchdownStateOfASyntheticFlight) {
  const Body b;
  Posture f;
  f.hip = 25 * kDeg, f.knee = 18 * kDeg, f.ankle = 22 * kDeg, f.mtp = -5 * kDeg, f.shoulder = 15 * kDeg,
  f.elbow = 35 * kDeg, f.trunk = 82 * kDeg;
  const auto base = simulate::ScenarioFile::load(kBase);
  const auto p = fit::scenario_model_parameters(base);
  // every joint held: the CoM moves with the body, (0.7, -1.5 - 9.81 (0.35 - 0.20)) at touchdown
  {
    const fit::TouchdownState td = fit::touchdown_state(synthetic(b, f, 0.7, -1.5, 0), p, fit::ScaleOptions{});
    EXPECT_DOUBLE_EQ(td.t_s, 0.35);
    EXPECT_NEAR(td.angles_deg.at("hip"), 25, 1e-9);
    EXPECT_NEAR(td.angles_deg.at("knee"), 18, 1e-9);
    EXPECT_NEAR(td.angles_deg.at("ankle"), 22, 1e-9);
    EXPECT_NEAR(td.angles_deg.at("mtp"), -5, 1e-9);
    EXPECT_NEAR(td.angles_deg.at("shoulder"), 15, 1e-9);
    EXPECT_NEAR(td.angles_deg.at("elbow"), 35, 1e-9);
    EXPECT_NEAR(td.trunk_rad, 82 * kDeg, 1e-12);
    EXPECT_NEAR(td.trunk_rate_rad_s, 0, 1e-9);
    for (const auto& [j, w] : td.rates_deg_s) EXPECT_NEAR(w, 0, 1e-7) << j;
    EXPECT_NEAR(td.com_vx_m_s, 0.7, 1e-9);
    EXPECT_NEAR(td.com_vy_m_s, -1.5 - 9.81 * 0.15, 1e-9);
  }
  // the knee flexing at 50 deg/s: its rate, the others still 0
  {
    const fit::TouchdownState td = fit::touchdown_state(synthetic(b, f, 0.7, -1.5, 50 * kDeg), p, fit::ScaleOptions{});
    EXPECT_NEAR(td.angles_deg.at("knee"), 18, 1e-9);
    EXPECT_NEAR(td.rates_deg_s.at("knee"), 50, 1e-6);
    EXPECT_NEAR(td.rates_deg_s.at("hip"), 0, 1e-6);
    EXPECT_NEAR(td.rates_deg_s.at("elbow"), 0, 1e-6);
  }
  // no touchdown event
  auto r = synthetic(b, f, 0.7, -1.5, 0);
  r.events.clear();
  EXPECT_THROW(fit::touchdown_state(r, p, fit::ScaleOptions{}), fit::ScaleError);
}

TEST(SubjectScale, OverlayReadsBackOverTheBase) {
  const Body b;
  Posture f;
  f.hip = 25 * kDeg, f.knee = 18 * kDeg, f.ankle = 22 * kDeg, f.shoulder = 15 * kDeg, f.elbow = 35 * kDeg, f.trunk = 82 * kDeg;
  const std::string dir = temp_dir("overlay");
  data::write_recording(synthetic(b, f, 0.7, -1.5, 0), dir + "/rec");
  fit::ScaleOptions o;
  o.mass_kg = 70;
  const std::string out = dir + "/subjects/synthetic.toml";
  fs::create_directories(dir + "/subjects");
  const fit::ScaleRun run = fit::write_subject_scenario(kBase, dir + "/rec", std::nullopt, o, out);
  const auto back = simulate::ScenarioFile::load(out);
  // the include is relative to the overlay and the base's values are all there
  EXPECT_NE(run.text.find("include = [\"" + fs::relative(kBase, dir + "/subjects").generic_string() + "\"]"),
            std::string::npos)
      << run.text.substr(0, 2000);
  ASSERT_NE(back.find("contact_group.heel.k1"), nullptr);
  EXPECT_EQ(back.find("contact_group.heel.k1")->number, simulate::ScenarioFile::load(kBase).find("contact_group.heel.k1")->number);
  for (const auto& [k, v] : run.scale.model) {
    ASSERT_NE(back.find("model." + k), nullptr) << k;
    EXPECT_EQ(back.find("model." + k)->number, v) << k;
  }
  for (const auto& [k, v] : run.scale.actuators) EXPECT_EQ(back.find(k)->number, v) << k;
  EXPECT_NEAR(back.find("initial.joint_angles_deg.knee")->number, 18, 1e-9);
  EXPECT_NEAR(back.find("initial.joint_angles_deg.hip")->number, 25, 1e-9);
  EXPECT_EQ(back.find("initial.joint_angles_deg.mtp"), nullptr);  // the base sets the MTP by the toe clearance
  EXPECT_NEAR(back.find("initial.coordinates.q3")->number, 82 * kDeg, 1e-12);
  EXPECT_NEAR(back.find("initial.com_velocity.x")->number, 0.7, 1e-9);
  EXPECT_NEAR(back.find("initial.com_velocity.y")->number, -1.5 - 9.81 * 0.15, 1e-9);
  EXPECT_EQ(back.find("initial.joint_rates_deg_s.mtp")->number, run.touchdown.rates_deg_s.at("mtp"));
  double m = 0;
  for (const char* k : {"ma", "mc", "me", "mg", "mi", "mj", "mk", "ml", "mr", "mew", "mgw", "mijw"})
    m += back.find(std::string("model.") + k)->number;
  EXPECT_NEAR(m, 70, 1e-9);
  // a failed run leaves no file
  const std::string bad = dir + "/subjects/bad.toml";
  o.mass_kg = -1;
  EXPECT_THROW(fit::write_subject_scenario(kBase, dir + "/rec", std::nullopt, o, bad), fit::ScaleError);
  EXPECT_FALSE(fs::exists(bad));
}

// ----------------------------------------------------------------------------------- real data
namespace {

// the example's processing plans (examples/recordings/opencap): the drop jumps', the static trial's
const std::string kPlan = std::string(KANEGEN_SOURCE_DIR) + "/examples/recordings/opencap/processing.toml";
const std::string kStaticPlan = std::string(KANEGEN_SOURCE_DIR) + "/examples/recordings/opencap/processing_static.toml";

// markers and forces of one trial, processed, written as a recording directory
std::string processed(const std::string& real, const std::string& prefix, const std::string& name, double mass,
                      const std::string& plan, const std::string& tmp) {
  data::Recording r;
  r.name = name;
  r.subject.id = prefix.substr(0, prefix.rfind('_'));
  r.subject.mass_kg = mass;
  for (auto& c : data::recording_channels(data::read_trc(real + "/" + prefix + "_markers.trc"))) r.put(std::move(c));
  for (auto& c : data::recording_channels(data::read_storage(real + "/" + prefix + "_grf.mot"))) r.put(std::move(c));
  data::apply_processing(r, data::read_processing_plan(plan));
  const std::string dir = tmp + "/" + name;
  data::write_recording(r, dir);
  return dir;
}

}  // namespace

TEST(SubjectScaleReal, OpenCapSubjects4And11) {
  const std::string real = std::string(KANEGEN_SHARED_DIR) + "/data/real";
  if (std::string(KANEGEN_SHARED_DIR).empty() || !fs::exists(real + "/opencap_s4_DJ1_markers.trc"))
    GTEST_SKIP() << "no real data at '" << real << "' (../shared/data/real): OpenCap subjects not scaled";
  const std::string tmp = temp_dir("real");
  struct Subject {
    const char* name;
    const char* trial;
    const char* static_trial;
    double mass;
    const char* osim;
  };
  const Subject subjects[] = {{"s4", "opencap_s4_DJ1", "opencap_s4_static1", 62.6, "opencap_s4_scaled_model.osim"},
                              {"s11", "opencap_s11_DJ1", nullptr, 92.9, "opencap_s11_scaled_model.osim"}};
  const auto base = simulate::ScenarioFile::load(kBase);
  const auto p = fit::scenario_model_parameters(base);
  std::vector<fit::ScaleRun> runs;
  for (const Subject& s : subjects) {
    const std::string rec = processed(real, s.trial, std::string(s.name) + "_DJ1", s.mass, kPlan, tmp);
    std::optional<std::string> st;
    if (s.static_trial) st = processed(real, s.static_trial, std::string(s.name) + "_static1", s.mass, kStaticPlan, tmp);
    fit::ScaleOptions o;
    o.mass_kg = s.mass;
    const std::string out = tmp + "/" + s.name + "_subject.toml";
    runs.push_back(fit::write_subject_scenario(kBase, rec, st, o, out));
    const fit::ScaleRun& run = runs.back();
    // the overlay reads back over the base
    const auto back = simulate::ScenarioFile::load(out);
    EXPECT_EQ(back.find("model.mew")->number, as_map(run.scale.model).at("mew"));
    // the whole model weighs the given mass
    EXPECT_NEAR(total_mass(as_map(run.scale.model)), s.mass, 1e-9) << s.name;
    // the scaled .osim weighs the same (README: its total is the mass given)
    double osim = 0;
    for (const auto& [body, m] : fit::osim_body_masses(real + "/" + s.osim)) osim += m;
    EXPECT_NEAR(osim, s.mass, 0.1) << s.name;
    // lengths within 30 % of the thesis subject's
    for (const auto& [seg, ratio] : run.scale.length_ratios) {
      EXPECT_GT(ratio, 0.7) << s.name << " " << seg;
      EXPECT_LT(ratio, 1.3) << s.name << " " << seg;
    }
    // the touchdown posture: legs nearly straight, trunk near upright, falling at 2-3.5 m/s
    const auto& td = run.touchdown;
    EXPECT_GT(td.angles_deg.at("knee"), -10) << s.name;
    EXPECT_LT(td.angles_deg.at("knee"), 60) << s.name;
    EXPECT_GT(td.trunk_rad, 60 * kDeg) << s.name;
    EXPECT_LT(td.trunk_rad, 110 * kDeg) << s.name;
    EXPECT_LT(td.com_vy_m_s, -2.0) << s.name;
    EXPECT_GT(td.com_vy_m_s, -3.5) << s.name;
    EXPECT_LT(std::abs(td.com_vx_m_s), 1.5) << s.name;
  }
  // the table beside the thesis subject's
  std::printf("\n%-16s %10s %8s %8s | %10s %8s %8s\n", "segment", "thesis m", "s4 m", "s11 m", "thesis kg", "s4 kg", "s11 kg");
  for (std::size_t k = 0; k < runs[0].scale.segments.size(); ++k) {
    const auto &a = runs[0].scale.segments[k], &c = runs[1].scale.segments[k];
    std::printf("%-16s %10.4f %8.4f %8.4f | %10.3f %8.3f %8.3f\n", a.name.c_str(), a.base_length_m, a.length_m, c.length_m,
                a.base_mass_kg, a.mass_kg, c.mass_kg);
  }
  double mt = 0, m4 = 0, m11 = 0;
  for (std::size_t k = 0; k < runs[0].scale.segments.size(); ++k)
    mt += runs[0].scale.segments[k].base_mass_kg, m4 += runs[0].scale.segments[k].mass_kg, m11 += runs[1].scale.segments[k].mass_kg;
  std::printf("%-16s %10s %8s %8s | %10.3f %8.3f %8.3f\n", "total", "", "", "", mt, m4, m11);
  std::printf("\nmeasured (m)      %8s %8s\n", "s4", "s11");
  const auto& L4 = runs[0].lengths;
  const auto& L11 = runs[1].lengths;
  std::printf("heel-toe          %8.4f %8.4f   (thesis la + lc2 %.4f)\n", L4.heel_toe_m, L11.heel_toe_m, p.at("la") + p.at("lc2"));
  std::printf("ankle height      %8.4f %8.4f   (thesis lc1 sin(thetarfoot) %.4f)\n", L4.ankle_height_m, L11.ankle_height_m,
              p.at("lc1") * std::sin(p.at("thetarfoot")));
  std::printf("hip-neck          %8.4f %8.4f   (thesis li + lj %.4f)\n", L4.hip_neck_m, L11.hip_neck_m, p.at("li") + p.at("lj"));
  std::printf("hip-shoulder      %8.4f %8.4f   (thesis shdist0 %.4f)\n", L4.hip_shoulder_m, L11.hip_shoulder_m, p.at("shdist0"));
  std::printf("elbow-wrist       %8.4f %8.4f   (reported only)\n", L4.forearm_m, L11.forearm_m);
  std::printf("s4 standing: %s; sole: %s\ns11 standing: %s; sole: %s\n", L4.standing.c_str(), L4.sole.c_str(),
              L11.standing.c_str(), L11.sole.c_str());
  std::printf("\nmass ratio s4 %.4f, s11 %.4f; strength factor s4 %.4f, s11 %.4f\n", runs[0].scale.mass_ratio,
              runs[1].scale.mass_ratio, runs[0].scale.strength_factor, runs[1].scale.strength_factor);
  std::printf("\ntouchdown  %6s %6s %6s %6s %6s %6s %7s | rates deg/s: %6s %6s %6s %6s %6s %6s | u3 rad/s  vCoM x, y m/s\n",
              "hip", "knee", "ankle", "mtp", "shoul", "elbow", "q3 deg", "hip", "knee", "ankle", "mtp", "shoul", "elbow");
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& td = runs[k].touchdown;
    std::printf("%-4s %5.2fs", subjects[k].name, td.t_s);
    for (const char* j : {"hip", "knee", "ankle", "mtp", "shoulder", "elbow"}) std::printf(" %6.1f", td.angles_deg.at(j));
    std::printf(" %7.1f |             ", td.trunk_rad / kDeg);
    for (const char* j : {"hip", "knee", "ankle", "mtp", "shoulder", "elbow"}) std::printf(" %6.0f", td.rates_deg_s.at(j));
    std::printf(" | %8.3f  %6.3f %6.3f\n", td.trunk_rate_rad_s, td.com_vx_m_s, td.com_vy_m_s);
  }
  // the .osim segment masses beside the scaled ones (summed over both sides)
  for (std::size_t k = 0; k < 2; ++k) {
    const auto b = fit::osim_body_masses(real + "/" + subjects[k].osim);
    const auto sum = [&](std::initializer_list<const char*> names) {
      double m = 0;
      for (const char* n : names)
        if (b.count(n)) m += b.at(n);
      return m;
    };
    std::printf("%s .osim: feet %.3f, shanks %.3f, thighs %.3f, pelvis + torso (with head) %.3f, upper arms %.3f, "
                "forearms + hands %.3f kg\n",
                subjects[k].name, sum({"calcn_r", "calcn_l", "talus_r", "talus_l", "toes_r", "toes_l"}), sum({"tibia_r", "tibia_l"}),
                sum({"femur_r", "femur_l"}), sum({"pelvis", "torso"}), sum({"humerus_r", "humerus_l"}),
                sum({"ulna_r", "ulna_l", "radius_r", "radius_l", "hand_r", "hand_l"}));
  }
}
