#include "sim/kernel/ladder_queue.hpp"

#include <algorithm>
#include <bit>
#include <limits>

namespace smartobj::sim::kernel {

namespace {
// A new rung gets one bucket per kBucketTarget entries: few enough buckets that their headers and
// tails stay in cache at 10^6 pending, small enough that sorting one bucket is cheap. Cachegrind, hold
// model at 10^6 (bench/kernel/README.md): 16 -> 7.4 last-level misses per event, 32 -> 6.5, 64 -> 5.8;
// at 10^3 pending the smaller buckets are faster (shorter sorts and bottom insertions), so 32.
constexpr std::size_t kBucketTarget = 32;
// A bucket with more entries than this is split into a finer rung instead of being sorted.
constexpr std::size_t kSplitThreshold = 128;
// The sorted bottom's tail (entries after its leading equal-time block) is moved into a new rung when it
// grows past this, so an insertion into the bottom shifts at most this many entries. Twice the split
// threshold, so at least half of what a spill moves was inserted since the bottom was filled.
constexpr std::size_t kBottomTailLimit = 2 * kSplitThreshold;
// Consumed entries at the bottom's front are erased once they are this many and outnumber the live ones.
constexpr std::size_t kBottomCompactAt = 256;

constexpr std::uint64_t kMaxTime = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());

// Function objects rather than function pointers, so the sort and the searches inline the comparison.
constexpr auto kBefore = [](const QueueEntry& a, const QueueEntry& b) { return before(a, b); };
constexpr auto kTimeBefore = [](const QueueEntry& a, const QueueEntry& b) { return a.time_ns < b.time_ns; };
}  // namespace

void LadderQueue::push(const QueueEntry& e) {
  ++size_;
  const std::int64_t t = e.time_ns;
  if (t >= top_start_) {
    if (top_.empty()) {
      top_min_ = top_max_ = t;
    } else {
      top_min_ = std::min(top_min_, t);
      top_max_ = std::max(top_max_, t);
    }
    top_.push_back(e);
    return;
  }
  // The coarsest rung whose unconsumed range holds t: rungs are visited coarse to fine.
  for (std::size_t r = 0; r < depth_; ++r) {
    Rung& rung = rungs_[r];
    if (t < rung.start) continue;
    const std::size_t i = rung.index_of(t);
    if (i >= rung.current) {
      rung.buckets[i].push_back(e);
      return;
    }
  }
  insert_into_bottom(e);
}

void LadderQueue::insert_into_bottom(const QueueEntry& e) {
  const auto first = bottom_.begin() + static_cast<std::ptrdiff_t>(bottom_head_);
  const auto pos = std::upper_bound(first, bottom_.end(), e, kBefore);
  moves_ += static_cast<std::uint64_t>(bottom_.end() - pos);
  bottom_.insert(pos, e);
  if (bottom_.size() - bottom_head_ <= kBottomTailLimit) return;
  // Entries at the front's time never shift (a new entry cannot precede them: its time is >= now, which
  // is their time once the first of them ran), so only the tail after them is bounded.
  const auto lead_begin = bottom_.begin() + static_cast<std::ptrdiff_t>(bottom_head_);
  const auto lead_end = std::upper_bound(lead_begin, bottom_.end(), *lead_begin, kTimeBefore);
  const auto tail = static_cast<std::size_t>(bottom_.end() - lead_end);
  if (tail <= kBottomTailLimit) return;
  // The bottom holds exactly the times below the finest rung's unconsumed range (or below the top).
  const std::uint64_t bound =
      depth_ > 0 ? rungs_[depth_ - 1].unconsumed_start() : static_cast<std::uint64_t>(top_start_);
  const auto keep = static_cast<std::size_t>(lead_end - bottom_.begin());
  spawn_rung(bottom_, keep, lead_end->time_ns, bottom_.back().time_ns, bound);
  bottom_.resize(keep);
}

void LadderQueue::spawn_rung(const std::vector<QueueEntry>& entries, std::size_t first, std::int64_t lo,
                             std::int64_t hi, std::uint64_t end) {
  const std::size_t n = entries.size() - first;
  if (rungs_.size() == depth_) rungs_.emplace_back();
  Rung& r = rungs_[depth_++];
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;  // <= 2^63
  const std::uint64_t wanted = std::max<std::uint64_t>(1, n / kBucketTarget);
  // The narrowest power-of-two width that needs at most `wanted` buckets for [lo, hi].
  const std::uint64_t min_width = span / wanted + (span % wanted != 0 ? 1 : 0);
  r.width_log2 = static_cast<unsigned>(std::bit_width(min_width - 1));
  r.start = lo;
  // No time exceeds INT64_MAX, so a range ending past 2^63 is cut there (no overflow further down).
  r.end = std::min(end, kMaxTime + 1);
  const std::size_t exact = static_cast<std::size_t>(((span - 1) >> r.width_log2) + 1);
  r.bucket_count = exact + (r.bucket_start(exact) < r.end ? 1 : 0);
  r.current = 0;
  if (r.buckets.size() < r.bucket_count) r.buckets.resize(r.bucket_count);
  for (std::size_t k = first; k < entries.size(); ++k) r.buckets[r.index_of(entries[k].time_ns)].push_back(entries[k]);
  moves_ += n;
}

bool LadderQueue::refill(std::int64_t end_ns) {
  for (;;) {
    if (bottom_head_ < bottom_.size()) return bottom_[bottom_head_].time_ns <= end_ns;
    bottom_.clear();
    bottom_head_ = 0;
    if (depth_ == 0) {
      if (top_.empty() || top_min_ > end_ns) return false;
      const std::uint64_t top_end = static_cast<std::uint64_t>(top_max_) + 1;
      spawn_rung(top_, 0, top_min_, top_max_, top_end);
      // Saturating: an event at INT64_MAX may then go to the top although the rung accepts it; it was
      // inserted after every event in the rung, so the order still holds.
      top_start_ = static_cast<std::int64_t>(std::min(top_end, kMaxTime));
      top_.clear();
      continue;
    }
    Rung& r = rungs_[depth_ - 1];
    while (r.current < r.bucket_count && r.buckets[r.current].empty()) ++r.current;
    if (r.current == r.bucket_count) {
      --depth_;
      continue;
    }
    if (r.bucket_start(r.current) > static_cast<std::uint64_t>(end_ns)) return false;
    std::vector<QueueEntry>& bucket = r.buckets[r.current];
    std::int64_t lo = bucket.front().time_ns;
    std::int64_t hi = lo;
    for (const QueueEntry& e : bucket) {
      lo = std::min(lo, e.time_ns);
      hi = std::max(hi, e.time_ns);
    }
    // Leave the bucket in place if nothing in it is due: a later insertion before it stays O(1).
    if (lo > end_ns) return false;
    const std::uint64_t bucket_end = r.bucket_end(r.current);
    ++r.current;
    if (bucket.size() > kSplitThreshold && lo != hi) {
      scratch_.swap(bucket);  // spawn_rung may grow rungs_, which would move `bucket`
      spawn_rung(scratch_, 0, lo, hi, bucket_end);
      scratch_.clear();
      continue;
    }
    // Copied, not swapped: both vectors keep their capacity, so steady state allocates nothing.
    bottom_.assign(bucket.begin(), bucket.end());
    bucket.clear();
    std::sort(bottom_.begin(), bottom_.end(), kBefore);
    moves_ += bottom_.size();
  }
}

bool LadderQueue::pop_at_most(std::int64_t end_ns, QueueEntry& out) {
  if (end_ns < 0 || !refill(end_ns)) return false;
  out = bottom_[bottom_head_++];
  --size_;
  const std::size_t live = bottom_.size() - bottom_head_;
  if (bottom_head_ >= kBottomCompactAt && live < bottom_head_) {
    bottom_.erase(bottom_.begin(), bottom_.begin() + static_cast<std::ptrdiff_t>(bottom_head_));
    bottom_head_ = 0;
    moves_ += live;
  }
  return true;
}

}  // namespace smartobj::sim::kernel
