#include "core/robot/discovery.hpp"

#include <gtest/gtest.h>

#include "core/protocol/fragmenter.hpp"
#include "tests/core/mote/fake_ports.hpp"

namespace smartobj::core::robot {
namespace {

namespace proto = core::protocol;
using core::ports::RadioFrame;
using testing::FakeRadio;
using testing::FakeTimer;

RadioFrame from_mote(std::uint16_t mote, const proto::Encoded& e) { return RadioFrame{mote, 1, e.am_type, e.payload}; }

// What the discovery reports, kept.
struct Reports final : RobotObserver {
  std::vector<RssiObservation> observations;
  std::vector<std::uint16_t> discovered;
  std::vector<TransferStatus> transfers;
  void on_rssi(const RssiObservation& o) override { observations.push_back(o); }
  void on_mote_discovered(const DiscoveredMote& m) override { discovered.push_back(m.id); }
  void on_transfer(const TransferStatus& s) override { transfers.push_back(s); }
};

struct Rig {
  FakeRadio radio{1};
  FakeTimer timer;
  Discovery discovery{DiscoveryConfig{}, radio, timer};
  Reports reports;
  std::vector<RssiObservation>& observations = reports.observations;
  Rig() { discovery.set_observer(&reports); }
};

TEST(Discovery, BroadcastsHelloPeriodically) {
  Rig rig;
  rig.discovery.start();
  rig.timer.advance(Time::ms(3500));
  ASSERT_EQ(rig.radio.sent.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(rig.radio.sent[i].destination, core::ports::kBroadcastAddress);
    const auto r = proto::decode(rig.radio.sent[i].am_type, rig.radio.sent[i].payload);
    EXPECT_EQ(std::get<proto::Hello>(*r.message).sequence, i);
  }
  rig.discovery.stop();
  rig.timer.advance(Time::s(5));
  EXPECT_EQ(rig.radio.sent.size(), 4U);
}

TEST(Discovery, RepliesFillTheTableAndEveryPacketIsARangeObservation) {
  Rig rig;
  const std::vector<std::uint16_t>& discovered = rig.reports.discovered;
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{5, 0, 12, "cup"})), Time::ms(10), -30);
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{5, 1, 12, "cup"})), Time::ms(20), -31);
  rig.radio.deliver(from_mote(6, proto::encode(proto::fragment_block(0, std::vector<std::uint8_t>(5, 1))[0])),
                    Time::ms(30), -10);
  ASSERT_EQ(rig.observations.size(), 3U);
  EXPECT_EQ(rig.observations[0].time, Time::ms(10));
  EXPECT_EQ(rig.observations[0].mote_id, 5);
  EXPECT_DOUBLE_EQ(rig.observations[0].rssi_dbm, -75.0);
  EXPECT_DOUBLE_EQ(rig.observations[2].rssi_dbm, -55.0);
  EXPECT_EQ(discovered, (std::vector<std::uint16_t>{5}));
  const auto& m = rig.discovery.motes().at(5);
  EXPECT_EQ(m.name, "cup");
  EXPECT_EQ(m.block_count, 12);
  EXPECT_EQ(m.packets, 2U);
  EXPECT_EQ(m.last_heard, Time::ms(20));
  EXPECT_EQ(rig.discovery.stats().blocks, 1U);  // mote 6's one-fragment block, unrequested
}

TEST(Discovery, MalformedPacketsAreCountedAndDropped) {
  Rig rig;
  rig.radio.deliver(RadioFrame{5, 1, proto::kAmHelloReply, {0, 5, 0}}, Time::ms(1));
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{9, 0, 12, "cup"})), Time::ms(2));  // id != sender
  rig.radio.deliver(RadioFrame{5, 1, 0xC1, std::vector<std::uint8_t>(10, 0)}, Time::ms(3));  // short non-last fragment
  rig.radio.deliver(RadioFrame{5, 1, 0x07, {}}, Time::ms(4));
  EXPECT_EQ(rig.discovery.stats().malformed, 4U);
  EXPECT_EQ(rig.discovery.stats().malformed_id_mismatch, 1U);
  EXPECT_EQ(rig.discovery.stats().malformed_fragment, 1U);
  EXPECT_TRUE(rig.observations.empty());
  EXPECT_TRUE(rig.discovery.motes().empty());
}

// The robot asks for all 20 blocks; blocks 3 and 17 lose a fragment. When the stream goes quiet it asks
// for exactly those two, and the transfer completes once they arrive.
TEST(Discovery, RequestsTheMissingBlocksAgain) {
  Rig rig;
  const std::vector<TransferStatus>& done = rig.reports.transfers;
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{5, 0, 20, "cup"})), rig.timer.now());
  ASSERT_TRUE(rig.discovery.request_descriptors(5));
  EXPECT_FALSE(rig.discovery.request_descriptors(9));
  ASSERT_EQ(rig.radio.sent.size(), 1U);
  EXPECT_EQ(rig.radio.sent[0].destination, 5);
  EXPECT_TRUE(std::get<proto::DescriptorRequest>(*proto::decode(rig.radio.sent[0].am_type, rig.radio.sent[0].payload).message).all);
  auto stream = [&](std::uint16_t sid, bool lose_one) {
    const auto frags = proto::fragment_block(sid, std::vector<std::uint8_t>(60, static_cast<std::uint8_t>(sid)));
    for (std::size_t i = 0; i < frags.size(); ++i) {
      rig.timer.advance(Time::ms(3));
      if (lose_one && i == 1) continue;
      rig.radio.deliver(from_mote(5, proto::encode(frags[i])), rig.timer.now());
    }
  };
  for (std::uint16_t sid = 0; sid < 20; ++sid) stream(sid, sid == 3 || sid == 17);
  EXPECT_EQ(rig.discovery.transfer(5)->blocks_received, 18U);
  rig.timer.advance(Time::ms(400));
  ASSERT_EQ(rig.radio.sent.size(), 2U);
  const auto again = std::get<proto::DescriptorRequest>(*proto::decode(rig.radio.sent[1].am_type, rig.radio.sent[1].payload).message);
  EXPECT_FALSE(again.all);
  for (std::uint16_t sid = 0; sid < 20; ++sid) EXPECT_EQ(again.wants(sid), sid == 3 || sid == 17) << sid;
  stream(3, false);
  stream(17, false);
  ASSERT_EQ(done.size(), 1U);
  EXPECT_TRUE(done[0].complete());
  EXPECT_EQ(done[0].rounds, 2);
  EXPECT_EQ(rig.discovery.blocks(5)->size(), 20U);
}

TEST(Discovery, GivesUpAfterTheLastRound) {
  Rig rig;
  const std::vector<TransferStatus>& done = rig.reports.transfers;
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{5, 0, 20, "cup"})), rig.timer.now());
  rig.discovery.request_descriptors(5);
  rig.timer.advance(Time::s(10));
  ASSERT_EQ(done.size(), 1U);
  EXPECT_FALSE(done[0].complete());
  EXPECT_EQ(done[0].rounds, DiscoveryConfig{}.max_request_rounds);
  EXPECT_EQ(rig.radio.sent.size(), static_cast<std::size_t>(DiscoveryConfig{}.max_request_rounds));
}

// A mote the robot has just told to SLEEP hears nothing: the request waits until it wakes, instead of
// spending every round on a deaf mote in a second (a search that found the last target's blocks in hand
// moved on to the next mote while it still slept: "mote silent").
TEST(Discovery, AsksAMoteItPutToSleepOnlyOnceItWakes) {
  Rig rig;
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{5, 0, 20, "cup"})), rig.timer.now());
  rig.discovery.send_sleep(5, Time::s(15));
  const std::size_t sleeps = rig.radio.sent.size();
  ASSERT_TRUE(rig.discovery.request_descriptors(5));
  rig.timer.advance(Time::s(15));
  EXPECT_EQ(rig.radio.sent.size(), sleeps);  // still asleep: nothing asked
  rig.timer.advance(Time::ms(200));
  ASSERT_EQ(rig.radio.sent.size(), sleeps + 1);
  EXPECT_TRUE(std::get<proto::DescriptorRequest>(*proto::decode(rig.radio.sent.back().am_type, rig.radio.sent.back().payload).message).all);
  EXPECT_EQ(rig.discovery.transfer(5)->rounds, 1);
}

TEST(Discovery, ABroadcastSleepDelaysTheRequestsToEveryKnownMote) {
  Rig rig;
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{5, 0, 20, "cup"})), rig.timer.now());
  rig.radio.deliver(from_mote(6, proto::encode(proto::HelloReply{6, 0, 20, "pot"})), rig.timer.now());
  rig.discovery.send_sleep(core::ports::kBroadcastAddress, Time::s(2));
  const std::size_t sleeps = rig.radio.sent.size();
  ASSERT_TRUE(rig.discovery.request_descriptors(6));
  rig.timer.advance(Time::s(2));
  EXPECT_EQ(rig.radio.sent.size(), sleeps);
  rig.timer.advance(Time::ms(200));
  EXPECT_EQ(rig.radio.sent.size(), sleeps + 1);
  EXPECT_EQ(rig.radio.sent.back().destination, 6);
}

TEST(Discovery, HoldsAllBlocksOnlyWhenEveryBlockArrived) {
  Rig rig;
  rig.radio.deliver(from_mote(5, proto::encode(proto::HelloReply{5, 0, 2, "cup"})), rig.timer.now());
  EXPECT_FALSE(rig.discovery.holds_all_blocks(5));
  EXPECT_FALSE(rig.discovery.holds_all_blocks(9));
  for (std::uint16_t sid = 0; sid < 2; ++sid) {
    for (const auto& f : proto::fragment_block(sid, std::vector<std::uint8_t>(5, 1)))
      rig.radio.deliver(from_mote(5, proto::encode(f)), rig.timer.now());
    EXPECT_EQ(rig.discovery.holds_all_blocks(5), sid == 1);
  }
}

}  // namespace
}  // namespace smartobj::core::robot
