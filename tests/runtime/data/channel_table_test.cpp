// the channel table: look-up by name, header entries, and the error naming the channels there are
#include <gtest/gtest.h>

#include "kanegen/data/channel_table.h"
#include "test_support.h"

using namespace kanegen::data;

TEST(ChannelTable, LooksUpChannelsAndMetadata) {
  ChannelTable table;
  table.source = "a.trc";
  table.channels.push_back({"C7.x", "m", 100.0, {0.0, 0.01}, {1.0, 2.0}, "a.trc: column 3"});
  table.channels.push_back({"C7.y", "m", 100.0, {0.0, 0.01}, {3.0, 4.0}, "a.trc: column 4"});
  table.metadata = {{"DataRate", "100"}, {"Units", "m"}};
  EXPECT_TRUE(table.has("C7.y"));
  EXPECT_FALSE(table.has("C7.z"));
  EXPECT_EQ(table.channel("C7.y").v[1], 4.0);
  ASSERT_NE(table.meta("Units"), nullptr);
  EXPECT_EQ(*table.meta("Units"), "m");
  EXPECT_EQ(table.meta("NumFrames"), nullptr);
  EXPECT_EQ(kanegen_test::error_of([&] { table.channel("C7.z"); }),
            "a.trc: no channel 'C7.z' (channels: C7.x, C7.y)");
}
