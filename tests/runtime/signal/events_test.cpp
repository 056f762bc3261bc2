#include "kanegen/signal/events.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace ks = kanegen::signal;

TEST(Events, ResultantOfAxisComponents) {
  const std::vector<double> r = ks::resultant({{3, 0, -1}, {4, 2, 0}, {0, 0, 0}});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r[0], 5.0);
  EXPECT_DOUBLE_EQ(r[1], 2.0);
  EXPECT_DOUBLE_EQ(r[2], 1.0);
  EXPECT_THROW(ks::resultant({}), std::invalid_argument);
  EXPECT_THROW(ks::resultant({{1, 2}, {1}}), std::invalid_argument);
}

// thesis §4.3.2: first time point the vertical GRF rose above 10 N
TEST(Events, FirstRiseAboveThreshold) {
  EXPECT_EQ(ks::first_rise_above({0, 5, 12, 20}, 10), 2u);
  EXPECT_EQ(ks::first_rise_above({0, 10, 10.5}, 10), 2u);  // "above": 10 itself is not
  EXPECT_EQ(ks::first_rise_above({20, 20, 5, 15}, 10), 3u);  // already in contact at the start
  EXPECT_EQ(ks::first_rise_above({0, 20, 0, 0, 30}, 10, 2), 4u);
  EXPECT_THROW(ks::first_rise_above({0, 5, 9}, 10), std::invalid_argument);
  EXPECT_THROW(ks::first_rise_above({}, 10), std::invalid_argument);
}

TEST(Events, ContactOnsetsSkipShortExcursions) {
  const std::vector<double> f = {0, 11, 0, 0, 11, 11, 11, 11, 0, 0, 12, 12, 12, 0, 11, 11};
  EXPECT_EQ(ks::contact_onsets(f, 10, 3), (std::vector<std::size_t>{4, 10}));
  EXPECT_EQ(ks::contact_onsets(f, 10, 1), (std::vector<std::size_t>{1, 4, 10, 14}));
  EXPECT_EQ(ks::contact_onsets(f, 10, 5), (std::vector<std::size_t>{}));
  EXPECT_THROW(ks::contact_onsets(f, 10, 0), std::invalid_argument);
}

TEST(Events, WindowAndPeak) {
  const std::vector<double> x = {1, 2, -7, 3, 7, 0};
  EXPECT_EQ(ks::extract_window(x, 2, 3), (std::vector<double>{-7, 3, 7}));
  EXPECT_THROW(ks::extract_window(x, 4, 3), std::invalid_argument);
  const ks::Peak p = ks::find_peak(x, 100);
  EXPECT_EQ(p.index, 2u);  // the first of equal magnitudes
  EXPECT_DOUBLE_EQ(p.value, -7);
  EXPECT_DOUBLE_EQ(p.time_s, 0.02);
  const ks::Peak q = ks::find_peak({0, 1, 5, 2}, 1000);
  EXPECT_DOUBLE_EQ(ks::peak_latency_s(p, q), 0.02 - 0.002);
  EXPECT_THROW(ks::find_peak({}, 100), std::invalid_argument);
}
