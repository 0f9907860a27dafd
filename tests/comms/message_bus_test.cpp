#include "fleet/comms/message_bus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace fleet {
namespace {

// A path message whose single waypoint carries `tag`, to tell messages apart.
PathMessage tagged(double tag) {
  PathMessage m;
  m.path.push_back({Vec2(tag, 0.0), tag});
  m.speed = 1.0;
  return m;
}

double tagOf(const Envelope& e) {
  return std::get<PathMessage>(*e.body).path.front().time;
}

TEST(MessageBus, EveryOtherAgentReceivesEachMessageOnceInSendOrder) {
  MessageBus bus(4);
  bus.broadcast(2, 0.5, tagged(1.0));
  bus.broadcast(2, 0.5, tagged(2.0));
  bus.broadcast(2, 0.75, tagged(3.0));
  bus.flush();
  for (int r = 0; r < 4; ++r) {
    const std::vector<Envelope> in = bus.receive(r);
    if (r == 2) {
      EXPECT_TRUE(in.empty()) << "the sender hears nothing of its own";
      continue;
    }
    ASSERT_EQ(in.size(), 3u) << "receiver " << r;
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(in[i].sender, 2);
      EXPECT_EQ(in[i].sequence, i);
      EXPECT_EQ(tagOf(in[i]), static_cast<double>(i + 1));
    }
    EXPECT_EQ(in[2].sentAt, 0.75);
    EXPECT_EQ(std::get<PathMessage>(*in[0].body).speed, 1.0);  // payload intact for all
  }
  EXPECT_EQ(bus.sent(), 3u);
}

TEST(MessageBus, NothingIsDeliveredBeforeFlush) {
  MessageBus bus(2);
  bus.broadcast(0, 0.0, tagged(1.0));
  EXPECT_TRUE(bus.receive(1).empty());
  EXPECT_EQ(bus.sent(), 1u);
  bus.flush();
  EXPECT_EQ(bus.receive(1).size(), 1u);
}

TEST(MessageBus, ReceiveClearsTheInbox) {
  MessageBus bus(3);
  bus.broadcast(0, 0.0, tagged(1.0));
  bus.flush();
  EXPECT_EQ(bus.receive(1).size(), 1u);
  EXPECT_TRUE(bus.receive(1).empty());
  bus.flush();  // flushing again delivers nothing twice
  EXPECT_TRUE(bus.receive(1).empty());
  EXPECT_EQ(bus.receive(2).size(), 1u);  // another agent's inbox was untouched
}

TEST(MessageBus, UnreadMessagesAccumulateAcrossFlushes) {
  MessageBus bus(2);
  bus.broadcast(0, 0.0, tagged(1.0));
  bus.flush();
  bus.broadcast(0, 1.0, tagged(2.0));
  bus.flush();
  const std::vector<Envelope> in = bus.receive(1);
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(tagOf(in[0]), 1.0);
  EXPECT_EQ(tagOf(in[1]), 2.0);
}

TEST(MessageBus, SeveralSendersInterleaveBySequence) {
  MessageBus bus(3);
  bus.broadcast(0, 0.0, tagged(1.0));
  bus.broadcast(1, 0.0, tagged(2.0));
  bus.broadcast(2, 0.0, tagged(3.0));
  bus.broadcast(0, 0.0, tagged(4.0));
  bus.broadcast(1, 0.0, tagged(5.0));
  bus.flush();
  const std::vector<std::vector<double>> expected{
      {2.0, 3.0, 5.0}, {1.0, 3.0, 4.0}, {1.0, 2.0, 4.0, 5.0}};
  for (int r = 0; r < 3; ++r) {
    std::vector<double> tags;
    std::vector<std::uint64_t> sequences;
    for (const Envelope& e : bus.receive(r)) {
      EXPECT_NE(e.sender, r);
      sequences.push_back(e.sequence);
      tags.push_back(tagOf(e));
    }
    EXPECT_TRUE(std::is_sorted(sequences.begin(), sequences.end()));
    EXPECT_EQ(tags, expected[static_cast<std::size_t>(r)]) << "receiver " << r;
  }
}

TEST(MessageBus, SingleAgentAndEmptyBus) {
  MessageBus one(1);
  one.broadcast(0, 0.0, tagged(1.0));
  one.flush();
  EXPECT_TRUE(one.receive(0).empty());
  MessageBus none(0);
  none.flush();
  EXPECT_EQ(none.sent(), 0u);
}

TEST(MessageBus, BadIdsThrow) {
  EXPECT_THROW({ MessageBus bad(-1); }, std::invalid_argument);
  MessageBus bus(2);
  EXPECT_THROW(bus.broadcast(2, 0.0, tagged(1.0)), std::invalid_argument);
  EXPECT_THROW(bus.broadcast(-1, 0.0, tagged(1.0)), std::invalid_argument);
  EXPECT_THROW(bus.receive(5), std::invalid_argument);
  EXPECT_EQ(bus.sent(), 0u);  // a rejected message takes no sequence number
}

}  // namespace
}  // namespace fleet
