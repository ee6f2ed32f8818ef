// Descriptor transfer: the robot (gateway mote) requests a 300-block cloud (128-byte MoBIF blocks, 5
// fragments each) from a mote 3 m away, with 0, 1 and 3 interfering motes that keep the channel busy
// (saturated 28-byte broadcasts, as motes still streaming to someone else would). Measures the time from
// the request to the last block, the goodput (descriptor bytes / time) and its ratio to 250 kbit/s.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <vector>

#include "core/mote/mote_firmware.hpp"
#include "core/robot/discovery.hpp"
#include "sim/kernel/kernel_timer.hpp"
#include "sim/radio/medium.hpp"

using namespace smartobj;
using core::common::Point2D;
using core::common::Time;

struct Result {
  double seconds = 0;
  std::size_t blocks = 0;
  int rounds = 0;
  double goodput_bps = 0;
  std::uint64_t collisions = 0, bit_errors = 0, caf = 0;  // of the target's frames at the robot / the target
  std::uint64_t sent = 0;                                 // frames the target put on the air
};

Result run(int interferers, std::size_t blocks, std::size_t block_bytes, int max_rounds, std::uint64_t seed) {
  sim::kernel::Simulator sim;
  sim::kernel::RandomStreams streams(seed);
  sim::radio::Medium medium(sim, sim::radio::RadioConfig{}, streams);
  sim::kernel::KernelTimer timer(sim);
  auto& robot = medium.add_node(1, [] { return Point2D{0, 0}; });
  core::robot::DiscoveryConfig dc;
  dc.max_request_rounds = max_rounds;  // the bench measures time to the complete cloud
  core::robot::Discovery discovery(dc, robot, timer);
  auto& target_radio = medium.add_node(10, [] { return Point2D{3, 0}; });
  core::mote::MoteConfig mc;
  mc.id = 10;
  mc.name = "target";
  for (std::size_t i = 0; i < blocks; ++i)
    mc.blocks.push_back({static_cast<std::uint16_t>(i), std::vector<std::uint8_t>(block_bytes, static_cast<std::uint8_t>(i))});
  core::mote::MoteFirmware mote(mc, target_radio, timer, streams.stream("mote.10"));

  const std::vector<Point2D> spots{{6, 0}, {0, 6}, {-5, -3}};
  std::vector<sim::radio::RadioNode*> noisy;
  bool stop_noise = false;
  for (int i = 0; i < interferers; ++i) {
    const Point2D p = spots[static_cast<std::size_t>(i)];
    auto& n = medium.add_node(static_cast<std::uint16_t>(20 + i), [p] { return p; });
    n.set_send_done_handler([&n, &stop_noise](core::ports::SendStatus) {
      if (!stop_noise) n.send(core::ports::RadioFrame{0, 0xFFFF, 0x60, std::vector<std::uint8_t>(28, 0)});
    });
    n.send(core::ports::RadioFrame{0, 0xFFFF, 0x60, std::vector<std::uint8_t>(28, 0)});
  }

  // Discover first (HELLO every second until the target answered), then request.
  discovery.start();
  sim.run_until(Time::s(60), [&] { return discovery.motes().count(10) > 0; });
  discovery.stop();
  struct TransferDone final : core::robot::RobotObserver {
    bool done = false;
    void on_transfer(const core::robot::TransferStatus&) override { done = true; }
  } transfer;
  discovery.set_observer(&transfer);
  const bool& done = transfer.done;
  Result r;
  medium.set_event_callback([&](const sim::radio::RadioEvent& e) {
    if (e.source != 10) return;
    if (e.kind == sim::radio::RadioEventKind::kTransmission) ++r.sent;
    if (e.kind != sim::radio::RadioEventKind::kLoss || (e.receiver != 1 && e.receiver != 10)) return;
    r.collisions += e.reason == sim::radio::LossReason::kCollision;
    r.bit_errors += e.reason == sim::radio::LossReason::kBitErrors;
    r.caf += e.reason == sim::radio::LossReason::kChannelAccessFailure;
  });
  const Time t0 = sim.now();
  if (!discovery.request_descriptors(10)) {
    std::fprintf(stderr, "target not discovered\n");
    return {};
  }
  sim.run_until(t0 + Time::s(600), [&] { return done; });
  stop_noise = true;
  const auto st = *discovery.transfer(10);
  r.seconds = (st.finished_at - t0).seconds();
  r.blocks = st.blocks_received;
  r.rounds = st.rounds;
  r.goodput_bps = static_cast<double>(st.blocks_received * block_bytes * 8) / r.seconds;
  return r;
}

int main(int argc, char** argv) {
  CLI::App app{"Descriptor-cloud transfer time and goodput with interfering motes"};
  std::size_t blocks = 300, block_bytes = 128;
  int seeds = 5, max_rounds = 100;
  app.add_option("--blocks", blocks, "blocks in the cloud");
  app.add_option("--block-bytes", block_bytes, "bytes per block (MoBIF ~128)");
  app.add_option("--seeds", seeds, "runs per case (seeds 1..N), averaged");
  app.add_option("--max-rounds", max_rounds, "request rounds before the robot gives up");
  CLI11_PARSE(app, argc, argv);
  std::printf("%zu blocks x %zu bytes = %zu descriptor bytes, payload 28 B (5 fragments/block), %d seeds\n", blocks,
              block_bytes, blocks * block_bytes, seeds);
  std::printf("interferers  time_s  goodput_kbit/s  ratio_to_250k  complete  rounds  target_tx  lost_collision  lost_bits  caf\n");
  for (int k : {0, 1, 3}) {
    Result sum;
    std::size_t complete = 0;
    for (int s = 1; s <= seeds; ++s) {
      const Result r = run(k, blocks, block_bytes, max_rounds, static_cast<std::uint64_t>(s));
      sum.seconds += r.seconds, sum.goodput_bps += r.goodput_bps, sum.rounds += r.rounds;
      sum.collisions += r.collisions, sum.bit_errors += r.bit_errors, sum.caf += r.caf, sum.sent += r.sent;
      complete += r.blocks == blocks;
    }
    const double n = seeds;
    std::printf("%11d  %6.2f  %14.2f  %13.4f  %5zu/%-2d  %6.1f  %9.1f  %14.1f  %9.1f  %5.1f\n", k, sum.seconds / n,
                sum.goodput_bps / n / 1e3, sum.goodput_bps / n / 250e3, complete, seeds, sum.rounds / n,
                static_cast<double>(sum.sent) / n,
                static_cast<double>(sum.collisions) / n, static_cast<double>(sum.bit_errors) / n,
                static_cast<double>(sum.caf) / n);
  }
  return 0;
}
