#pragma once
// The camera's side of a mission run's outputs:
//  - recognitions/ (JPEG): the frames where the robot found its target, with the matched keypoints, the object's
//    predicted extent and the verdict drawn on them (like the paper's Fig. 3), one per target and phase;
//  - frames/ (run.outputs.frames) and camera.mp4 or .avi (run.outputs.video): every frame the camera took.
// Frame files and the video are written to a staging folder as the run goes (they would not fit in memory)
// and moved into the run directory with the rest.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include <opencv2/core.hpp>

#include "core/ports/camera.hpp"
#include "core/vision/recogniser.hpp"
#include "sim/camera/frame_output.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/cosim/staging_folder.hpp"
#include "sim/output/run_record.hpp"

namespace smartobj::sim::cosim {

// The frame with the recognition drawn on it: inlier keypoints, the object's box and a caption wrapped to
// the frame's width.
cv::Mat draw_recognition(const cv::Mat& frame, const core::vision::Recognition& r, const std::string& caption);

class MissionFrames {
 public:
  MissionFrames(bool frames, bool video, double frame_rate_hz);

  // A frame the recogniser examined while looking for `mote` in `phase` ("scan", "refine").
  void on_recognition(const core::ports::CameraFrame& frame, const core::vision::Recognition& r, std::uint16_t mote,
                      const std::string& name, const std::string& phase, output::RunRecord& record);
  // Every captured frame (camera truth sink).
  void on_captured(const camera::CapturedFrame& f);
  // Hands the staged frames and video to the record.
  void finish(output::RunRecord& record);
  // The video's codec, once finish() has closed it (none without a video).
  std::optional<camera::VideoCodec> video_codec() const { return codec_; }

 private:
  bool frames_;
  bool video_;
  double fps_;
  StagingFolder staging_;  // removed with whatever was not moved out of it
  std::unique_ptr<camera::VideoRecorder> recorder_;
  std::map<std::string, std::filesystem::path> staged_;
  std::set<std::string> drawn_;  // "mote/phase" already saved
  int captured_ = 0;
  std::optional<camera::VideoCodec> codec_;
};

}  // namespace smartobj::sim::cosim
