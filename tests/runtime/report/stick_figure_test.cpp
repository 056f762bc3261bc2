#include "kanegen/report/stick_figure.h"

#include <gtest/gtest.h>

namespace kanegen::report {
namespace {

TEST(StickFigure, ReadsChainsOfPointsInColumnOrder) {
  CsvColumns ts;
  ts.names = {"time_s", "point_leg_toe_x_m", "point_leg_toe_y_m", "point_arm_hand_x_m", "point_arm_hand_y_m",
              "point_x_m", "point_leg_heel_x_m"};
  ts.columns = {{0, 1, 2}, {1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {10, 11, 12}, {0, 0, 0}, {0, 0, 0}};
  const std::vector<StickPoint> ps = stick_points(ts, {0, 2});
  ASSERT_EQ(ps.size(), 2u);  // point_x_m has no chain, point_leg_heel no y
  EXPECT_EQ(ps[0].chain, "leg");
  EXPECT_EQ(ps[0].name, "toe");
  EXPECT_EQ(ps[0].x, (std::vector<double>{1, 3}));
  EXPECT_EQ(ps[0].y, (std::vector<double>{4, 6}));
  EXPECT_EQ(ps[1].chain, "arm");
  EXPECT_EQ(ps[1].name, "hand");
}

TEST(StickFigure, SpreadsItsFramesOverTheRows) {
  EXPECT_EQ(frame_rows(3, 300), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(frame_rows(10, 4), (std::vector<std::size_t>{0, 3, 6, 9}));
  EXPECT_EQ(frame_rows(1, 300), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(frame_rows(0, 300).empty());
  EXPECT_EQ(at_rows({5, 6, 7, 8}, {0, 3}), (std::vector<double>{5, 8}));
}

}  // namespace
}  // namespace kanegen::report
