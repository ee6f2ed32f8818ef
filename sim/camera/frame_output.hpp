#pragma once
// Writing frames out: single PNGs and a video of a run.
#include <string>

#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>

namespace smartobj::sim::camera {

// Throws std::runtime_error naming the path if the image cannot be written.
void save_png(const std::string& path, const cv::Mat& image);

// A video of a run. Asks OpenCV for MPEG-4 in an .mp4 file (Debian's OpenCV has FFmpeg); if no such
// encoder is available it falls back to Motion-JPEG in an .avi beside it, and path() says which.
class VideoRecorder {
 public:
  VideoRecorder(const std::string& path, double fps, cv::Size frame_size);
  void write(const cv::Mat& bgr);  // throws std::invalid_argument if the frame has another size/type
  const std::string& path() const { return path_; }
  bool is_mp4() const { return mp4_; }
  int frames_written() const { return frames_; }

 private:
  cv::VideoWriter writer_;
  std::string path_;
  cv::Size size_;
  bool mp4_ = false;
  int frames_ = 0;
};

}  // namespace smartobj::sim::camera
