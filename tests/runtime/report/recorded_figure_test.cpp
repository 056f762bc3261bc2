#include "kanegen/report/recorded_figure.h"

#include <map>

#include <gtest/gtest.h>

#include "kanegen/data/recording_io.h"
#include "kanegen/report/folder.h"
#include "kanegen/report/simulation_sections.h"
#include "test_support.h"

namespace kanegen::report {
namespace {

// a run's folder: the toe on the ground at x = 0.1 m from t = 0
const char* const timeseries =
    "time_s,grf_z_N,point_leg_toe_x_m,point_leg_toe_y_m,point_leg_knee_x_m,point_leg_knee_y_m\n"
    "0,0,0.1,0,0.2,0.5\n0.001,812.5,0.1,0,0.21,0.49\n0.002,1500.25,0.1,0,0.22,0.48\n";

// a point at 100 Hz over 0-1 s moving forward at vx (m/s) from x0 at height y (lab X forward, Y up,
// Z to the right)
void add_point(data::Recording& r, const std::string& base, double x0, double vx, double y) {
  std::vector<double> t, x, ys, z;
  for (int i = 0; i <= 100; ++i) t.push_back(i / 100.0), x.push_back(x0 + vx * t.back()), ys.push_back(y), z.push_back(0.3);
  for (const auto& [axis, v] : {std::pair{".x", x}, std::pair{".y", ys}, std::pair{".z", z}}) r.put({base + axis, "m", 100, t, v, {}});
}

// touchdown 0.4 s, take-off 0.7 s; the toe at x = 1.5 m, 2 cm up; the knee 0.1 m ahead, moving at 0.2 m/s
data::Recording recording(const std::string& toe, const std::string& knee) {
  data::Recording r;
  r.name = "synthetic";
  r.events = {{"touchdown", 0.4}, {"takeoff", 0.7}};
  add_point(r, toe, 1.5, 0, 0.02);
  add_point(r, knee, 1.6, 0.2, 0.45);
  return r;
}

class RecordedFigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::fresh_folder();
    test::write(dir + "/run/timeseries.csv", timeseries);
    test::write(dir + "/run/summary.json", R"({"first_touchdown_s": 0.0005, "takeoff_s": 0.002})");
  }
  Json stick_and_grf(const Recordings& recs, Json& grf) {
    const Json doc = folder_document(dir + "/run", recs);
    Json stick;
    for (const Json& s : doc["sections"]) {
      if (s["id"] == "stick") stick = s["items"][0];
      if (s["id"] == "grf") grf = s["items"][0];
    }
    return stick;
  }
  std::string dir;
};

TEST_F(RecordedFigureTest, PutsTheTouchdownsTogetherAndTheToesOnEachOther) {
  data::write_recording(recording("toe_jc_r", "knee_jc_r"), dir + "/rec");
  Json grf;
  const Json stick = stick_and_grf({{"run", dir + "/rec"}}, grf);
  const Json& rec = stick["recorded"];
  ASSERT_EQ(rec.size(), 2u);
  EXPECT_EQ(rec[0]["chain"], "leg");
  EXPECT_EQ(rec[0]["name"], "toe");
  EXPECT_EQ(rec[1]["name"], "knee");
  // tau = t + 0.4 s; x - 1.4 m (the recorded toe 1.5 m onto the simulated 0.1 m at touchdown)
  EXPECT_EQ(test::numbers(rec[0]["x"]), (std::vector<double>{0.1, 0.1, 0.1}));
  EXPECT_EQ(test::numbers(rec[0]["y"]), (std::vector<double>{0.02, 0.02, 0.02}));
  const std::vector<double> knee_x = test::numbers(rec[1]["x"]);
  ASSERT_EQ(knee_x.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(knee_x[k], 0.2 + 0.2 * (0.001 * k + 0.4), 1e-4 / 2);
  // the recorded events beside the simulated ones, on the simulation's time
  ASSERT_EQ(grf["events"].size(), 4u);
  EXPECT_EQ(grf["events"][2]["label"], "recorded takeoff");
  EXPECT_NEAR(grf["events"][2]["t"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(grf["events"][2]["recorded"], true);
  EXPECT_EQ(grf["events"][3]["label"], "recorded touchdown");
  EXPECT_NEAR(grf["events"][3]["t"].get<double>(), 0, 1e-12);
  EXPECT_FALSE(grf["events"][0].contains("recorded"));
}

TEST_F(RecordedFigureTest, DrawsMarkersAsDotsWithoutJointCentres) {
  data::Recording r = recording("RTOE", "RKNE");
  const RecordedFigure f = recorded_figure(r, "rec", {0.0, 0.1}, {{"leg", "toe", {0.1}, {0.0}}});
  EXPECT_DOUBLE_EQ(f.time_shift_s, 0.4);
  EXPECT_DOUBLE_EQ(f.x_offset_m, 0.1 - 1.5);
  ASSERT_EQ(f.points.size(), 2u);
  EXPECT_EQ(f.points[0].chain, "");
  EXPECT_EQ(f.points[1].name, "RKNE");
  EXPECT_NEAR(f.points[1].x[1], 1.6 + 0.2 * 0.5 - 1.4, 1e-12);
  EXPECT_NEAR(f.points[1].y[1], 0.45, 1e-12);
}

TEST_F(RecordedFigureTest, LeavesThePointsBlankOutsideTheRecording) {
  const std::vector<StickPoint> p = recording_points(recording("toe_jc_r", "knee_jc_r"), {-0.1, 0.5, 1.2});
  EXPECT_TRUE(std::isnan(p[1].x[0]));
  EXPECT_NEAR(p[1].x[1], 1.7, 1e-12);
  EXPECT_TRUE(std::isnan(p[1].y[2]));
}

TEST_F(RecordedFigureTest, RefusesARecordingWithoutTouchdownOrPoints) {
  data::Recording r = recording("toe_jc_r", "knee_jc_r");
  r.events.erase("touchdown");
  EXPECT_THROW(
      {
        try {
          recorded_figure(r, "rec", {0.0}, {});
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "rec: no touchdown event (the recorded figure is placed in time by it)");
          throw;
        }
      },
      std::runtime_error);
  data::Recording empty;
  empty.events = {{"touchdown", 0.4}};
  EXPECT_THROW(recorded_figure(empty, "rec", {0.0}, {}), std::runtime_error);
}

// recorded points per stick figure of a document, by section id
std::map<std::string, std::size_t> recorded_per_figure(const Json& doc) {
  std::map<std::string, std::size_t> n;
  for (const Json& s : doc["sections"])
    for (const Json& i : s["items"])
      if (i["type"] == "stick") n[s["id"]] = i["recorded"].size();
  return n;
}

TEST_F(RecordedFigureTest, GoesWithTheMatchTrialItNames) {
  data::write_recording(recording("toe_jc_r", "knee_jc_r"), dir + "/rec");
  test::write(dir + "/match/score.json", R"({"trials": {"dj1": {}, "dj2": {}}})");
  test::write(dir + "/match/convergence.csv", "round,simulations,best_score,wall_s\n1,10,0.5,1\n");
  for (const char* trial : {"dj1", "dj2"}) test::write(dir + "/match/" + trial + "/timeseries.csv", timeseries);
  using Counts = std::map<std::string, std::size_t>;
  EXPECT_EQ(recorded_per_figure(folder_document(dir + "/match", {{"dj2", dir + "/rec"}})),
            (Counts{{"dj1-stick", 0}, {"dj2-stick", 2}}));
  EXPECT_EQ(recorded_per_figure(folder_document(dir + "/match", {{"", dir + "/rec"}})),
            (Counts{{"dj1-stick", 2}, {"dj2-stick", 0}}));
}

TEST_F(RecordedFigureTest, NamesTheFolderAndTheTrialInItsErrors) {
  data::write_recording(recording("toe_jc_r", "knee_jc_r"), dir + "/rec");
  try {
    folder_document(dir + "/run", {{"s4_DJ1", dir + "/rec"}});
    FAIL() << "a run's folder took a trial's name";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "--recording s4_DJ1: " + dir + "/run is a run's folder: name its recording run, or none");
  }
  test::write(dir + "/match/score.json", R"({"trials": {"dj1": {}, "dj2": {}}})");
  try {
    folder_document(dir + "/match", {{"dj3", dir + "/rec"}});
    FAIL() << "a match took a name that is not a trial";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "--recording dj3: " + dir + "/match has no trial dj3 (trials: dj1, dj2)");
  }
  // a broken recording.toml: the data library's file:line:col
  test::write(dir + "/bad/recording.toml", "format = \"kanegen.recording/1\"\nname = \n");
  try {
    folder_document(dir + "/run", {{"", dir + "/bad"}});
    FAIL() << "a broken recording was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("recording.toml:2:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kanegen::report
