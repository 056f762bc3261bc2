#include "kanegen/report/simulation_sections.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test_support.h"

namespace kanegen::report {
namespace {

const char* const timeseries =
    "time_s,grf_z_N,knee_rad,com_y_m,def_knee_m,acc_mtp_m_s2,point_leg_toe_x_m,point_leg_toe_y_m,"
    "point_leg_knee_x_m,point_leg_knee_y_m,point_trunk_hip_x_m,point_trunk_hip_y_m,point_bad_x_m\n"
    "0,0,0.5,1.1,0,0,0.1,0,0.2,0.5,0.2,0.9,0\n"
    "0.001,812.5,0.52,1.09,-0.0042,-31.5,0.1,0,0.21,0.49,0.22,0.88,0\n"
    "0.002,1500.25,0.61,1.07,0.0031,12,0.1,0,0.22,0.48,0.24,0.87,0\n";

const Json* find_section(const std::vector<Json>& ss, const std::string& id) {
  for (const Json& s : ss)
    if (s["id"] == id) return &s;
  return nullptr;
}

class SimulationSections : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::fresh_folder();
    test::write(dir + "/timeseries.csv", timeseries);
    test::write(dir + "/summary.json",
                R"({"contact_time_s": 0.0015, "taken_off": true, "first_touchdown_s": 0.0005, "takeoff_s": 0.002,
                    "max_deformation_m": {"knee": 0.0042}, "takeoff_com_velocity_m_s": [0.1, 2.0]})");
  }
  std::string dir;
};

TEST_F(SimulationSections, PlotsTheColumnsAsTheyAreInTheFile) {
  const SimulationFolder f = read_simulation_folder(dir);
  const std::vector<Json> ss = simulation_sections(f, "", "");
  const Json* grf = find_section(ss, "grf");
  ASSERT_NE(grf, nullptr);
  const Json& plot = (*grf)["items"][0];
  EXPECT_EQ(plot["type"], "plot");
  EXPECT_EQ(test::numbers(plot["x"]), (std::vector<double>{0, 0.001, 0.002}));
  EXPECT_EQ(test::numbers(plot["series"][0]["y"]), *f.timeseries.find("grf_z_N"));
  ASSERT_EQ(plot["events"].size(), 2u);
  EXPECT_EQ(plot["events"][0]["label"], "touchdown");
  EXPECT_EQ(plot["events"][0]["t"].get<double>(), 0.0005);
  EXPECT_EQ(plot["events"][1]["label"], "take-off");
  EXPECT_EQ(plot["events"][1]["t"].get<double>(), 0.002);
  // angles in degrees
  const Json& knee = (*find_section(ss, "angles"))["items"][0];
  EXPECT_EQ(knee["title"], "knee_rad");
  EXPECT_EQ(knee["y_label"], "deg");
  const std::vector<double> deg = test::numbers(knee["series"][0]["y"]);
  for (std::size_t i = 0; i < deg.size(); ++i)
    EXPECT_NEAR(deg[i], (*f.timeseries.find("knee_rad"))[i] * 180 / M_PI, 1e-5 * std::fabs(deg[i]));
  EXPECT_NE(find_section(ss, "com"), nullptr);
  EXPECT_EQ(find_section(ss, "trunk"), nullptr);
}

TEST_F(SimulationSections, SummarisesNumbersAndPeaks) {
  const std::vector<Json> ss = simulation_sections(read_simulation_folder(dir), "", "");
  const Json& rows = (*find_section(ss, "summary"))["items"][0]["rows"];
  EXPECT_EQ(rows[0], Json({"contact_time_s", 0.0015}));
  EXPECT_EQ(rows[1], Json({"taken_off", "true"}));
  EXPECT_EQ(rows[4], Json({"max_deformation_m.knee", 0.0042}));
  // the deformation's largest |value|, in mm, and when
  const Json& def = (*find_section(ss, "deformations"))["items"];
  ASSERT_EQ(def.size(), 2u);
  EXPECT_EQ(def[1]["type"], "table");
  EXPECT_EQ(def[1]["rows"][0], Json({"def_knee_m", 4.2, "mm", 0.001}));
  const Json& acc = (*find_section(ss, "accelerations"))["items"];
  EXPECT_EQ(acc[1]["rows"][0], Json({"acc_mtp_m_s2", 31.5, "m/s²", 0.001}));
}

TEST_F(SimulationSections, DrawsTheStickFigureByChains) {
  const std::vector<Json> ss = simulation_sections(read_simulation_folder(dir), "", "");
  const Json& stick = (*find_section(ss, "stick"))["items"][0];
  EXPECT_EQ(stick["type"], "stick");
  ASSERT_EQ(stick["simulated"].size(), 3u);  // point_bad_x_m has no chain and no y
  EXPECT_EQ(stick["simulated"][0]["chain"], "leg");
  EXPECT_EQ(stick["simulated"][0]["name"], "toe");
  EXPECT_EQ(stick["simulated"][1]["name"], "knee");
  EXPECT_EQ(test::numbers(stick["simulated"][1]["y"]), (std::vector<double>{0.5, 0.49, 0.48}));
  EXPECT_EQ(stick["simulated"][2]["chain"], "trunk");
}

TEST_F(SimulationSections, OverlaysTheRecordingWhereCompared) {
  test::write(dir + "/comparison.csv",
              "time_s,grf_vertical_N_simulated,grf_vertical_N_recorded\n0,0,10\n0.001,812.5,790\n0.002,1500.25,1490\n");
  const std::vector<Json> ss = simulation_sections(read_simulation_folder(dir), "t-", "t: ");
  const Json* grf = find_section(ss, "t-grf");
  ASSERT_NE(grf, nullptr);
  EXPECT_EQ((*grf)["title"], "t: Ground reaction forces: recording and simulation");
  ASSERT_EQ((*grf)["items"].size(), 1u);  // the compared channel, not the time series' grf_z_N
  const Json& plot = (*grf)["items"][0];
  EXPECT_EQ(plot["series"][0]["label"], "simulated");
  EXPECT_EQ(plot["series"][1]["label"], "recorded");
  EXPECT_EQ(test::numbers(plot["series"][1]["y"]), (std::vector<double>{10, 790, 1490}));
  // groups the comparison lacks come from the time series
  EXPECT_EQ((*find_section(ss, "t-angles"))["items"][0]["series"].size(), 1u);
}

}  // namespace
}  // namespace kanegen::report
