// The ladder queue against std::priority_queue on (time, sequence), in the hold model (pop the earliest,
// push a replacement) under adversarial time distributions. Besides the order, each case bounds the
// queue's work (entries moved per operation, a deterministic count), so a quadratic blow-up fails here
// without any timing.
#include "sim/kernel/ladder_queue.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "core/common/rng.hpp"

namespace smartobj::sim::kernel {
namespace {

using core::common::Rng;

struct Later {
  bool operator()(const QueueEntry& a, const QueueEntry& b) const { return before(b, a); }
};
using Reference = std::priority_queue<QueueEntry, std::vector<QueueEntry>, Later>;

class Both {
 public:
  void push(std::int64_t t) {
    const QueueEntry e{t, next_sequence_++, static_cast<std::uint32_t>(next_sequence_ & 0xffff)};
    queue_.push(e);
    reference_.push(e);
    ++operations_;
  }
  // Pops from both if the earliest is due by end_ns; checks they agree. Returns the popped time or -1.
  std::int64_t pop_at_most(std::int64_t end_ns) {
    ++operations_;
    QueueEntry got{};
    const bool popped = queue_.pop_at_most(end_ns, got);
    const bool expected = !reference_.empty() && reference_.top().time_ns <= end_ns;
    EXPECT_EQ(popped, expected);
    if (!popped || !expected) return -1;
    const QueueEntry want = reference_.top();
    reference_.pop();
    EXPECT_EQ(got.time_ns, want.time_ns);
    EXPECT_EQ(got.sequence, want.sequence);
    EXPECT_EQ(got.slot, want.slot);
    EXPECT_EQ(queue_.size(), reference_.size());
    return got.time_ns;
  }
  double moves_per_operation() const {
    return static_cast<double>(queue_.entry_moves()) / static_cast<double>(operations_);
  }
  bool empty() const { return queue_.empty(); }

 private:
  LadderQueue queue_;
  Reference reference_;
  std::uint64_t next_sequence_ = 0;
  std::uint64_t operations_ = 0;
};

// Hold model: n pending; each step pops the earliest and pushes one at its time + delay(); then drains.
void hold(Both& q, int n, int steps, const std::function<std::int64_t(std::int64_t)>& time_after) {
  for (int i = 0; i < n; ++i) q.push(time_after(0));
  for (int i = 0; i < steps; ++i) {
    const std::int64_t now = q.pop_at_most(std::numeric_limits<std::int64_t>::max());
    ASSERT_GE(now, 0);
    q.push(time_after(now));
  }
  while (!q.empty()) ASSERT_GE(q.pop_at_most(std::numeric_limits<std::int64_t>::max()), 0);
}

TEST(LadderQueue, UniformHoldMatchesAPriorityQueue) {
  Both q;
  Rng rng = Rng::stream(1, "uniform");
  hold(q, 20'000, 100'000, [&](std::int64_t now) { return now + static_cast<std::int64_t>(rng.uniform_int(1'000'000'000)); });
  EXPECT_LT(q.moves_per_operation(), 4.0);
}

TEST(LadderQueue, AllEventsAtTheSameTime) {
  Both q;
  hold(q, 20'000, 100'000, [](std::int64_t now) { return now; });
  EXPECT_LT(q.moves_per_operation(), 4.0);
}

TEST(LadderQueue, TimesSpreadOver1e12Ns) {
  Both q;
  Rng rng = Rng::stream(2, "spread");
  hold(q, 20'000, 100'000, [&](std::int64_t now) { return now + static_cast<std::int64_t>(rng.uniform_int(1'000'000'000'000)); });
  EXPECT_LT(q.moves_per_operation(), 6.0);
}

TEST(LadderQueue, FewFarFutureEventsAmongManyNearOnes) {
  Both q;
  Rng rng = Rng::stream(3, "far");
  hold(q, 20'000, 100'000, [&](std::int64_t now) {
    return rng.bernoulli(0.001) ? now + 1'000'000'000'000 : now + static_cast<std::int64_t>(rng.uniform_int(1000));
  });
  EXPECT_LT(q.moves_per_operation(), 8.0);
}

TEST(LadderQueue, ExponentialAndBimodalDelays) {
  Both q;
  Rng rng = Rng::stream(4, "bimodal");
  hold(q, 20'000, 100'000, [&](std::int64_t now) {
    const double mean = rng.bernoulli(0.5) ? 10.0 : 1e7;
    return now + static_cast<std::int64_t>(rng.exponential(1.0 / mean));
  });
  EXPECT_LT(q.moves_per_operation(), 8.0);
}

TEST(LadderQueue, InsertionsJustBeforeALargeEqualTimeBlock) {
  // 20000 events at t = 1e6 are due last; many events then arrive one by one in front of them while the
  // caller only runs up to times before the block: neither may shift the block each time.
  Both q;
  for (int i = 0; i < 20'000; ++i) q.push(1'000'000);
  for (std::int64_t t = 0; t < 20'000; ++t) {
    q.push(t);
    EXPECT_EQ(q.pop_at_most(t), t);
    EXPECT_EQ(q.pop_at_most(t), -1);
  }
  // And with the block at the front and due: newer events at the same time queue behind it.
  for (int i = 0; i < 20'000; ++i) {
    EXPECT_EQ(q.pop_at_most(1'000'000), 1'000'000);
    q.push(1'000'000 + (i % 3));
  }
  while (!q.empty()) q.pop_at_most(std::numeric_limits<std::int64_t>::max());
  EXPECT_LT(q.moves_per_operation(), 4.0);
}

TEST(LadderQueue, ManyInsertionsIntoTheSortedFront) {
  // After a refill, a burst of events lands inside the range the bottom covers (far-future events made
  // that range wide): they must be spilled into a rung rather than inserted one by one into a long list.
  Both q;
  Rng rng = Rng::stream(5, "burst");
  for (int i = 0; i < 10; ++i) q.push(1'000'000'000'000LL * (i + 1));
  q.push(0);
  EXPECT_EQ(q.pop_at_most(0), 0);
  for (int i = 0; i < 50'000; ++i) q.push(static_cast<std::int64_t>(rng.uniform_int(1'000'000'000)));
  while (!q.empty()) q.pop_at_most(std::numeric_limits<std::int64_t>::max());
  EXPECT_LT(q.moves_per_operation(), 8.0);
}

TEST(LadderQueue, TimesNearTheEndOfTime) {
  Both q;
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  for (int i = 0; i < 300; ++i) q.push(kMax - (i % 7));
  q.push(0);
  EXPECT_EQ(q.pop_at_most(kMax), 0);
  for (int i = 0; i < 300; ++i) q.push(kMax - (i % 5));
  q.push(kMax / 2);
  while (!q.empty()) ASSERT_GE(q.pop_at_most(kMax), 0);
}

TEST(LadderQueue, PopRespectsTheBound) {
  LadderQueue q;
  q.push({50, 0, 0});
  QueueEntry e{};
  EXPECT_FALSE(q.pop_at_most(49, e));
  EXPECT_FALSE(q.pop_at_most(-1, e));
  q.push({10, 1, 1});
  EXPECT_TRUE(q.pop_at_most(49, e));
  EXPECT_EQ(e.time_ns, 10);
  EXPECT_FALSE(q.pop_at_most(49, e));
  EXPECT_TRUE(q.pop_at_most(50, e));
  EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace smartobj::sim::kernel
