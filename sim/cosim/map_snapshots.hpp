#pragma once
// The map as the robot has it at a moment (the paths so far, its mote estimates with their ellipses, the
// particle clouds still alive, the mission's labels), and the pictures of it a run keeps among its files:
// maps/NN_tSSS_tag.png at the mission's milestones and, while particle clouds live during exploration,
// every 20 s (the clouds are gone by the end), at most 12 of those.
#include <cstddef>
#include <string>
#include <vector>

#include "core/common/time.hpp"
#include "sim/output/map_picture.hpp"

namespace smartobj::sim::cosim {

struct RunRig;
class RunRecorder;
class MoteScoring;

class MapSnapshots {
 public:
  // All three must outlive the snapshots; the pictures go to the recorder's record.
  MapSnapshots(const RunRig& rig, RunRecorder& recorder, const MoteScoring& scoring);

  output::MapContent current_map() const;
  // The map now without its paths: the mote estimates, particle clouds and labels, titled with the time.
  output::MapContent current_estimates() const;
  // The odometry, SLAM and true paths, each cut to its first `samples` trajectory samples.
  std::vector<output::PathLayer> paths(std::size_t samples) const;
  // A picture of the map now, tagged (when the scenario asks for map pictures).
  void take(const std::string& tag);
  // At every trajectory sample: a picture of the particle clouds when one is due.
  void on_sample();

 private:
  const RunRig& rig_;
  RunRecorder& recorder_;
  const MoteScoring& scoring_;
  int taken_ = 0;
  core::common::Time last_taken_;
};

}  // namespace smartobj::sim::cosim
