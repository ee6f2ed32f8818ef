#include "sim/camera/frame_output.hpp"

#include <filesystem>
#include <stdexcept>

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

VideoRecorder::VideoRecorder(const std::string& path, double fps, cv::Size frame_size) : path_(path), size_(frame_size) {
  if (!(fps > 0.0)) throw std::invalid_argument("video: fps must be > 0");
  std::filesystem::path p(path);
  if (p.extension() == ".mp4" && writer_.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, frame_size, true)) {
    mp4_ = true;
    return;
  }
  path_ = p.replace_extension(".avi").string();
  if (!writer_.open(path_, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, frame_size, true))
    throw std::runtime_error("could not open a video writer for '" + path + "' (nor MJPG fallback '" + path_ + "')");
}

void VideoRecorder::write(const cv::Mat& bgr) {
  if (bgr.size() != size_ || bgr.type() != CV_8UC3) throw std::invalid_argument("video: frame size/type differs from the recorder's");
  writer_.write(bgr);
  ++frames_;
}

}  // namespace smartobj::sim::camera
