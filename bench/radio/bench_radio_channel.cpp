// Channel-model throughput: link evaluations per second with 50 motes and a moving robot, i.e. eq. (1) +
// wall ray casts through a Box2D world + correlated shadowing update + fading, per (robot, mote) link; and
// the whole medium handling a broadcast heard by 50 motes (channel for every node, PHY bookkeeping, events).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sim/radio/channel.hpp"
#include "sim/radio/medium.hpp"

using namespace smartobj;
using core::common::Point2D;

namespace {

constexpr int kMotes = 50;

// An office-like floor: a 30 m x 20 m outline and a grid of interior walls, 2 x `rooms` segments.
std::vector<sim::radio::RadioWall> office_walls(int rooms) {
  std::vector<sim::radio::RadioWall> w{{{0, 0}, {30, 0}, 12, "concrete"},
                                       {{30, 0}, {30, 20}, 12, "concrete"},
                                       {{30, 20}, {0, 20}, 12, "concrete"},
                                       {{0, 20}, {0, 0}, 12, "concrete"}};
  for (int i = 1; i <= rooms; ++i) {
    const double x = 30.0 * i / (rooms + 1), y = 20.0 * i / (rooms + 1);
    w.push_back({{x, 0.5}, {x, 19.5}, 4, "drywall"});
    w.push_back({{0.5, y}, {29.5, y}, 4, "drywall"});
  }
  return w;
}

std::vector<Point2D> mote_positions() {
  std::vector<Point2D> p;
  core::common::Rng rng(5);
  for (int i = 0; i < kMotes; ++i) p.push_back({rng.uniform(1, 29), rng.uniform(1, 19)});
  return p;
}

void BM_ChannelLinkEvaluations(benchmark::State& state) {
  const sim::radio::WallMap walls(office_walls(static_cast<int>(state.range(0))));
  sim::radio::Channel channel(sim::radio::ChannelConfig{}, walls, 1);
  core::common::Rng fading(2);
  const auto motes = mote_positions();
  double t = 0, sink = 0;
  for (auto _ : state) {
    // The robot moves 5 cm between evaluations: every shadowing value is updated, never reused as-is.
    t += 0.05;
    const Point2D robot{15 + 10 * std::cos(t / 10), 10 + 7 * std::sin(t / 10)};
    for (int i = 0; i < kMotes; ++i)
      sink += channel.received_power_dbm(0.0, 1, robot, static_cast<std::uint16_t>(10 + i), motes[static_cast<std::size_t>(i)], fading);
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * kMotes);
  state.counters["walls"] = static_cast<double>(walls.size());
}
BENCHMARK(BM_ChannelLinkEvaluations)->Arg(0)->Arg(4)->Arg(10);

void BM_MediumBroadcastTo50Motes(benchmark::State& state) {
  sim::kernel::Simulator sim;
  sim::kernel::RandomStreams streams(1);
  sim::radio::Medium medium(sim, sim::radio::RadioConfig{}, streams, office_walls(4));
  Point2D robot{15, 10};
  auto& r = medium.add_node(1, [&] { return robot; });
  const auto motes = mote_positions();
  std::uint64_t delivered = 0;
  for (int i = 0; i < kMotes; ++i) {
    const Point2D p = motes[static_cast<std::size_t>(i)];
    medium.add_node(static_cast<std::uint16_t>(10 + i), [p] { return p; })
        .set_receive_handler([&](const core::ports::ReceivedFrame&) { ++delivered; });
  }
  const core::ports::RadioFrame hello{0, 0xFFFF, 0x50, std::vector<std::uint8_t>(4, 0)};
  double t = 0;
  for (auto _ : state) {
    t += 0.01;  // the robot moves 1 cm per broadcast, back and forth across the floor
    robot.x = 15 + 10 * std::sin(t / 10);
    r.send(hello);
    sim.run();
  }
  state.SetItemsProcessed(state.iterations() * kMotes);
  state.counters["delivered_per_broadcast"] =
      static_cast<double>(delivered) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MediumBroadcastTo50Motes);

}  // namespace

BENCHMARK_MAIN();
