// Differential test: random programs of schedule / cancel / is_pending / run_until / periodic / stop run
// on the real kernel and on ReferenceSimulator (a std::map keyed by (time, sequence)) must produce the
// same trace, event by event. Events are labelled in scheduling order, which both kernels share, and
// every choice a callback makes comes from a stream named after its label, so the two runs make the
// same choices exactly as long as they dispatch the same events in the same order.
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/rng.hpp"
#include "sim/kernel/simulator.hpp"
#include "tests/sim/kernel/reference_simulator.hpp"

namespace smartobj::sim::kernel {
namespace {

using core::common::Rng;

enum class Delays { kMixed, kAllEqual, kSpread1e12, kNearAndFar };

template <class Sim>
class Program {
 public:
  Program(std::uint64_t seed, Delays delays) : seed_(seed), delays_(delays), rng_(Rng::stream(seed, "program")) {}

  std::vector<std::int64_t> run() {
    for (int op = 0; op < 300; ++op) top_level_op();
    for (const auto& p : periodics_) sim_.cancel_periodic(p);  // periodic tasks would run forever
    sim_.run();
    record(-5, static_cast<std::int64_t>(sim_.pending_count()));
    return trace_;
  }

 private:
  using Handle = decltype(std::declval<Sim&>().schedule_at(Time::zero(), [] {}));
  using PeriodicHandle = decltype(std::declval<Sim&>().schedule_periodic(Time::zero(), Time::ns(1), [] {}));
  static constexpr std::size_t kMaxEvents = 3000;

  void record(std::int64_t tag, std::int64_t value) {
    trace_.push_back(tag);
    trace_.push_back(value);
  }

  Time delay(Rng& r) {
    switch (delays_) {
      case Delays::kAllEqual:
        return Time::zero();
      case Delays::kSpread1e12:
        return Time::ns(static_cast<std::int64_t>(r.uniform_int(1'000'000'000'000)));
      case Delays::kNearAndFar:
        return r.bernoulli(0.02) ? Time::ns(1'000'000'000'000 + static_cast<std::int64_t>(r.uniform_int(1000)))
                                 : Time::ns(static_cast<std::int64_t>(r.uniform_int(50)));
      case Delays::kMixed:
        break;
    }
    switch (r.uniform_int(4)) {
      case 0: return Time::zero();
      case 1: return Time::ns(static_cast<std::int64_t>(r.uniform_int(100)));
      case 2: return Time::ns(static_cast<std::int64_t>(r.uniform_int(1'000'000)));
      default: return Time::ns(static_cast<std::int64_t>(r.uniform_int(1'000'000'000'000)));
    }
  }

  void schedule(Rng& r) {
    if (handles_.size() >= kMaxEvents) return;
    const auto label = static_cast<std::int64_t>(handles_.size());
    handles_.push_back(sim_.schedule_at(sim_.now() + delay(r), [this, label] { on_event(label); }));
  }

  void cancel_some(Rng& r) {
    if (handles_.empty()) return;
    const auto victim = r.uniform_int(handles_.size());
    record(-2, sim_.cancel(handles_[victim]) ? 1 : 0);  // often already run: stale ids must be harmless
    record(-3, sim_.is_pending(handles_[r.uniform_int(handles_.size())]) ? 1 : 0);
  }

  void on_event(std::int64_t label) {
    record(label, sim_.now().count_ns());
    Rng r = Rng::stream(seed_, "event " + std::to_string(label));
    const auto children = r.uniform_int(3);
    for (std::uint64_t k = 0; k < children; ++k) schedule(r);
    if (r.bernoulli(0.3)) cancel_some(r);
    if (r.bernoulli(0.05)) {
      bool threw = false;
      try {
        if (sim_.now() > Time::zero()) sim_.schedule_at(sim_.now() - Time::ns(1), [] {});
        else threw = true;
      } catch (const std::invalid_argument&) {
        threw = true;
      }
      record(-4, threw ? 1 : 0);
    }
    if (r.bernoulli(0.03) && !periodics_.empty()) record(-6, sim_.cancel_periodic(periodics_[r.uniform_int(periodics_.size())]));
    if (r.bernoulli(0.02)) sim_.stop();
  }

  void on_periodic(std::int64_t label) {
    record(-100 - label, sim_.now().count_ns());
    // Bounded, and cancelling itself from inside its own callback is part of what is tested.
    const auto index = static_cast<std::size_t>(label);
    if (++periodic_fires_[index] == 40) record(-10, sim_.cancel_periodic(periodics_[index]));
  }

  void top_level_op() {
    switch (rng_.uniform_int(7)) {
      case 0:
      case 1:
        for (auto k = rng_.uniform_int(20); k > 0; --k) schedule(rng_);
        break;
      case 2:
        cancel_some(rng_);
        break;
      case 3:
        sim_.run_until(sim_.now() + delay(rng_));
        record(-7, sim_.now().count_ns());
        break;
      case 4: {
        const auto target = trace_.size() + 2 * (1 + rng_.uniform_int(30));
        const bool done = sim_.run_until(sim_.now() + delay(rng_), [&] { return trace_.size() >= target; });
        record(-8, done ? 1 : 0);
        record(-7, sim_.now().count_ns());
        break;
      }
      case 5: {
        if (periodics_.size() >= 20) break;
        const auto label = static_cast<std::int64_t>(periodics_.size());
        const Time period = Time::ns(1 + static_cast<std::int64_t>(rng_.uniform_int(rng_.bernoulli(0.5) ? 10 : 1'000'000)));
        periodics_.push_back(sim_.schedule_periodic(sim_.now() + delay(rng_), period,
                                                    [this, label] { on_periodic(label); }));
        periodic_fires_.push_back(0);
        break;
      }
      default:
        if (!periodics_.empty()) record(-6, sim_.cancel_periodic(periodics_[rng_.uniform_int(periodics_.size())]));
        break;
    }
    record(-9, static_cast<std::int64_t>(sim_.pending_count()));
  }

  Sim sim_;
  std::uint64_t seed_;
  Delays delays_;
  Rng rng_;
  std::vector<Handle> handles_;
  std::vector<PeriodicHandle> periodics_;
  std::vector<int> periodic_fires_;
  std::vector<std::int64_t> trace_;
};

void expect_same_traces(Delays delays, int programs) {
  for (int seed = 1; seed <= programs; ++seed) {
    const auto real = Program<Simulator>(static_cast<std::uint64_t>(seed), delays).run();
    const auto reference = Program<testing::ReferenceSimulator>(static_cast<std::uint64_t>(seed), delays).run();
    ASSERT_GT(real.size(), 100u);
    ASSERT_EQ(real, reference) << "program seed " << seed;
  }
}

TEST(SimulatorDifferential, MixedDelaysMatchTheReference) { expect_same_traces(Delays::kMixed, 40); }
TEST(SimulatorDifferential, AllEqualTimesMatchTheReference) { expect_same_traces(Delays::kAllEqual, 15); }
TEST(SimulatorDifferential, TimesSpreadOver1e12NsMatchTheReference) { expect_same_traces(Delays::kSpread1e12, 15); }
TEST(SimulatorDifferential, FewFarManyNearMatchTheReference) { expect_same_traces(Delays::kNearAndFar, 15); }

}  // namespace
}  // namespace smartobj::sim::kernel
