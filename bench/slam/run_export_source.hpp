#pragma once
// The replay log a `smartobj run` of a scenario exports (replay.csv of its run directory), whole: odometry,
// packets, the floor compass's headings, the camera's fixes and exclusions, ground truth and the meta rows of
// the run's own filter settings. What a user of the program gets and can hand to `smartobj replay`, or to
// another SLAM package. Unlike CoSimSource, the run is not altered (its robot localises and steers as the
// scenario says) except by `adjust`, and nothing is dropped: a benchmark that wants range-only data removes
// the rest itself (keep_ranges_only below).
#include <functional>
#include <memory>
#include <string>

#include "bench/slam/slam_data_source.hpp"

namespace smartobj::sim::scenario {
struct Scenario;
}

namespace smartobj::bench::slam {

class RunExportSource final : public SlamDataSource {
 public:
  using Adjust = std::function<void(sim::scenario::Scenario&)>;
  // Loads the scenario now (throws the loader's error if it is invalid), then applies `adjust` (may be empty):
  // e.g. a ranging radio and the filter's sensor kind.
  RunExportSource(std::string name, const std::string& scenario_path, const Adjust& adjust = {});
  ~RunExportSource() override;
  std::string name() const override { return name_; }
  core::slam::EnvironmentBounds bounds() const override;
  core::slam::MotionNoise odometry_noise() const override;
  bool fits_quick_mode() const override { return false; }
  // sigma_db <= 0 keeps the scenario's shadowing; otherwise the channel's and the filter's sigma are set to it.
  core::slam::ReplayLog generate(std::uint64_t seed, double sigma_db) const override;

 private:
  std::string name_;
  std::unique_ptr<sim::scenario::Scenario> scenario_;
};

// Drops what is not odometry or a packet (camera fixes, exclusions, compass headings): what a range-only SLAM
// package can use.
void keep_ranges_only(core::slam::ReplayLog& log);

}  // namespace smartobj::bench::slam
