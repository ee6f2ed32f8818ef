#pragma once
// A first-in first-out window that holds a fixed number of packets' worth of information rather than a
// fixed number of packets: a packet whose noise variance is inflated k-fold (correlated shadowing) counts
// 1/k. The particle filter's history, the innovation monitor and the re-initialisation buffer all forget
// this way, so that a run of weak, correlated packets does not push out the evidence of a few strong ones.
#include <cstddef>
#include <deque>
#include <utility>

namespace smartobj::core::slam {

template <class T>
class InformationWindow {
 public:
  InformationWindow() = default;
  explicit InformationWindow(double capacity) : capacity_(capacity) {}

  // Adds an item worth `worth` packets, then drops the oldest while the rest still fill the capacity
  // (the newest item always stays).
  void push(T item, double worth) {
    items_.push_back(std::move(item));
    worths_.push_back(worth);
    worth_ += worth;
    while (items_.size() > 1 && worth_ - worths_.front() >= capacity_) {
      worth_ -= worths_.front();
      items_.pop_front();
      worths_.pop_front();
    }
  }
  void clear() {
    items_.clear();
    worths_.clear();
    worth_ = 0.0;
  }

  double worth() const { return worth_; }  // packets' worth held now
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }

 private:
  double capacity_ = 0.0;
  std::deque<T> items_;
  std::deque<double> worths_;
  double worth_ = 0.0;
};

}  // namespace smartobj::core::slam
