#pragma once
// Hand-driven Radio and Timer for testing the core's protocol logic without the simulator.
#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "core/ports/radio.hpp"
#include "core/ports/timer.hpp"

namespace smartobj::testing {

using core::common::Time;

class FakeTimer final : public core::ports::Timer {
 public:
  Time now() const override { return now_; }
  core::ports::TimerHandle call_in(Time delay, std::function<void()> fn) override {
    const std::uint64_t id = ++next_;
    queue_[{now_ + delay, id}] = std::move(fn);
    return {id};
  }
  void cancel(core::ports::TimerHandle h) override {
    for (auto it = queue_.begin(); it != queue_.end(); ++it)
      if (it->first.second == h.value) {
        queue_.erase(it);
        return;
      }
  }
  // Runs every callback due up to `t` in time order, then sets now to t.
  void advance_to(Time t) {
    while (!queue_.empty() && queue_.begin()->first.first <= t) {
      auto it = queue_.begin();
      now_ = it->first.first;
      auto fn = std::move(it->second);
      queue_.erase(it);
      fn();
    }
    now_ = t;
  }
  void advance(Time dt) { advance_to(now_ + dt); }
  std::size_t pending() const { return queue_.size(); }

 private:
  Time now_;
  std::uint64_t next_ = 0;
  std::map<std::pair<Time, std::uint64_t>, std::function<void()>> queue_;
};

class FakeRadio final : public core::ports::Radio {
 public:
  explicit FakeRadio(std::uint16_t address) : address_(address) {}
  std::uint16_t address() const override { return address_; }
  void send(const core::ports::RadioFrame& f) override { sent.push_back(f); }
  void set_receive_handler(std::function<void(const core::ports::ReceivedFrame&)> h) override { on_receive_ = std::move(h); }
  void set_send_done_handler(std::function<void(core::ports::SendStatus)> h) override { on_send_done_ = std::move(h); }
  void set_power(bool on) override { this->on = on; }

  void deliver(const core::ports::RadioFrame& f, Time t, std::int8_t rssi_register = -20) {
    if (on_receive_) on_receive_(core::ports::ReceivedFrame{f, t, rssi_register, 100});
  }
  void complete(core::ports::SendStatus s = core::ports::SendStatus::kSent) {
    if (on_send_done_) on_send_done_(s);
  }

  std::vector<core::ports::RadioFrame> sent;
  bool on = true;

 private:
  std::uint16_t address_;
  std::function<void(const core::ports::ReceivedFrame&)> on_receive_;
  std::function<void(core::ports::SendStatus)> on_send_done_;
};

}  // namespace smartobj::testing
