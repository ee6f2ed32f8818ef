#pragma once
// The simulator's pending-event queue: a ladder queue (Tang, Goh, Thng, ACM TOMACS 2005), exact on
// integer times and ordered by (time, sequence). Why not a heap: with 10^6 pending events a heap pop is a
// chain of dependent cache misses down ~10 levels; here an event is appended to an unsorted bucket and
// later reaches the front through sequential scans and a small sort, so its cost is O(1) amortised and
// mostly cache-friendly.
//
//   top     unsorted events at or after top_start_ (far future); appended in O(1)
//   rungs   rungs_[0] (coarse) .. rungs_[depth_-1] (fine): arrays of equal-width buckets over
//           disjoint time ranges, each finer rung covering the bucket of its parent that was split
//   bottom  the earliest events, sorted; dispatch pops its front
//
// Every event in the bottom precedes every event in the finest rung, whose events precede those of
// coarser rungs, which precede the top. The adversarial cases are bounded: a bucket that is too full is
// split into a finer rung (never a bucket whose events all share one time: those are already in order),
// and when the part of the bottom after its leading equal-time block grows too long it is moved back
// into a new rung, so an insertion into the bottom moves a bounded number of entries.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace smartobj::sim::kernel {

struct QueueEntry {
  std::int64_t time_ns;
  std::uint64_t sequence;  // insertion order: unique, so (time, sequence) is a strict total order
  std::uint32_t slot;      // the Simulator's handle for the callback; opaque here
};

inline bool before(const QueueEntry& a, const QueueEntry& b) {
  return a.time_ns < b.time_ns || (a.time_ns == b.time_ns && a.sequence < b.sequence);
}

class LadderQueue {
 public:
  // Times must be >= 0 and must not precede the last popped entry (the Simulator guarantees both).
  void push(const QueueEntry& e);
  // Removes the earliest entry into `out` if its time is <= end_ns; false (queue unchanged in order)
  // otherwise or when empty.
  bool pop_at_most(std::int64_t end_ns, QueueEntry& out);
  // The entry `ahead` positions after the current front if it is already sorted, else nullptr: lets the
  // caller prefetch what the next dispatches will touch.
  const QueueEntry* upcoming(std::size_t ahead) const {
    const std::size_t i = bottom_head_ + ahead;
    return i < bottom_.size() ? &bottom_[i] : nullptr;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // Entries copied between the tiers so far (including shifts inside the bottom): a deterministic
  // measure of work, which the tests use to check that no input makes the queue quadratic.
  std::uint64_t entry_moves() const { return moves_; }

 private:
  // Buckets 0 .. bucket_count-2 are 2^width_log2 ns wide (indexing is a shift, not a division) and
  // span the rung's entries when it was built; the last bucket is open up to `end`, for later arrivals
  // after them. So the width follows the entries, not the range the rung must accept.
  struct Rung {
    std::int64_t start = 0;        // time of bucket 0's first nanosecond
    std::uint64_t end = 0;         // first time the rung does not accept (unsigned: may be 2^63)
    unsigned width_log2 = 0;
    std::size_t bucket_count = 0;  // buckets in use (buckets may hold more, kept for their capacity)
    std::size_t current = 0;       // buckets before this one have been emptied for good
    std::vector<std::vector<QueueEntry>> buckets;
    std::size_t index_of(std::int64_t t) const {
      const auto i = static_cast<std::size_t>(
          (static_cast<std::uint64_t>(t) - static_cast<std::uint64_t>(start)) >> width_log2);
      return i < bucket_count ? i : bucket_count - 1;
    }
    std::uint64_t bucket_start(std::size_t i) const {
      return static_cast<std::uint64_t>(start) + (static_cast<std::uint64_t>(i) << width_log2);
    }
    std::uint64_t bucket_end(std::size_t i) const { return i + 1 >= bucket_count ? end : bucket_start(i + 1); }
    // The earliest time the rung still accepts.
    std::uint64_t unconsumed_start() const { return current < bucket_count ? bucket_start(current) : end; }
  };

  // Makes the bottom non-empty if the earliest entry's time is <= end_ns; false otherwise.
  bool refill(std::int64_t end_ns);
  // Builds rungs_[depth_] from entries[first..], whose times lie in [lo, hi], accepting [lo, end).
  void spawn_rung(const std::vector<QueueEntry>& entries, std::size_t first, std::int64_t lo, std::int64_t hi,
                  std::uint64_t end);
  void insert_into_bottom(const QueueEntry& e);

  std::vector<QueueEntry> top_;
  std::int64_t top_min_ = 0;
  std::int64_t top_max_ = 0;
  std::int64_t top_start_ = 0;  // events at or after this time go to the top
  std::vector<Rung> rungs_;     // only [0, depth_) are live; the rest keep their buckets' capacity
  std::size_t depth_ = 0;
  std::vector<QueueEntry> bottom_;  // sorted; [bottom_head_, end) are pending
  std::size_t bottom_head_ = 0;
  std::vector<QueueEntry> scratch_;  // a bucket being split (rungs_ may reallocate meanwhile)
  std::size_t size_ = 0;
  std::uint64_t moves_ = 0;
};

}  // namespace smartobj::sim::kernel
