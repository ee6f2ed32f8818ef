#include "sim/camera/frame_output.hpp"

#include <filesystem>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace smartobj::sim::camera {

void save_png(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = !image.empty() && cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("could not write image '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("could not write image '" + path + "' (missing directory or no permission?)");
}

const char* codec_name(VideoCodec codec) {
  switch (codec) {
    case VideoCodec::kH264: return "H.264";
    case VideoCodec::kMpeg4: return "MPEG-4 Part 2 (mp4v)";
    case VideoCodec::kMjpeg: return "Motion-JPEG";
  }
  return "?";
}

int codec_fourcc(VideoCodec codec) {
  switch (codec) {
    case VideoCodec::kH264: return cv::VideoWriter::fourcc('a', 'v', 'c', '1');
    case VideoCodec::kMpeg4: return cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    case VideoCodec::kMjpeg: return cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  }
  return 0;
}

VideoRecorder::VideoRecorder(const std::string& path, double fps, cv::Size frame_size)
    : path_(path), size_(frame_size), encoded_size_(frame_size.width + frame_size.width % 2, frame_size.height + frame_size.height % 2) {
  if (!(fps > 0.0)) throw std::invalid_argument("video: fps must be > 0");
  std::filesystem::path p(path);
  if (p.extension() == ".mp4")
    for (const VideoCodec c : {VideoCodec::kH264, VideoCodec::kMpeg4})
      if (writer_.open(path, cv::CAP_FFMPEG, codec_fourcc(c), fps, encoded_size_, true)) {
        codec_ = c;
        return;
      }
  codec_ = VideoCodec::kMjpeg;
  path_ = p.replace_extension(".avi").string();
  if (!writer_.open(path_, codec_fourcc(codec_), fps, encoded_size_, true))
    throw std::runtime_error("could not open a video writer for '" + path + "' (nor MJPG fallback '" + path_ + "')");
}

void VideoRecorder::write(const cv::Mat& bgr) {
  if (bgr.size() != size_ || bgr.type() != CV_8UC3) throw std::invalid_argument("video: frame size/type differs from the recorder's");
  if (encoded_size_ == size_) writer_.write(bgr);
  else {
    cv::Mat padded;
    cv::copyMakeBorder(bgr, padded, 0, encoded_size_.height - size_.height, 0, encoded_size_.width - size_.width,
                       cv::BORDER_REPLICATE);
    writer_.write(padded);
  }
  ++frames_;
}

std::string codec_fallback_notice(const std::vector<std::pair<std::string, VideoCodec>>& videos) {
  std::string written;
  for (const auto& [name, codec] : videos)
    if (codec != VideoCodec::kH264) written += (written.empty() ? "" : ", ") + name + " as " + codec_name(codec);
  if (written.empty()) return "";
  return "note: this system's OpenCV/FFmpeg has no H.264 encoder (libx264); wrote " + written +
         ", which web browsers do not play";
}

}  // namespace smartobj::sim::camera
