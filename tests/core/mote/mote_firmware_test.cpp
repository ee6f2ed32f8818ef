#include "core/mote/mote_firmware.hpp"

#include <gtest/gtest.h>

#include "core/protocol/fragmenter.hpp"
#include "core/protocol/reassembler.hpp"
#include "tests/core/mote/fake_ports.hpp"

namespace smartobj::core::mote {
namespace {

namespace proto = core::protocol;
using core::ports::RadioFrame;
using core::ports::SendStatus;
using testing::FakeRadio;
using testing::FakeTimer;

MoteConfig config_with_blocks(std::size_t n, std::size_t bytes = 130) {
  MoteConfig c;
  c.id = 7;
  c.name = "mug";
  for (std::size_t i = 0; i < n; ++i)
    c.blocks.push_back({static_cast<std::uint16_t>(i), std::vector<std::uint8_t>(bytes, static_cast<std::uint8_t>(i))});
  return c;
}

RadioFrame frame(const proto::Encoded& e, std::uint16_t dst = 7, std::uint16_t src = 1) {
  return RadioFrame{src, dst, e.am_type, e.payload};
}

TEST(MoteConfig, RefusesAConfigurationOverTheTmoteSkyBudget) {
  EXPECT_FALSE(check(config_with_blocks(300)).has_value());
  EXPECT_LT(memory_usage(config_with_blocks(300)).flash_bytes, 60'000U);
  // 6000 full blocks need ~1.1 MB of flash.
  const auto flash = check(config_with_blocks(6000, 182));
  ASSERT_TRUE(flash.has_value());
  EXPECT_NE(flash->find("flash"), std::string::npos) << *flash;
  auto ram = config_with_blocks(10);
  ram.budget.ram_reserved_bytes = 10 * 1024;
  ASSERT_TRUE(check(ram).has_value());
  EXPECT_NE(check(ram)->find("RAM"), std::string::npos);
  auto sids = config_with_blocks(3);
  sids.blocks[1].sid = 5;
  EXPECT_TRUE(check(sids).has_value());
  EXPECT_TRUE(check(config_with_blocks(1, 183)).has_value());
  auto name = config_with_blocks(1);
  name.name = std::string(17, 'n');
  EXPECT_TRUE(check(name).has_value());
  FakeRadio radio(7);
  FakeTimer timer;
  EXPECT_THROW(MoteFirmware(config_with_blocks(6000, 182), radio, timer, core::common::Rng(1)), std::invalid_argument);
  FakeRadio wrong(8);
  EXPECT_THROW(MoteFirmware(config_with_blocks(1), wrong, timer, core::common::Rng(1)), std::invalid_argument);
}

TEST(MoteFirmware, AnswersHelloAfterAJitterWithinTheWindow) {
  FakeRadio radio(7);
  FakeTimer timer;
  MoteFirmware mote(config_with_blocks(4), radio, timer, core::common::Rng(3));
  radio.deliver(frame(proto::encode(proto::Hello{9, 50}), 0xFFFF), timer.now());
  radio.deliver(frame(proto::encode(proto::Hello{9, 50}), 0xFFFF), timer.now());  // duplicate HELLO: one reply
  EXPECT_TRUE(radio.sent.empty());
  timer.advance(Time::ms(50));
  ASSERT_EQ(radio.sent.size(), 1U);
  EXPECT_EQ(radio.sent[0].destination, 1);
  const auto r = proto::decode(radio.sent[0].am_type, radio.sent[0].payload);
  ASSERT_TRUE(r.message);
  EXPECT_EQ(std::get<proto::HelloReply>(*r.message), (proto::HelloReply{7, 9, 4, "mug"}));
  radio.complete();
  EXPECT_EQ(mote.stats().hellos_answered, 1U);
}

TEST(MoteFirmware, StreamsRequestedBlocksPacedBySendDone) {
  FakeRadio radio(7);
  FakeTimer timer;
  MoteFirmware mote(config_with_blocks(10), radio, timer, core::common::Rng(3));
  proto::DescriptorRequest some{false, 2, 5, {0b10101}};  // SIDs 2, 4, 6
  radio.deliver(frame(proto::encode(some)), timer.now());
  proto::Reassembler r;
  std::vector<std::uint16_t> got;
  for (int i = 0; i < 100 && !radio.sent.empty(); ++i) {
    EXPECT_EQ(radio.sent.size(), 1U) << "one frame in the radio at a time";
    const RadioFrame f = radio.sent.back();
    radio.sent.clear();
    proto::CompletedBlock b;
    if (r.add_raw(f.source, f.am_type, f.payload, timer.now(), &b) == proto::FragmentOutcome::kCompleted)
      got.push_back(b.sid);
    if (i == 3) {
      radio.complete(SendStatus::kChannelAccessFailure);  // retried: same fragment again
      continue;
    }
    radio.complete();
  }
  EXPECT_EQ(got, (std::vector<std::uint16_t>{2, 4, 6}));
  EXPECT_EQ(mote.stats().fragments_sent, 15U);
  EXPECT_EQ(mote.stats().blocks_sent, 3U);
  EXPECT_EQ(mote.pending_blocks(), 0U);
}

TEST(MoteFirmware, SleepsForTheRequestedDuration) {
  FakeRadio radio(7);
  FakeTimer timer;
  MoteFirmware mote(config_with_blocks(10), radio, timer, core::common::Rng(3));
  radio.deliver(frame(proto::encode(proto::DescriptorRequest{})), timer.now());
  ASSERT_EQ(radio.sent.size(), 1U);
  radio.deliver(frame(proto::encode(proto::Sleep{2000})), timer.now());
  EXPECT_TRUE(mote.asleep());
  EXPECT_FALSE(radio.on);
  radio.complete(SendStatus::kRadioOff);
  EXPECT_EQ(radio.sent.size(), 1U);  // the stream stopped
  timer.advance(Time::ms(1999));
  EXPECT_FALSE(radio.on);
  timer.advance(Time::ms(1));
  EXPECT_TRUE(radio.on);
  EXPECT_FALSE(mote.asleep());
  EXPECT_EQ(mote.pending_blocks(), 0U);
}

TEST(MoteFirmware, MalformedFramesAreCountedAndDropped) {
  FakeRadio radio(7);
  FakeTimer timer;
  MoteFirmware mote(config_with_blocks(2), radio, timer, core::common::Rng(3));
  radio.deliver(RadioFrame{1, 7, proto::kAmSleep, {1, 2}}, timer.now());
  radio.deliver(RadioFrame{1, 7, 0x01, {}}, timer.now());
  radio.deliver(RadioFrame{1, 7, proto::kAmDescriptorRequest, {9}}, timer.now());
  radio.deliver(RadioFrame{1, 8, proto::kAmSleep, {0, 0, 0, 9}}, timer.now());  // not for this mote
  EXPECT_EQ(mote.stats().malformed, 3U);
  EXPECT_FALSE(mote.asleep());
  EXPECT_TRUE(radio.sent.empty());
  timer.advance(Time::s(1));
  EXPECT_TRUE(radio.sent.empty());
}

}  // namespace
}  // namespace smartobj::core::mote
