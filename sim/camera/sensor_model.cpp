#include "sim/camera/sensor_model.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "core/common/normal_quantile.hpp"
#include "core/common/rng.hpp"

namespace smartobj::sim::camera {
namespace {

constexpr int kNoiseBlocks = 32;  // fixed row blocks: the noise must not depend on the thread count
constexpr int kGammaCodes = 65536;

// One row: electrons, noise, gain, clamp and round to a 16-bit linear code. A free function of plain
// values and restrict pointers, with value selects instead of std::min/max (which return references),
// so that it vectorises (with -fno-trapping-math -fno-math-errno, set for this file in CMake: neither
// changes a result). The AVX2 clone gives bit-identical results: no FMA, no reassociation.
__attribute__((target_clones("avx2", "default"))) void expose_row(const float* __restrict a, const float* __restrict n, std::int32_t* __restrict c, int count,
                float to_e, float full_well, float read_var, float to_code) {
  constexpr float kTop = static_cast<float>(kGammaCodes - 1);
  for (int i = 0; i < count; ++i) {
    const float raw = a[i] * to_e;
    const float e = raw < full_well ? raw : full_well;                       // the well saturates
    const float v = (e + std::sqrt(e + read_var) * n[i]) * to_code;        // shot (Poisson ~ Gaussian) + read
    const float lo = v > 0.0f ? v : 0.0f;
    c[i] = static_cast<std::int32_t>((lo < kTop ? lo : kTop) + 0.5f);
  }
}

}  // namespace

SensorModel::SensorModel(const SensorConfig& config)
    : config_(config), to_gamma_(kGammaCodes), normal_table_(kNormalTableSize) {
  // Inverse-CDF table at bin centres: a 12-bit uniform becomes a normal deviate (to +-3.5 sigma), so one
  // 64-bit draw of the stream gives five deviates. Per-pixel noise needs the variance right, not the
  // far tails, and the random stream was the bottleneck of a frame.
  for (int i = 0; i < kNormalTableSize; ++i)
    normal_table_[i] = static_cast<float>(core::common::normal_quantile((i + 0.5) / kNormalTableSize));
  for (int v = 0; v < 256; ++v) to_linear_[v] = static_cast<float>(std::pow(v / 255.0, config.gamma));
  for (int c = 0; c < kGammaCodes; ++c)
    to_gamma_[c] = static_cast<std::uint8_t>(std::lround(255.0 * std::pow(c / (kGammaCodes - 1.0), 1.0 / config.gamma)));
}

void SensorModel::begin(cv::Size size, int expected_subframes) {
  acc_.create(size, CV_32FC3);
  single_ = cv::Mat();
  count_ = 0;
  expected_ = expected_subframes;
}

void SensorModel::linearise_row(const cv::Mat& bgra, int y, float* d, bool accumulate) const {
  const std::uint8_t* s = bgra.ptr<std::uint8_t>(y);
  if (accumulate)
    for (int x = 0; x < bgra.cols; ++x, s += 4, d += 3)
      d[0] += to_linear_[s[0]], d[1] += to_linear_[s[1]], d[2] += to_linear_[s[2]];
  else
    for (int x = 0; x < bgra.cols; ++x, s += 4, d += 3)
      d[0] = to_linear_[s[0]], d[1] = to_linear_[s[1]], d[2] = to_linear_[s[2]];
}

void SensorModel::fold(const cv::Mat& bgra, bool accumulate) {
  cv::parallel_for_(cv::Range(0, bgra.rows), [&](const cv::Range& r) {
    for (int y = r.start; y < r.end; ++y) linearise_row(bgra, y, acc_.ptr<float>(y), accumulate);
  });
}

void SensorModel::add(const cv::Mat& bgra) {
  CV_Assert(bgra.type() == CV_8UC4 && bgra.size() == acc_.size());
  // A sharp frame is developed straight from the rendered buffer: no accumulator pass at all.
  if (count_ == 0 && expected_ == 1) {
    single_ = bgra;
  } else {
    if (!single_.empty()) fold(single_, false), single_ = cv::Mat();
    fold(bgra, count_ > 0);
  }
  ++count_;
}

cv::Mat& SensorModel::accumulator() {
  if (!single_.empty()) fold(single_, false), single_ = cv::Mat();
  return acc_;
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
    std::vector<float> noise(static_cast<std::size_t>(cols3), 0.0f);
    std::vector<std::int32_t> codes(static_cast<std::size_t>(cols3));
    std::vector<float> linear(single_.empty() ? 0 : static_cast<std::size_t>(cols3));
    for (int b = blocks.start; b < blocks.end; ++b) {
      core::common::Rng rng(noise_seed ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(b + 1)));
      const int y0 = rows * b / kNoiseBlocks, y1 = rows * (b + 1) / kNoiseBlocks;
      for (int y = y0; y < y1; ++y) {
        // Three passes per row so the middle one vectorises: deviates (serial stream), arithmetic, lookup.
        if (noisy)
          for (int i = 0; i < cols3;) {
            std::uint64_t u = rng.next_u64();
            for (int k = 0; k < 5 && i < cols3; ++k, ++i, u >>= 12) noise[i] = normal_table_[u & (kNormalTableSize - 1)];
          }
        const float* a = acc_.ptr<float>(y);
        if (!single_.empty()) linearise_row(single_, y, linear.data(), false), a = linear.data();
        const float* n = noise.data();
        std::int32_t* c = codes.data();
        expose_row(a, n, c, cols3, to_e, full_well, read_var, to_code);
        std::uint8_t* o = out.ptr<std::uint8_t>(y);
        for (int i = 0; i < cols3; ++i) o[i] = to_gamma_[static_cast<std::size_t>(c[i])];
      }
    }
  });
}

}  // namespace smartobj::sim::camera
