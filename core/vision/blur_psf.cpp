#include "core/vision/blur_psf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <opencv2/imgproc.hpp>

namespace smartobj::core::vision {
namespace {


double wrap_half_turn(double a) {
  a = std::fmod(a, std::numbers::pi);
  return a < 0 ? a + std::numbers::pi : a;
}

double axial_gap(double a, double b) {
  const double d = std::abs(wrap_half_turn(a) - wrap_half_turn(b));
  return std::min(d, std::numbers::pi - d);
}

// Gradient energy along an axis over that across it, from the image's structure tensor.
struct StructureTensor {
  double xx = 0, xy = 0, yy = 0;
  double along_over_across(double a) const {
    const double c = std::cos(a), s = std::sin(a);
    const double along = c * c * xx + 2 * c * s * xy + s * s * yy;
    const double across = s * s * xx - 2 * c * s * xy + c * c * yy;
    return along / std::max(across, 1e-12);
  }
};

// Mean products of the 3 x 3 Sobel derivatives (reflect-101 border), in one pass without gradient
// images: on integer grey levels every term is exact, so this equals the filtered-image means.
StructureTensor structure_tensor(const cv::Mat& img32) {
  const int rows = img32.rows, cols = img32.cols;
  auto reflect = [](int i, int n) { return i < 0 ? -i : (i >= n ? 2 * n - 2 - i : i); };
  double xx = 0, xy = 0, yy = 0;
  for (int y = 0; y < rows; ++y) {
    const float* a = img32.ptr<float>(reflect(y - 1, rows));
    const float* b = img32.ptr<float>(y);
    const float* c = img32.ptr<float>(reflect(y + 1, rows));
    auto add = [&](int x, int l, int r) {
      const float gx = (a[r] - a[l]) + 2 * (b[r] - b[l]) + (c[r] - c[l]);
      const float gy = (c[l] + 2 * c[x] + c[r]) - (a[l] + 2 * a[x] + a[r]);
      xx += static_cast<double>(gx * gx);
      xy += static_cast<double>(gx * gy);
      yy += static_cast<double>(gy * gy);
    };
    add(0, reflect(-1, cols), reflect(1, cols));
    for (int x = 1; x + 1 < cols; ++x) add(x, x - 1, x + 1);
    if (cols > 1) add(cols - 1, reflect(cols - 2, cols), reflect(cols, cols));
  }
  const double n = static_cast<double>(rows) * cols;
  return {xx / n, xy / n, yy / n};
}

// A score above its threshold as a confidence in [0, 1): 0 at the threshold, 0.5 at twice it.
double confidence_of(double score, double threshold) { return score > threshold ? 1.0 - threshold / score : 0.0; }

struct Candidate {
  LinearPsf line, disc;
  double line_score = 0, ring_score = 0;
};

// One analysis scale: the cepstrum of `img32` downsampled by `ds`, lengths back in full-resolution px.
Candidate read_scale(const cv::Mat& img32, int ds, int max_length_px, const PsfConfig& p, const StructureTensor& st) {
  cv::Mat small = img32;
  if (ds > 1) cv::resize(img32, small, cv::Size(img32.cols / ds, img32.rows / ds), 0, 0, cv::INTER_AREA);
  CepstrumConfig c;
  c.min_texture = p.min_texture;
  // Full resolution: windows side by side (its short blurs need no overlap to be seen, and it keeps
  // the cost at half resolution's).
  c.stride_px = ds == 1 ? c.window_px : c.window_px / 2;
  c.max_radius = std::min(c.window_px / 2 - 4, max_length_px / ds);
  c.min_radius = ds == 1 ? 4 : 3;
  Candidate out;
  int windows = 0;
  const cv::Mat power = mean_power_spectrum(small, c, windows);
  if (windows == 0) return out;
  std::vector<bool> axes(static_cast<std::size_t>(c.angles));
  for (int a = 0; a < c.angles; ++a)
    axes[static_cast<std::size_t>(a)] = st.along_over_across(std::numbers::pi * a / c.angles) <= p.max_anisotropy;
  const CepstrumReading r = read_cepstrum(polar_cepstrum(power, c), c, axes);
  out.line_score = std::max(0.0, r.line_score);
  out.line = {r.line_angle, r.line_radius * ds, confidence_of(out.line_score, p.min_line_score), PsfShape::kLinear};
  out.ring_score = r.ring_score;
  // The ring sits at the disc's diameter, which is the PSF's extent.
  out.disc = {0.0, r.ring_radius * ds, confidence_of(r.ring_score, p.min_ring_score), PsfShape::kDisc};
  return out;
}

// The image's own reading of its blur (no prior): a line, a disc, or zero with confidence 0.
LinearPsf image_psf(const cv::Mat& gray, const PsfConfig& p) {
  cv::Mat img32;
  gray.convertTo(img32, CV_32F);
  const StructureTensor st = structure_tensor(img32);
  const Candidate fine = read_scale(img32, 1, std::min(p.fine_max_length_px, p.max_length_px), p, st);
  const Candidate coarse = read_scale(img32, 2, p.max_length_px, p, st);
  std::optional<LinearPsf> line;
  for (const Candidate* c : {&fine, &coarse}) {
    if (c->line.confidence <= 0) continue;
    // The scale with the clearer peak wins, except that a peak at twice the other's length on the same
    // axis is that blur's second harmonic.
    if (!line || c->line.confidence > line->confidence) {
      const bool harmonic = line && axial_gap(line->angle_rad, c->line.angle_rad) < 0.2 &&
                            std::abs(c->line.length_px - 2 * line->length_px) < 0.2 * c->line.length_px;
      if (!harmonic) line = c->line;
    }
  }
  std::optional<LinearPsf> disc;
  for (const Candidate* c : {&fine, &coarse})
    if (c->disc.confidence > 0 && (!disc || c->disc.confidence > disc->confidence)) disc = c->disc;
  // A short motion blur also dents the ring profile a little; a defocus leaves no line: the disc must
  // clearly outscore the line.
  if (disc && (!line || disc->confidence > line->confidence + 0.25)) return *disc;
  if (line) return *line;
  return {};
}

}  // namespace

LinearPsf fuse_axial(const LinearPsf& a, const LinearPsf& b, double max_gap_rad) {
  const double wa = std::max(0.0, a.confidence), wb = std::max(0.0, b.confidence);
  if (wa + wb <= 0) return a.length_px >= b.length_px ? a : b;
  const LinearPsf& heavy = wa >= wb ? a : b;
  if (wa <= 0 || wb <= 0) return heavy;
  const bool both_lines = a.shape == PsfShape::kLinear && b.shape == PsfShape::kLinear;
  const double lo = std::min(a.length_px, b.length_px), hi = std::max(a.length_px, b.length_px);
  // Odometry predicts motion, never defocus: a disc the image reads above its threshold stands.
  if (a.shape != b.shape) return a.shape == PsfShape::kDisc ? a : b;
  if (hi > 2 * lo || (both_lines && axial_gap(a.angle_rad, b.angle_rad) > max_gap_rad))
    return heavy;
  LinearPsf out = heavy;
  out.length_px = (wa * a.length_px + wb * b.length_px) / (wa + wb);
  if (both_lines) {
    // Mean axis: angles doubled so that theta and theta + pi are one point.
    const double c = wa * std::cos(2 * a.angle_rad) + wb * std::cos(2 * b.angle_rad);
    const double s = wa * std::sin(2 * a.angle_rad) + wb * std::sin(2 * b.angle_rad);
    out.angle_rad = wrap_half_turn(0.5 * std::atan2(s, c));
  }
  out.confidence = std::max(wa, wb);
  return out;
}

const LinearPsf& PsfMap::at(int x, int y) const {
  static const LinearPsf kNone{};  // immutable: a zero PSF for maps without patches
  if (patches.empty()) return kNone;
  const int c = std::clamp(x / tile_px, 0, cols - 1);
  const int r = std::clamp(y / tile_px, 0, rows - 1);
  const int k = patches[static_cast<std::size_t>(r * cols + c)].cluster;
  return k >= 0 ? clusters[static_cast<std::size_t>(k)] : kNone;
}

LinearPsf PsfMap::dominant() const {
  if (clusters.empty()) return {};
  std::vector<int> count(clusters.size(), 0);
  for (const auto& p : patches)
    if (p.cluster >= 0) ++count[static_cast<std::size_t>(p.cluster)];
  return clusters[static_cast<std::size_t>(std::max_element(count.begin(), count.end()) - count.begin())];
}

BlurPrior blur_prior_from_motion(const ports::CameraIntrinsics& k, double exposure_s, double yaw_rate_rad_s,
                                 double forward_speed_m_s, double depth_m) {
  CV_Assert(k.fx > 0 && k.fy > 0 && k.width > 0 && k.height > 0 && depth_m > 0);
  BlurPrior p;
  p.field = cv::Mat(k.height, k.width, CV_32FC2);
  const double w = yaw_rate_rad_s * exposure_s, t = forward_speed_m_s * exposure_s / depth_m;
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      const double u = x - k.cx, v = y - k.cy;
      // Rotation about the vertical axis: du = (f + u^2/f) w, dv = u v / f w; forward motion: radial.
      const double du = (k.fx + u * u / k.fx) * w + u * t, dv = (u * v / k.fx) * w + v * t;
      p.field.at<cv::Vec2f>(y, x) = cv::Vec2f(static_cast<float>(du), static_cast<float>(dv));
    }
  const cv::Vec2f c = p.at(static_cast<int>(k.cx), static_cast<int>(k.cy));
  p.length_px = std::hypot(c[0], c[1]);
  p.angle_rad = std::atan2(c[1], c[0]);
  return p;
}

PsfMap estimate_psf_map(const cv::Mat& gray, const PsfConfig& params, const BlurPrior* prior) {
  CV_Assert(gray.type() == CV_8UC1);
  PsfMap map;
  map.tile_px = params.tile_px;
  map.cols = std::max(1, gray.cols / params.tile_px);
  map.rows = std::max(1, gray.rows / params.tile_px);
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.cols; ++c) {
      PsfPatch patch;
      patch.roi = cv::Rect(c * params.tile_px, r * params.tile_px, params.tile_px, params.tile_px) &
                  cv::Rect(0, 0, gray.cols, gray.rows);
      map.patches.push_back(patch);
    }
  const bool has_prior = prior != nullptr && (prior->length_px > 0 || !prior->field.empty());
  auto prior_at = [&](const PsfPatch& p) {
    const cv::Vec2f v = prior->at(p.roi.x + p.roi.width / 2, p.roi.y + p.roi.height / 2);
    LinearPsf q;
    q.length_px = std::hypot(v[0], v[1]);
    q.angle_rad = wrap_half_turn(std::atan2(v[1], v[0]));
    q.confidence = prior->exact ? 1.0 : params.prior_weight;
    return q;
  };
  if (prior != nullptr && prior->exact) {
    // Known blur (a still reference view, a calibrated exposure): no estimation, one cluster per value.
    for (auto& p : map.patches) {
      const LinearPsf q = has_prior ? prior_at(p) : LinearPsf{0, 0, 1};
      int k = -1;
      for (std::size_t i = 0; i < map.clusters.size(); ++i)
        if (std::abs(map.clusters[i].length_px - q.length_px) < 0.5 && axial_gap(map.clusters[i].angle_rad, q.angle_rad) < 0.02)
          k = static_cast<int>(i);
      if (k < 0) {
        map.clusters.push_back(q);
        k = static_cast<int>(map.clusters.size()) - 1;
      }
      p.estimate = q;
      p.cluster = k;
    }
    return map;
  }

  // One PSF per frame: the zero lines are read from the mean spectrum of all textured windows, which a
  // single 64 px patch is too noisy to show (a sharp poster's own spacing gives false dips).
  LinearPsf psf = image_psf(gray, params);
  if (has_prior) {
    // The prior over the frame as one axis: mean doubled angle weighted by length, mean length.
    double c = 0, s = 0, len = 0;
    for (const auto& p : map.patches) {
      const LinearPsf q = prior_at(p);
      c += q.length_px * std::cos(2 * q.angle_rad);
      s += q.length_px * std::sin(2 * q.angle_rad);
      len += q.length_px;
    }
    LinearPsf q;
    q.length_px = len / static_cast<double>(map.patches.size());
    q.angle_rad = wrap_half_turn(0.5 * std::atan2(s, c));
    q.confidence = params.prior_weight;
    psf = fuse_axial(psf, q, params.max_fusion_gap_rad);
  }
  map.clusters.push_back(psf);
  for (auto& p : map.patches) {
    p.estimate = psf;
    p.cluster = 0;
  }
  return map;
}

}  // namespace smartobj::core::vision

