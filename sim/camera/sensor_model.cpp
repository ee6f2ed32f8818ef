#include "sim/camera/sensor_model.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "core/common/rng.hpp"

namespace smartobj::sim::camera {
namespace {

constexpr int kNoiseBlocks = 32;  // fixed row blocks: the noise must not depend on the thread count
constexpr int kGammaCodes = 65536;

// Four 16-bit uniforms from one 64-bit draw, summed (Irwin-Hall): a unit-variance, near-Gaussian
// deviate (tails cut at +-3.46 sigma) for a quarter of the cost of the polar method. Sensor noise
// needs its variance right, not its far tails.
inline float fast_normal(core::common::Rng& rng) {
  const std::uint64_t u = rng.next_u64();
  const auto sum = static_cast<std::int64_t>((u & 0xFFFF) + ((u >> 16) & 0xFFFF) + ((u >> 32) & 0xFFFF) + (u >> 48));
  constexpr double kMean = 2.0 * 65535.0, kStd = 37837.23;  // 4 x 65536^2/12, square-rooted
  return static_cast<float>((static_cast<double>(sum) - kMean) / kStd);
}

}  // namespace

SensorModel::SensorModel(const SensorConfig& config) : config_(config), to_gamma_(kGammaCodes) {
  for (int v = 0; v < 256; ++v) to_linear_[v] = static_cast<float>(std::pow(v / 255.0, config.gamma));
  for (int c = 0; c < kGammaCodes; ++c)
    to_gamma_[c] = static_cast<std::uint8_t>(std::lround(255.0 * std::pow(c / (kGammaCodes - 1.0), 1.0 / config.gamma)));
}

void SensorModel::begin(cv::Size size) {
  acc_.create(size, CV_32FC3);
  acc_.setTo(cv::Scalar::all(0));
  count_ = 0;
}

void SensorModel::add(const cv::Mat& bgra) {
  CV_Assert(bgra.type() == CV_8UC4 && bgra.size() == acc_.size());
  for (int y = 0; y < bgra.rows; ++y) {
    const std::uint8_t* s = bgra.ptr<std::uint8_t>(y);
    float* d = acc_.ptr<float>(y);
    for (int x = 0; x < bgra.cols; ++x, s += 4, d += 3) {
      d[0] += to_linear_[s[0]];
      d[1] += to_linear_[s[1]];
      d[2] += to_linear_[s[2]];
    }
  }
  ++count_;
}

void SensorModel::develop(double exposure_scale, double gain, std::uint64_t noise_seed, cv::Mat& out) const {
  out.create(acc_.size(), CV_8UC3);
  const float full_well = static_cast<float>(config_.full_well_e);
  // electrons per unit of summed linear value, and output code per electron
  const float to_e = static_cast<float>(exposure_scale * config_.full_well_e / std::max(count_, 1));
  const float to_code = static_cast<float>(gain / config_.full_well_e * (kGammaCodes - 1));
  const float read_var = static_cast<float>(config_.read_noise_e * config_.read_noise_e);
  const bool noisy = config_.noise;
  const int rows = acc_.rows, cols3 = acc_.cols * 3;
  cv::parallel_for_(cv::Range(0, kNoiseBlocks), [&](const cv::Range& blocks) {
    for (int b = blocks.start; b < blocks.end; ++b) {
      core::common::Rng rng(noise_seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(b + 1)));
      const int y0 = rows * b / kNoiseBlocks, y1 = rows * (b + 1) / kNoiseBlocks;
      for (int y = y0; y < y1; ++y) {
        const float* a = acc_.ptr<float>(y);
        std::uint8_t* o = out.ptr<std::uint8_t>(y);
        for (int i = 0; i < cols3; ++i) {
          float e = std::min(a[i] * to_e, full_well);  // the well saturates
          if (noisy) e += std::sqrt(e + read_var) * fast_normal(rng);  // shot (Poisson ~ Gaussian) + read
          const float code = std::clamp(e * to_code, 0.0f, static_cast<float>(kGammaCodes - 1));
          o[i] = to_gamma_[static_cast<std::size_t>(code + 0.5f)];
        }
      }
    }
  });
}

}  // namespace smartobj::sim::camera
