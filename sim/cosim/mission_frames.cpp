#include "sim/cosim/mission_frames.hpp"

#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "sim/output/picture_encoding.hpp"
#include "sim/output/picture_text.hpp"

namespace smartobj::sim::cosim {

namespace fs = std::filesystem;

cv::Mat draw_recognition(const cv::Mat& frame, const core::vision::Recognition& r, const std::string& caption) {
  cv::Mat img;
  if (frame.channels() == 1) cv::cvtColor(frame, img, cv::COLOR_GRAY2BGR);
  else img = frame.clone();
  const cv::Scalar colour = r.present ? cv::Scalar(40, 220, 40) : cv::Scalar(40, 40, 230);
  for (const auto& p : r.inlier_points) cv::circle(img, p, 4, colour, 1, cv::LINE_AA);
  if (r.present) cv::rectangle(img, r.box, colour, 2, cv::LINE_AA);
  output::draw_caption_band(img, caption);
  return img;
}

MissionFrames::MissionFrames(bool frames, bool video, double frame_rate_hz)
    : frames_(frames), video_(video), fps_(frame_rate_hz) {}

void MissionFrames::on_recognition(const core::ports::CameraFrame& frame, const core::vision::Recognition& r,
                                   std::uint16_t mote, const std::string& name, const std::string& phase,
                                   output::RunRecord& record) {
  if (!r.present) return;
  const std::string key = "mote" + std::to_string(mote) + "_" + phase;
  if (!drawn_.insert(key).second) return;
  char caption[160];
  std::snprintf(caption, sizeof caption, "t=%.2f s  mote %u '%s' (%s): %d inliers of %d, %.2f m, bearing %.1f deg",
                frame.exposure_end.seconds(), static_cast<unsigned>(mote), name.c_str(), phase.c_str(), r.inliers,
                r.correspondences, r.distance_m, r.bearing_rad * 180.0 / 3.14159265358979);
  const std::vector<std::uint8_t> jpeg = output::encode_frame_jpeg(draw_recognition(frame.pixels(), r, caption));
  record.extra_files["recognitions/" + key + ".jpg"] = std::string(jpeg.begin(), jpeg.end());
}

void MissionFrames::on_captured(const camera::CapturedFrame& f) {
  if (!frames_ && !video_) return;
  const cv::Mat& img = f.frame.pixels();
  if (frames_) {
    char name[64];
    std::snprintf(name, sizeof name, "frames/%06d_t%010.3f.png", captured_, f.frame.exposure_end.seconds());
    const fs::path file = staging_.path() / ("frame" + std::to_string(captured_) + ".png");
    camera::save_png(file.string(), img);
    staged_[name] = file;
  }
  if (video_) {
    if (!recorder_) recorder_ = std::make_unique<camera::VideoRecorder>((staging_.path() / "camera.mp4").string(), fps_, img.size());
    cv::Mat bgr = img;
    if (img.channels() == 1) cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR);
    recorder_->write(bgr);
  }
  ++captured_;
}

void MissionFrames::finish(output::RunRecord& record) {
  if (recorder_) {
    const fs::path path = recorder_->path();
    codec_ = recorder_->codec();
    recorder_.reset();  // closes the file
    record.staged_files[path.filename().string()] = path;
  }
  for (const auto& [name, file] : staged_) record.staged_files[name] = file;
}

}  // namespace smartobj::sim::cosim
