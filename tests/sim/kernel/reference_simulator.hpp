#pragma once
// The kernel's semantics written as plainly as possible, as the oracle of the differential tests:
// a std::map keyed by (time, insertion sequence), erase on cancel, periodic tasks re-armed before their
// callback runs. Slow and obviously right; never used outside tests.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "sim/kernel/time.hpp"

namespace smartobj::sim::kernel::testing {

class ReferenceSimulator {
 public:
  using Callback = std::function<void()>;
  using Handle = std::uint64_t;  // the event's sequence number; never reused
  using PeriodicHandle = std::uint64_t;

  Time now() const { return now_; }

  Handle schedule_at(Time when, Callback fn) {
    if (when < now_) throw std::invalid_argument("reference: scheduling into the past");
    const Handle h = next_sequence_++;
    queue_.emplace(Key{when.count_ns(), h}, std::move(fn));
    return h;
  }
  bool cancel(Handle h) {
    for (auto it = queue_.begin(); it != queue_.end(); ++it)
      if (it->first.second == h) {
        queue_.erase(it);
        return true;
      }
    return false;
  }
  bool is_pending(Handle h) const {
    for (const auto& [key, fn] : queue_)
      if (key.second == h) return true;
    return false;
  }

  PeriodicHandle schedule_periodic(Time first, Time period, Callback fn) {
    if (period <= Time::zero() || first < now_) throw std::invalid_argument("reference: bad periodic");
    const PeriodicHandle p = next_periodic_++;
    auto task = std::make_shared<Task>(Task{std::move(fn), first, period, 0, 0});
    periodics_.emplace(p, task);
    arm(p, task);
    return p;
  }
  bool cancel_periodic(PeriodicHandle p) {
    const auto it = periodics_.find(p);
    if (it == periodics_.end()) return false;
    cancel(it->second->next);
    periodics_.erase(it);
    return true;
  }

  void run_until(Time end) {
    stop_ = false;
    while (!stop_ && step(end)) {
    }
    if (!stop_ && end > now_) now_ = end;
  }
  bool run_until(Time end, const std::function<bool()>& done) {
    stop_ = false;
    if (done()) return true;
    while (!stop_ && step(end))
      if (done()) return true;
    if (!stop_ && end > now_) now_ = end;
    return done();
  }
  void run() {
    stop_ = false;
    while (!stop_ && step(Time::max())) {
    }
  }
  void stop() { stop_ = true; }
  std::size_t pending_count() const { return queue_.size(); }

 private:
  using Key = std::pair<std::int64_t, std::uint64_t>;
  struct Task {
    Callback fn;
    Time first;
    Time period;
    std::int64_t fired;
    Handle next;
  };

  void arm(PeriodicHandle p, const std::shared_ptr<Task>& task) {
    task->next = schedule_at(task->first + task->period * task->fired, [this, p, task] {
      ++task->fired;
      arm(p, task);
      Callback fn = task->fn;
      fn();
    });
  }
  bool step(Time end) {
    if (queue_.empty() || queue_.begin()->first.first > end.count_ns()) return false;
    auto node = queue_.extract(queue_.begin());
    now_ = Time::ns(node.key().first);
    node.mapped()();
    return true;
  }

  std::map<Key, Callback> queue_;
  std::map<PeriodicHandle, std::shared_ptr<Task>> periodics_;
  Time now_ = Time::zero();
  std::uint64_t next_sequence_ = 0;
  std::uint64_t next_periodic_ = 0;
  bool stop_ = false;
};

}  // namespace smartobj::sim::kernel::testing
