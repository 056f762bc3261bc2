// LinearSeries: exact on a linear signal, ends held, bad input refused.
#include <gtest/gtest.h>

#include <sstream>

#include "kanegen/signal/linear_series.h"

namespace ks = kanegen::signal;

TEST(LinearSeries, ExactBetweenSamplesOfALine) {
  ks::LinearSeries s({0.0, 0.1, 0.25, 1.0}, {1.0, 1.2, 1.5, 3.0});  // 1 + 2 t, unevenly sampled
  for (double t : {0.0, 0.03, 0.1, 0.2, 0.2499, 0.7, 1.0}) EXPECT_NEAR(s.at(t), 1 + 2 * t, 1e-14) << t;
  EXPECT_EQ(s.at(-5.0), 1.0);
  EXPECT_EQ(s.at(7.0), 3.0);
}

TEST(LinearSeries, FromAColumnAndItsErrors) {
  std::istringstream in("time,T,F\n0,0,5\n0.5,2,6\n1,4,7\n");
  auto table = ks::parse_csv_table(in, "in.csv");
  auto s = ks::LinearSeries::from_column(table, "T");
  EXPECT_DOUBLE_EQ(s.at(0.25), 1.0);
  EXPECT_DOUBLE_EQ(ks::LinearSeries::from_column(table, "F").at(0.75), 6.5);
  EXPECT_THROW(ks::LinearSeries::from_column(table, "G"), std::runtime_error);
  std::istringstream back("time,T\n0,0\n0.5,2\n0.4,4\n");
  try {
    ks::LinearSeries::from_column(ks::parse_csv_table(back, "back.csv"), "T");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("back.csv:4: time 0.4", 0), 0u) << e.what();
  }
  EXPECT_THROW(ks::LinearSeries({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
}
