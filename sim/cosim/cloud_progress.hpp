#pragma once
// Says how a run's descriptor clouds were got: each cloud that had to be built (seconds to minutes each) as it
// is done, then a total, so the wait of a first run, before its cache is filled, is visible and timed.
#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

#include "sim/cosim/descriptor_store.hpp"

namespace smartobj::sim::cosim {

class CloudProgress {
 public:
  // `out` null: silent. `clouds`: how many the run needs (its smart objects, when it has a mission).
  CloudProgress(std::ostream* out, std::size_t clouds) : out_(out), clouds_(clouds) {}

  // Times one cloud's fetch; reports it when it was built rather than read from the cache. Safe to call from
  // several threads at once (the clouds are fetched in parallel).
  template <class Fetch>
  StoredBlocks fetch(const std::string& object, Fetch&& get) {
    const auto start = std::chrono::steady_clock::now();
    StoredBlocks got = get();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (!got.from_cache) report_built(object, got, seconds, start);
    return got;
  }

  // How many clouds the run needs after all (objects that share a cloud are fetched once).
  void set_clouds(std::size_t clouds) {
    const std::lock_guard<std::mutex> lock(mutex_);
    clouds_ = clouds;
  }

  // The total, when anything was built.
  void finish() const;

 private:
  void report_built(const std::string& object, const StoredBlocks& got, double seconds,
                    std::chrono::steady_clock::time_point start);

  std::mutex mutex_;
  std::ostream* out_;
  std::size_t clouds_;
  std::size_t done_ = 0;
  std::size_t built_ = 0;
  // From the first built cloud's start to the last one's end: the wall time the builds took together.
  std::chrono::steady_clock::time_point first_start_, last_end_;
  std::string cache_file_;
};

}  // namespace smartobj::sim::cosim
