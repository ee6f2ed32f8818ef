// The protocol end to end on the simulated radio: a robot's Discovery and three motes' firmware on one
// Medium, with shadowing and fading on.
#include <gtest/gtest.h>

#include <memory>

#include "core/mote/mote_firmware.hpp"
#include "core/robot/discovery.hpp"
#include "sim/kernel/kernel_timer.hpp"
#include "sim/radio/medium.hpp"

namespace smartobj::sim::radio {
namespace {

using core::common::Point2D;
using namespace core::common::time_literals;

core::mote::MoteConfig mote_config(std::uint16_t id, std::size_t blocks) {
  core::mote::MoteConfig c;
  c.id = id;
  c.name = "obj" + std::to_string(id);
  for (std::size_t i = 0; i < blocks; ++i) {
    std::vector<std::uint8_t> bytes(128 + (i % 50));
    for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<std::uint8_t>(id * 31 + i * 7 + k);
    c.blocks.push_back({static_cast<std::uint16_t>(i), bytes});
  }
  return c;
}

TEST(DiscoveryExchange, RobotDiscoversMotesSleepsTheOthersAndCollectsEveryBlock) {
  kernel::Simulator sim;
  kernel::RandomStreams streams(2024);
  Medium medium(sim, RadioConfig{}, streams);
  kernel::KernelTimer timer(sim);
  Point2D robot_at{0, 0};
  auto& robot_radio = medium.add_node(1, [&] { return robot_at; });
  core::robot::Discovery discovery({}, robot_radio, timer);
  std::vector<std::unique_ptr<core::mote::MoteFirmware>> motes;
  const std::vector<Point2D> where{{3, 1}, {-4, 2}, {5, -5}};
  for (std::uint16_t id = 10; id < 13; ++id) {
    const Point2D p = where[id - 10];
    auto& radio = medium.add_node(id, [p] { return p; });
    motes.push_back(std::make_unique<core::mote::MoteFirmware>(mote_config(id, id == 10 ? 60 : 5), radio, timer,
                                                               streams.stream("mote." + std::to_string(id))));
  }
  struct Reports final : core::robot::RobotObserver {
    std::size_t observations = 0;
    bool done = false;
    void on_rssi(const core::robot::RssiObservation& o) override {
      ++observations;
      EXPECT_LT(o.rssi_dbm, -40.0);
      EXPECT_GT(o.rssi_dbm, -95.0);
    }
    void on_transfer(const core::robot::TransferStatus&) override { done = true; }
  } reports;
  discovery.set_observer(&reports);
  const std::size_t& observations = reports.observations;
  discovery.start();
  sim.run_until(3_s);
  discovery.stop();
  ASSERT_EQ(discovery.motes().size(), 3U);
  EXPECT_EQ(discovery.motes().at(10).block_count, 60);
  EXPECT_EQ(discovery.motes().at(11).name, "obj11");
  EXPECT_GE(observations, 3U);

  discovery.send_sleep(11, 60_s);
  discovery.send_sleep(12, 60_s);
  sim.run_until(sim.now() + 100_ms);
  EXPECT_TRUE(motes[1]->asleep());
  EXPECT_TRUE(motes[2]->asleep());
  const bool& done = reports.done;
  ASSERT_TRUE(discovery.request_descriptors(10));
  sim.run_until(sim.now() + 30_s, [&] { return done; });
  ASSERT_TRUE(done);
  const auto status = *discovery.transfer(10);
  EXPECT_TRUE(status.complete());
  const auto* got = discovery.blocks(10);
  ASSERT_NE(got, nullptr);
  const auto cfg = mote_config(10, 60);
  for (const auto& b : cfg.blocks) EXPECT_EQ(got->at(b.sid), b.bytes);
  EXPECT_GT(medium.stats().receptions, 60U * 5);
  const auto energy = medium.energy();
  // The sleeping motes draw sleep current for the whole transfer: less energy than the streaming one.
  EXPECT_GT(energy[2].time_in_state[static_cast<std::size_t>(RadioState::kSleep)], 500_ms);
  EXPECT_LT(energy[2].total_joules(), energy[1].total_joules());
  EXPECT_GT(energy[1].time_in_state[static_cast<std::size_t>(RadioState::kTx)], 300_ms);
}

}  // namespace
}  // namespace smartobj::sim::radio
