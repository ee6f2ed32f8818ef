#pragma once
// The image sensor: sums linear irradiance over sub-frames, then exposes, adds shot and read noise,
// applies gain, gamma-encodes and quantises to 8 bits.
#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "sim/camera/camera_config.hpp"

namespace smartobj::sim::camera {

class SensorModel {
 public:
  explicit SensorModel(const SensorConfig& config);

  // Starts a frame of the given size; nothing is allocated after the first frame.
  void begin(cv::Size size, int expected_subframes);
  // Adds one rendered sub-frame (BGRA CV_8UC4, gamma-encoded) in linear light. When a single sub-frame
  // is expected it is only referenced (a sharp frame needs no accumulator pass), so it must then stay
  // unchanged until develop(); otherwise it is folded in at once and may be overwritten.
  void add(const cv::Mat& bgra);
  int subframe_count() const { return count_; }
  // The sum of the sub-frames so far, for a geometric remap (distortion) before develop().
  cv::Mat& accumulator();

  // exposure_scale: scene brightness x exposure / reference exposure (1 = nominal). The noise is a pure
  // function of noise_seed: rows are cut into fixed blocks, each with its own stream, so the result does
  // not depend on how many threads develop it.
  void develop(double exposure_scale, double gain, std::uint64_t noise_seed, cv::Mat& out_bgr) const;

 private:
  SensorConfig config_;
  std::array<float, 256> to_linear_{};
  static constexpr int kNormalTableSize = 4096;  // 12-bit inverse-CDF table of the standard normal
  std::vector<std::uint8_t> to_gamma_;  // 16-bit linear code -> 8-bit output
  std::vector<float> normal_table_;
  void linearise_row(const cv::Mat& bgra, int y, float* out, bool accumulate) const;
  void fold(const cv::Mat& bgra, bool accumulate);

  cv::Mat acc_;
  cv::Mat single_;  // the only sub-frame so far, not yet folded into acc_
  int count_ = 0;
  int expected_ = 1;
};

}  // namespace smartobj::sim::camera
