#pragma once
// run.outputs.map_video: a top-down video of the map over the run, map.mp4 beside map.png. A frame is kept
// at the first trajectory sample at or after each multiple of run.outputs.map_video_period_s of simulated
// time, and one at the run's end: the robot's true and SLAM poses, the mote estimates with their 3-sigma
// ellipses, the particle clouds (thinned) and the labels as they were then; the paths are the recorded
// trajectories up to that moment. The run keeps no history of its estimates, so the frames keep what they
// draw, and are drawn at the end, all with the view of the whole run: one size, and nothing leaves the picture.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/common/time.hpp"
#include "sim/camera/frame_output.hpp"
#include "sim/cosim/staging_folder.hpp"
#include "sim/output/map_picture.hpp"
#include "sim/output/run_record.hpp"

namespace smartobj::sim::cosim {

struct RunRig;
class MapSnapshots;
class RunRecorder;

class MapAnimation {
 public:
  static constexpr double kFramesPerSecond = 10.0;
  static constexpr std::size_t kMaxParticlesPerCloud = 300;  // enough to show a cloud's shape
  static constexpr int kMaxWidthPx = 1280;                   // the scale is lowered for larger buildings

  // All three must outlive the animation; `period` is the simulated time between frames (> 0).
  MapAnimation(const RunRig& rig, const RunRecorder& recorder, const MapSnapshots& snapshots, core::common::Time period);

  // At every trajectory sample, after the recorder's: keeps a frame when one is due.
  void on_sample();
  // Keeps the run's last moment (unless a frame was just kept), draws every frame into map.mp4 in a
  // staging folder and hands it to the record.
  void finish(output::RunRecord& record);

  std::size_t frames_kept() const { return frames_.size(); }
  std::optional<camera::VideoCodec> video_codec() const { return codec_; }

 private:
  struct Frame {
    core::common::Time time;
    std::size_t samples = 0;    // of the trajectories, up to this moment
    output::MapContent content; // without paths
  };
  void keep();

  const RunRig& rig_;
  const RunRecorder& recorder_;
  const MapSnapshots& snapshots_;
  core::common::Time period_;
  core::common::Time next_due_ = core::common::Time::zero();
  std::vector<Frame> frames_;
  StagingFolder staging_;
  std::optional<camera::VideoCodec> codec_;
};

}  // namespace smartobj::sim::cosim
