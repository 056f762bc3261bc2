// The processing on the six OpenCap drop jumps of ../shared/data/real (README.md there): events
// from the summed vertical GRF with the thesis' 10 N threshold, jump height from the flight time
// and from the take-off velocity (impulse of the GRF from the touchdown velocity of the pelvis
// markers' free fall), and the whole plan (gap fill, events, phase-wise filtering, joint centres,
// sagittal angles) with the touchdown posture printed. Skipped with a message without the files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "kanegen/data/grf_events.h"
#include "kanegen/data/joint_centres.h"
#include "kanegen/data/jump_height.h"
#include "kanegen/data/processing.h"
#include "kanegen/data/recording_io.h"
#include "kanegen/data/sagittal.h"
#include "kanegen/data/storage.h"
#include "kanegen/data/trc.h"
#include "test_support.h"

using namespace kanegen::data;

namespace {

struct Trial {
  const char* name;
  const char* prefix;
  double mass_kg;  // the AddBiomechanics-scaled model's mass (README)
  const char* static_trial;  // a standing trial on the plates, or nullptr
};

const Trial kTrials[] = {{"s4_DJ1", "opencap_s4_DJ1", 62.6, "opencap_s4_static1"},
                         {"s4_DJ2", "opencap_s4_DJ2", 62.6, "opencap_s4_static1"},
                         {"s4_DJ3", "opencap_s4_DJ3", 62.6, "opencap_s4_static1"},
                         {"s11_DJ1", "opencap_s11_DJ1", 92.9, nullptr},
                         {"s11_DJ4", "opencap_s11_DJ4", 92.9, nullptr},
                         {"s11_DJ5", "opencap_s11_DJ5", 92.9, nullptr}};

// markers and forces of one trial as a recording
Recording load_trial(const std::string& dir, const Trial& trial) {
  Recording r;
  r.name = trial.name;
  r.subject.id = std::string(trial.prefix).substr(0, std::string(trial.prefix).rfind('_'));
  r.subject.mass_kg = trial.mass_kg;
  for (auto& c : recording_channels(read_trc(dir + "/" + trial.prefix + "_markers.trc"))) r.put(std::move(c));
  for (auto& c : recording_channels(read_storage(dir + "/" + trial.prefix + "_grf.mot"))) r.put(std::move(c));
  return r;
}

std::vector<double> total_vertical_grf(const Recording& r);

// the mass the impulse method divides by: the plates' own weighing of the subject (mean total
// vertical force of the standing trial / g) where there is a standing trial, so that the force
// calibration cancels; else the scaled model's mass
double impulse_mass_kg(const std::string& dir, const Trial& trial) {
  if (!trial.static_trial) return trial.mass_kg;
  Recording s;
  for (auto& c : recording_channels(read_storage(dir + "/" + trial.static_trial + "_grf.mot"))) s.put(std::move(c));
  const auto f = total_vertical_grf(s);
  double sum = 0;
  for (const double x : f) sum += x;
  return sum / static_cast<double>(f.size()) / kGravity;
}

std::vector<double> total_vertical_grf(const Recording& r) {
  auto f = r.channel("ground_force_1_vy").v;
  const auto& g = r.channel("ground_force_2_vy").v;
  for (std::size_t i = 0; i < f.size(); ++i) f[i] += g[i];
  return f;
}

// pelvis height: mean vertical coordinate of the four pelvis markers, a stand-in for the mass
// centre until the segment model gives it
std::vector<double> pelvis_height(const Recording& r) {
  std::vector<double> h(r.channel("C7.y").v.size(), 0.0);
  for (const char* m : {"r.ASIS", "L.ASIS", "r.PSIS", "L.PSIS"}) {
    const auto& y = r.channel(std::string(m) + ".y").v;
    for (std::size_t i = 0; i < h.size(); ++i) h[i] += y[i] / 4;
  }
  return h;
}

// the example's processing plan of the drop jumps (examples/recordings/opencap/processing.toml)
const std::string kPlan = KANEGEN_OPENCAP_PLAN;

}  // namespace

TEST(RealDropJumps, EventsAndJumpHeightBothWays) {
  KANEGEN_NEED_REAL_DATA(dir);
  std::printf("\n%-8s %6s %6s %6s %7s %7s %6s %8s %8s %8s %8s %10s %8s\n", "trial", "TD s", "TO s", "land s", "contact", "flight",
              "m kg", "v_TD", "v_TO", "h_flight", "h_v_TO", "h_v(model)", "peak BW");
  for (const auto& trial : kTrials) {
    const Recording r = load_trial(dir, trial);
    const auto& t = r.channel("ground_force_1_vy").t;
    const auto fz = total_vertical_grf(r);
    const auto e = drop_jump_events(t, fz);
    ASSERT_TRUE(e.flight_time_s) << trial.name << ": no second landing";
    const std::size_t td = e.contact.touchdown, to = *e.contact.takeoff;
    // touchdown velocity: free fall of the pelvis over the 0.1 s before touchdown
    const auto h = pelvis_height(r);
    ASSERT_EQ(r.channel("C7.y").t, t) << "markers and forces share one time base (README)";
    const double v_td = flight_velocity_fit(t, h, td - 11, td - 1);
    const double mass = impulse_mass_kg(dir, trial);
    const double v_to = velocity_from_impulse(t, fz, td - 1, to, mass, v_td);
    const double h_flight = jump_height_from_flight_time(*e.flight_time_s), h_v = jump_height_from_takeoff_velocity(v_to);
    double peak = 0;
    for (std::size_t i = td; i < to; ++i) peak = std::max(peak, fz[i]);
    std::printf("%-8s %6.2f %6.2f %6.2f %7.2f %7.2f %6.1f %8.3f %8.3f %8.3f %8.3f %10.3f %8.2f\n", trial.name, e.contact.touchdown_s,
                *e.contact.takeoff_s, *e.landing_s, e.contact_time_s, *e.flight_time_s, mass, v_td, v_to, h_flight, h_v,
                jump_height_from_takeoff_velocity(velocity_from_impulse(t, fz, td - 1, to, trial.mass_kg, v_td)),
                peak / (mass * kGravity));
    // subject 4's contacts last 0.71-0.78 s (README's table agrees), longer than a reactive drop
    // jump's; subject 11's 0.51-0.57 s
    EXPECT_GT(e.contact_time_s, 0.2) << trial.name;
    EXPECT_LT(e.contact_time_s, 0.8) << trial.name;
    EXPECT_GT(*e.flight_time_s, 0.3) << trial.name;
    // the impulse method divides a long contact's impulse by the mass: for subject 4's 0.75 s
    // contacts 1 % of mass moves the take-off velocity by ~0.11 m/s, ~2.5 cm of height, and the
    // two methods agree only to ~9 cm (DJ2, DJ3); subject 11's agree to 2 cm
    EXPECT_NEAR(h_v, h_flight, trial.static_trial ? 0.10 : 0.03) << trial.name;
  }
}

TEST(RealDropJumps, ProcessingPlanGivesTouchdownPosture) {
  KANEGEN_NEED_REAL_DATA(dir);
  const auto plan = read_processing_plan(kPlan);
  std::printf("\n%-8s %7s %7s %7s %7s %7s %7s %7s   (deg at the touchdown sample)\n", "trial", "hip", "knee", "ankle", "mtp",
              "shoulder", "elbow", "trunk");
  for (const auto& trial : kTrials) {
    Recording r = load_trial(dir, trial);
    const auto log = apply_processing(r, plan);
    const std::size_t i = static_cast<std::size_t>(std::lround(r.event("touchdown") * 100));
    const auto deg = [&](const std::string& c) { return r.channel(c).v.at(i) * 180 / M_PI; };
    std::printf("%-8s %7.1f %7.1f %7.1f %7.1f %7.1f %7.1f %7.1f\n", trial.name, deg("hip_flexion"), deg("knee_flexion"),
                deg("ankle_plantar_flexion"), deg("mtp_angle"), deg("shoulder_flexion"), deg("elbow_flexion"),
                deg("trunk_orientation"));
    // at touchdown from a box the legs are nearly straight and the trunk near upright
    EXPECT_GT(deg("knee_flexion"), -10) << trial.name;
    EXPECT_LT(deg("knee_flexion"), 60) << trial.name;
    EXPECT_GT(deg("trunk_orientation"), 60) << trial.name;
    EXPECT_LT(deg("trunk_orientation"), 110) << trial.name;
    // the processed recording survives a write and a read
    const std::string out = std::string(KANEGEN_DATA_TEST_TMP) + "/real_" + trial.name;
    write_recording(r, out);
    const Recording back = read_recording(out);
    EXPECT_EQ(back.channels.size(), r.channels.size());
    EXPECT_EQ(back.channel("knee_flexion").v, r.channel("knee_flexion").v);
    EXPECT_EQ(back.channel("knee_flexion").provenance.steps, r.channel("knee_flexion").provenance.steps);
  }
}

TEST(RealDropJumps, DavisHipNearOpenCapHipCentre) {
  KANEGEN_NEED_REAL_DATA(dir);
  for (const auto& trial : kTrials) {
    Recording r = load_trial(dir, trial);
    OpenCapJointCentreOptions o;
    o.leg_length_m = leg_length_opencap(r, 0, 20);
    opencap_joint_centres(r, o);
    const auto davis = point_track(r, "hip_jc_r"), opencap = point_track(r, "R_HJC");
    double mean = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < davis.size(); ++i)
      if (const double d = (davis[i] - opencap[i]).norm(); std::isfinite(d)) mean += d, ++n;
    mean /= static_cast<double>(n);
    std::printf("%-8s leg length %.3f m, Davis right hip to OpenCap R_HJC: %.1f mm mean\n", trial.name, o.leg_length_m, mean * 1000);
    EXPECT_LT(mean, 0.04) << trial.name;
  }
}
