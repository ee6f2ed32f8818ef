#pragma once
// Writing frames out: single PNGs and a video of a run.
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>

namespace smartobj::sim::camera {

// Throws std::runtime_error naming the path if the image cannot be written.
void save_png(const std::string& path, const cv::Mat& image);

// What a video is encoded with, best first: H.264 plays in browsers, MPEG-4 Part 2 in most desktop players.
enum class VideoCodec { kH264, kMpeg4, kMjpeg };
const char* codec_name(VideoCodec codec);  // "H.264", "MPEG-4 Part 2 (mp4v)", "Motion-JPEG"
int codec_fourcc(VideoCodec codec);        // the tag in the file: 'avc1', 'mp4v', 'MJPG'

// A video of a run. For an .mp4 path it asks OpenCV's FFmpeg backend for H.264 (Debian's libavcodec has
// libx264: byte-identical output for identical frames on one machine, but x264 takes its thread count from
// the CPUs the process may use, and another count gives other bytes), then MPEG-4 Part 2; if neither encoder
// is there it falls back to Motion-JPEG in an .avi beside it. codec() and path() say which it got.
// Frames of an odd width or height are padded by one row or column of their edge: the FFmpeg backend would
// crop them to even (4:2:0 chroma).
class VideoRecorder {
 public:
  VideoRecorder(const std::string& path, double fps, cv::Size frame_size);
  void write(const cv::Mat& bgr);  // throws std::invalid_argument if the frame has another size/type
  const std::string& path() const { return path_; }
  VideoCodec codec() const { return codec_; }
  bool is_mp4() const { return codec_ != VideoCodec::kMjpeg; }
  int frames_written() const { return frames_; }

 private:
  cv::VideoWriter writer_;
  std::string path_;
  cv::Size size_;
  cv::Size encoded_size_;
  VideoCodec codec_ = VideoCodec::kH264;
  int frames_ = 0;
};

// One line for a run whose videos (by file name) did not get H.264, saying what they are instead and that
// browsers will not play them; empty when every one is H.264.
std::string codec_fallback_notice(const std::vector<std::pair<std::string, VideoCodec>>& videos);

}  // namespace smartobj::sim::camera
