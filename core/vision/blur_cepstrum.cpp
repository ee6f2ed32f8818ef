#include "core/vision/blur_cepstrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace smartobj::core::vision {
namespace {


double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Offset of a parabola's extremum through (-1, l), (0, m), (1, r), within [-0.5, 0.5].
double parabolic(double l, double m, double r) {
  const double den = l - 2 * m + r;
  return std::abs(den) > 1e-12 ? std::clamp(0.5 * (l - r) / den, -0.5, 0.5) : 0.0;
}

// Separable Hann taper: w(y, x) = a(x) a(y) / 4, rounded once to float.
cv::Mat hann(int n) {
  std::vector<double> a(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i)] = 1 - std::cos(2 * std::numbers::pi * (i + 0.5) / n);
  cv::Mat w(n, n, CV_32F);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      w.at<float>(y, x) = static_cast<float>(0.25 * a[static_cast<std::size_t>(x)] * a[static_cast<std::size_t>(y)]);
  return w;
}

// Reflect-101 index (OpenCV's default border): -1 -> 1, n -> n - 2.
int reflect101(int i, int n) { return i < 0 ? -i : (i >= n ? 2 * n - 2 - i : i); }

// Mean squared central difference (x and y, halved) of the n x n window at (x0, y0); pixels outside
// the window are read from the image around it, as a filter on a sub-matrix does.
double window_gradient_energy(const cv::Mat& img32, int x0, int y0, int n) {
  double sx = 0, sy = 0;
  for (int y = y0; y < y0 + n; ++y) {
    const float* up = img32.ptr<float>(reflect101(y - 1, img32.rows));
    const float* row = img32.ptr<float>(y);
    const float* down = img32.ptr<float>(reflect101(y + 1, img32.rows));
    for (int x = x0; x < x0 + n; ++x) {
      // Sobel with ksize 1 is twice the central difference: the factor 0.25 below undoes it.
      const float gx = row[reflect101(x + 1, img32.cols)] - row[reflect101(x - 1, img32.cols)];
      const float gy = down[x] - up[x];
      sx += static_cast<double>(gx * gx);
      sy += static_cast<double>(gy * gy);
    }
  }
  const double area = static_cast<double>(n) * n;
  return 0.25 * (sx / area + sy / area);
}

}  // namespace

cv::Mat mean_power_spectrum(const cv::Mat& img32, const CepstrumConfig& c, int& windows) {
  CV_Assert(img32.type() == CV_32F && c.window_px >= 16 && c.stride_px > 0);
  const int n = c.window_px;
  windows = 0;
  if (img32.cols < n || img32.rows < n) return {};
  const cv::Mat w = hann(n);
  // Buffers reused by every window: one DFT per window and no allocation inside the loop.
  cv::Mat sum = cv::Mat::zeros(n, n, CV_32F), tile(n, n, CV_32F), spec(n, n, CV_32FC2);
  // Windows centred in the image: the margins left over are split evenly.
  const int x0 = ((img32.cols - n) % c.stride_px) / 2, y0 = ((img32.rows - n) % c.stride_px) / 2;
  for (int y = y0; y + n <= img32.rows; y += c.stride_px)
    for (int x = x0; x + n <= img32.cols; x += c.stride_px) {
      if (window_gradient_energy(img32, x, y, n) < c.min_texture) continue;
      const cv::Mat roi = img32(cv::Rect(x, y, n, n));
      const float mean = static_cast<float>(cv::mean(roi)[0]);
      for (int r = 0; r < n; ++r) {
        const float* in = roi.ptr<float>(r);
        const float* taper = w.ptr<float>(r);
        float* out = tile.ptr<float>(r);
        for (int k = 0; k < n; ++k) out[k] = (in[k] - mean) * taper[k];
      }
      cv::dft(tile, spec, cv::DFT_COMPLEX_OUTPUT);
      for (int r = 0; r < n; ++r) {
        const cv::Vec2f* f = spec.ptr<cv::Vec2f>(r);
        float* acc = sum.ptr<float>(r);
        for (int k = 0; k < n; ++k) acc[k] += f[k][0] * f[k][0] + f[k][1] * f[k][1];
      }
      ++windows;
    }
  if (windows == 0) return {};
  return sum / windows;
}

cv::Mat polar_cepstrum(const cv::Mat& power, const CepstrumConfig& c) {
  CV_Assert(power.type() == CV_32F && power.rows == power.cols && c.max_radius < power.cols / 2);
  const int n = power.cols;
  cv::Mat logp;
  // A floor far below the signal keeps exact zeros finite without filling the blur's zero lines.
  cv::log(power + 1e-6 * cv::mean(power)[0], logp);
  cv::Mat spec, planes[2];
  cv::dft(logp, spec, cv::DFT_COMPLEX_OUTPUT);  // log P is real and even: its transform is real
  cv::split(spec, planes);
  const cv::Mat& cep = planes[0];
  cv::Mat polar(c.max_radius + 1, c.angles, CV_32F);
  for (int r = 0; r <= c.max_radius; ++r)
    for (int a = 0; a < c.angles; ++a) {
      const double th = std::numbers::pi * a / c.angles;
      const double x = r * std::cos(th), y = r * std::sin(th);
      const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
      const double fx = x - xi, fy = y - yi;
      auto at = [&](int yy, int xx) { return static_cast<double>(cep.at<float>(((yy % n) + n) % n, ((xx % n) + n) % n)); };
      const double v = (1 - fy) * ((1 - fx) * at(yi, xi) + fx * at(yi, xi + 1)) + fy * ((1 - fx) * at(yi + 1, xi) + fx * at(yi + 1, xi + 1));
      polar.at<float>(r, a) = static_cast<float>(v / (static_cast<double>(n) * n));
    }
  return polar;
}

CepstrumReading read_cepstrum(const cv::Mat& polar, const CepstrumConfig& c, const std::vector<bool>& line_axes) {
  CV_Assert(polar.type() == CV_32F && polar.cols == c.angles);
  CV_Assert(line_axes.empty() || static_cast<int>(line_axes.size()) == c.angles);
  const int rows = polar.rows, na = polar.cols;
  std::vector<double> med(static_cast<std::size_t>(rows)), spread(static_cast<std::size_t>(rows));
  std::vector<double> row(static_cast<std::size_t>(na)), dev(static_cast<std::size_t>(na));
  for (int r = 0; r < rows; ++r) {
    for (int a = 0; a < na; ++a) row[static_cast<std::size_t>(a)] = polar.at<float>(r, a);
    med[static_cast<std::size_t>(r)] = median_of(row);
    for (int a = 0; a < na; ++a) dev[static_cast<std::size_t>(a)] = std::abs(row[static_cast<std::size_t>(a)] - med[static_cast<std::size_t>(r)]);
    spread[static_cast<std::size_t>(r)] = 1.4826 * median_of(dev);
  }
  // Near the origin the spread over directions is large (the envelope's own anisotropy); far out it
  // is estimation noise, the floor under every radius's scale.
  const double floor = std::max(1e-12, median_of(std::vector<double>(spread.begin() + rows / 2, spread.end())));
  auto z = [&](int r, int a) {
    const auto i = static_cast<std::size_t>(r);
    return (med[i] - polar.at<float>(r, ((a % na) + na) % na)) / std::max(spread[i], floor);
  };
  CepstrumReading out;
  int best_r = c.min_radius, best_a = 0;
  out.line_score = -1e300;
  for (int r = c.min_radius; r < rows; ++r)
    for (int a = 0; a < na; ++a) {
      if (!line_axes.empty() && !line_axes[static_cast<std::size_t>(a)]) continue;
      double s = z(r, a);
      if (2 * r < rows) s += 0.5 * std::max(0.0, z(2 * r, a));  // the box's second harmonic (-1/2)
      if (s > out.line_score) {
        out.line_score = s;
        best_r = r;
        best_a = a;
      }
    }
  // The comb's fundamental, not its harmonic: a peak on the same axis at half the radius that is at
  // least half as deep is the blur (its 2L term is -1/2 of its L term).
  if (const int half = (best_r + 1) / 2; half >= c.min_radius) {
    for (int h = std::max(c.min_radius, half - 1); h <= half + 1 && h < best_r; ++h)
      if (z(h, best_a) >= 0.5 * z(best_r, best_a)) {
        best_r = h;
        break;
      }
  }
  const double dr = best_r + 1 < rows ? parabolic(-z(best_r - 1, best_a), -z(best_r, best_a), -z(best_r + 1, best_a)) : 0.0;
  const double da = parabolic(-z(best_r, best_a - 1), -z(best_r, best_a), -z(best_r, best_a + 1));
  out.line_radius = best_r + dr;
  out.line_angle = std::fmod(std::numbers::pi * (best_a + da) / na + std::numbers::pi, std::numbers::pi);

  // A ring lowers the median over directions (a single line does not): its local minimum.
  const double tail = [&] {
    double m = 0, s = 0;
    const int n = rows - rows / 2;
    for (int r = rows / 2; r < rows; ++r) m += med[static_cast<std::size_t>(r)] / n;
    for (int r = rows / 2; r < rows; ++r) s += (med[static_cast<std::size_t>(r)] - m) * (med[static_cast<std::size_t>(r)] - m) / n;
    return std::max(std::sqrt(s), 1e-12);
  }();
  out.ring_score = -1e300;
  int ring = c.min_radius;
  for (int r = c.min_radius; r + 1 < rows; ++r) {
    const auto i = static_cast<std::size_t>(r);
    const double s = (std::min(med[i - 1], med[i + 1]) - med[i]) / tail;
    if (s > out.ring_score) {
      out.ring_score = s;
      ring = r;
    }
  }
  const auto i = static_cast<std::size_t>(ring);
  out.ring_radius = ring + parabolic(med[i - 1], med[i], med[i + 1]);
  return out;
}

}  // namespace smartobj::core::vision
