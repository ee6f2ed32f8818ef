#include "core/vision/blur_psf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace smartobj::core::vision {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap_half_turn(double a) {
  a = std::fmod(a, kPi);
  return a < 0 ? a + kPi : a;
}

// Normalised autocorrelation, along rows, of the second derivative along rows of `r`.
// For an image blurred by a box of length L along x, d2 = (D box) * (D sharp): two impulses L apart
// acting on a nearly white signal, so the autocorrelation has a dip of about -0.5 at lag L.
std::vector<double> second_derivative_autocorrelation(const cv::Mat& r, int max_lag) {
  const int w = r.cols, h = r.rows;
  cv::Mat d2(h, w - 2, CV_32F);
  for (int y = 0; y < h; ++y) {
    const float* s = r.ptr<float>(y);
    float* d = d2.ptr<float>(y);
    for (int x = 1; x < w - 1; ++x) d[x - 1] = s[x + 1] - 2.0f * s[x] + s[x - 1];
  }
  std::vector<double> acf(static_cast<std::size_t>(max_lag) + 1, 0.0);
  const int n = d2.cols;
  for (int k = 0; k <= max_lag && k < n; ++k) {
    double sum = 0.0;
    for (int y = 0; y < h; ++y) {
      const float* d = d2.ptr<float>(y);
      for (int x = 0; x + k < n; ++x) sum += static_cast<double>(d[x]) * d[x + k];
    }
    acf[static_cast<std::size_t>(k)] = sum / (static_cast<double>(h) * (n - k));
  }
  const double zero = acf[0] > 1e-12 ? acf[0] : 1.0;
  for (double& v : acf) v /= zero;
  return acf;
}

// The central `side` x `side` square of `region`, resampled so that direction `angle` becomes +x.
cv::Mat rotated_crop(const cv::Mat& region, double angle, int side) {
  const double c = std::cos(angle), s = std::sin(angle);
  const double cx = (region.cols - 1) * 0.5, cy = (region.rows - 1) * 0.5;
  const double h = (side - 1) * 0.5;
  cv::Mat m = (cv::Mat_<double>(2, 3) << c, -s, cx - (c * h - s * h), s, c, cy - (s * h + c * h));
  cv::Mat out;
  cv::warpAffine(region, out, m, cv::Size(side, side), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REFLECT);
  return out;
}

cv::Vec2d doubled(const LinearPsf& p) {
  return {p.length_px * std::cos(2 * p.angle_rad), p.length_px * std::sin(2 * p.angle_rad)};
}

LinearPsf from_doubled(const cv::Vec2d& v, double confidence) {
  LinearPsf p;
  p.length_px = std::hypot(v[0], v[1]);
  p.angle_rad = p.length_px > 1e-9 ? wrap_half_turn(0.5 * std::atan2(v[1], v[0])) : 0.0;
  p.confidence = confidence;
  return p;
}

}  // namespace

const LinearPsf& PsfMap::at(int x, int y) const {
  static const LinearPsf kNone{};  // immutable: a zero PSF for maps without patches
  if (patches.empty()) return kNone;
  const int c = std::clamp(x / tile_px, 0, cols - 1);
  const int r = std::clamp(y / tile_px, 0, rows - 1);
  const int k = patches[static_cast<std::size_t>(r * cols + c)].cluster;
  return k >= 0 ? clusters[static_cast<std::size_t>(k)] : kNone;
}

LinearPsf PsfMap::dominant() const {
  LinearPsf best;
  for (const auto& c : clusters)
    if (c.confidence > best.confidence) best = c;
  return best;
}

std::vector<float> patch_signature(const cv::Mat& region, int directions, int max_lag, double min_texture) {
  CV_Assert(region.type() == CV_32F);
  const int side = static_cast<int>(std::min(region.cols, region.rows) / 1.45);
  if (side < 12) return {};
  double energy = 0;
  const int x0 = (region.cols - side) / 2, y0 = (region.rows - side) / 2;
  for (int y = y0 + 1; y < y0 + side - 1; ++y) {
    const float* p = region.ptr<float>(y);
    const float* pu = region.ptr<float>(y - 1);
    const float* pd = region.ptr<float>(y + 1);
    for (int x = x0 + 1; x < x0 + side - 1; ++x) {
      const double gx = 0.5 * (p[x + 1] - p[x - 1]), gy = 0.5 * (pd[x] - pu[x]);
      energy += gx * gx + gy * gy;
    }
  }
  if (energy / ((side - 2.0) * (side - 2.0)) < min_texture) return {};
  const int lags = std::min(max_lag, side - 4);
  std::vector<float> sig(static_cast<std::size_t>(directions) * (max_lag + 1), 0.0f);
  for (int d = 0; d < directions; ++d) {
    const auto acf = second_derivative_autocorrelation(rotated_crop(region, kPi * d / directions, side), lags);
    for (int k = 0; k <= lags; ++k) sig[static_cast<std::size_t>(d * (max_lag + 1) + k)] = static_cast<float>(acf[static_cast<std::size_t>(k)]);
  }
  return sig;
}

LinearPsf psf_from_signature(const std::vector<float>& sig, int directions, int max_lag, double min_dip) {
  LinearPsf out;
  if (sig.empty()) return out;
  const int stride = max_lag + 1;
  double best = 0;
  int best_d = 0, best_k = 0;
  // Lags 1-2 are dominated by the derivative filter itself; a blur that short is harmless anyway.
  // The dip is measured against the median over directions at the same lag: the derivative filter and
  // resampling leave a small isotropic negative lobe at short lags that is no blur; a blur is a dip
  // in one direction only.
  std::vector<double> median_at(static_cast<std::size_t>(stride), 0.0), col(static_cast<std::size_t>(directions));
  for (int k = 0; k <= max_lag; ++k) {
    for (int d = 0; d < directions; ++d) col[static_cast<std::size_t>(d)] = sig[static_cast<std::size_t>(d * stride + k)];
    std::nth_element(col.begin(), col.begin() + directions / 2, col.end());
    median_at[static_cast<std::size_t>(k)] = col[static_cast<std::size_t>(directions / 2)];
  }
  for (int d = 0; d < directions; ++d)
    for (int k = 3; k <= max_lag; ++k) {
      const double v = median_at[static_cast<std::size_t>(k)] - sig[static_cast<std::size_t>(d * stride + k)];
      if (v > best) {
        best = v;
        best_d = d;
        best_k = k;
      }
    }
  out.confidence = best;
  if (best < min_dip) return out;  // textured but sharp: length 0
  double len = best_k;
  if (best_k < max_lag) {
    const double l = sig[static_cast<std::size_t>(best_d * stride + best_k - 1)];
    const double m = sig[static_cast<std::size_t>(best_d * stride + best_k)];
    const double r = sig[static_cast<std::size_t>(best_d * stride + best_k + 1)];
    const double den = l - 2 * m + r;
    if (den > 1e-9) len += 0.5 * (l - r) / den;  // parabolic refinement of the dip position
  }
  out.angle_rad = kPi * best_d / directions;
  out.length_px = len;
  return out;
}

namespace {

std::vector<float> mean_signature(const std::vector<std::vector<float>>& sigs, const std::vector<std::size_t>& idx) {
  std::vector<float> m;
  for (std::size_t i : idx) {
    if (m.empty()) m.assign(sigs[i].size(), 0.0f);
    for (std::size_t j = 0; j < m.size(); ++j) m[j] += sigs[i][j];
  }
  for (float& v : m) v /= static_cast<float>(std::max<std::size_t>(1, idx.size()));
  return m;
}

// How strongly a patch's signature shows the dip of `psf` (negative = shows it).
double fit(const std::vector<float>& sig, const LinearPsf& psf, int directions, int max_lag, int ds) {
  if (psf.length_px <= 0) return 0.0;
  const int d = static_cast<int>(std::lround(wrap_half_turn(psf.angle_rad) / kPi * directions)) % directions;
  const int k = static_cast<int>(std::lround(psf.length_px / ds));
  double v = 0;
  for (int kk = std::max(3, k - 1); kk <= std::min(max_lag, k + 1); ++kk)
    v = std::min(v, static_cast<double>(sig[static_cast<std::size_t>(d * (max_lag + 1) + kk)]));
  return v;
}

}  // namespace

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
        if (cv::norm(doubled(map.clusters[i]) - doubled(q)) < 0.5) k = static_cast<int>(i);
      if (k < 0) {
        map.clusters.push_back(q);
        k = static_cast<int>(map.clusters.size()) - 1;
      }
      p.estimate = q;
      p.cluster = k;
    }
    return map;
  }

  const int ds = std::max(1, params.analysis_downscale);
  const int max_lag = params.max_length_px / ds;
  cv::Mat small;
  cv::resize(gray, small, cv::Size(gray.cols / ds, gray.rows / ds), 0, 0, cv::INTER_AREA);
  small.convertTo(small, CV_32F);
  std::vector<std::vector<float>> sigs(map.patches.size());
  std::vector<std::size_t> informative;
  for (std::size_t i = 0; i < map.patches.size(); ++i) {
    PsfPatch& p = map.patches[i];
    const int side = params.tile_px / ds;
    const int ext = static_cast<int>(side * 1.45) + 1;
    const int cx = (p.roi.x + p.roi.width / 2) / ds, cy = (p.roi.y + p.roi.height / 2) / ds;
    const cv::Rect reg = cv::Rect(cx - ext / 2, cy - ext / 2, ext, ext) & cv::Rect(0, 0, small.cols, small.rows);
    sigs[i] = patch_signature(small(reg), params.directions, max_lag, params.min_texture);
    if (sigs[i].empty()) continue;
    p.estimate = psf_from_signature(sigs[i], params.directions, max_lag, params.min_dip);
    p.estimate.length_px *= ds;
    informative.push_back(i);
  }

  // Clusters by consensus rather than per patch: a true motion blur puts its dip at the same
  // (direction, lag) in every patch it covers, so it survives averaging; the dips that a sharp
  // texture's own spacing produces are scattered and average away. The most common PSF is found from
  // the mean signature of all patches; patches that show a deep dip of their own but not that one
  // form the residual, whose mean signature gives the next cluster.
  std::vector<std::size_t> pending = informative;
  std::vector<std::vector<std::size_t>> members;
  while (!pending.empty() && static_cast<int>(map.clusters.size()) < params.max_clusters) {
    LinearPsf psf = psf_from_signature(mean_signature(sigs, pending), params.directions, max_lag, params.min_dip);
    psf.length_px *= ds;
    if (!map.clusters.empty() && psf.length_px <= 0) {
      // The leftover patches agree on nothing: they stay with the clusters found so far.
      break;
    }
    std::vector<std::size_t> mine, rest;
    for (std::size_t i : pending) {
      const double own = -map.patches[i].estimate.confidence;  // the patch's own deepest dip (negative)
      const double here = fit(sigs[i], psf, params.directions, max_lag, ds);
      const bool unexplained = own < -2 * params.min_dip && here > 0.5 * own;
      (unexplained ? rest : mine).push_back(i);
    }
    psf.confidence = static_cast<double>(mine.size());
    map.clusters.push_back(psf);
    members.push_back(mine);
    if (rest.size() < std::max<std::size_t>(3, static_cast<std::size_t>(params.residual_fraction * informative.size()))) {
      members.back().insert(members.back().end(), rest.begin(), rest.end());
      break;
    }
    pending = rest;
  }
  for (std::size_t k = 0; k < members.size(); ++k)
    for (std::size_t i : members[k]) map.patches[i].cluster = static_cast<int>(k);
  // Leftover patches join the cluster whose dip they show best (the first cluster if none).
  for (std::size_t i : informative) {
    if (map.patches[i].cluster >= 0) continue;
    int best = 0;
    double best_fit = 0;
    for (std::size_t k = 0; k < map.clusters.size(); ++k) {
      const double f = fit(sigs[i], map.clusters[k], params.directions, max_lag, ds);
      if (f < best_fit) {
        best_fit = f;
        best = static_cast<int>(k);
      }
    }
    map.patches[i].cluster = best;
  }
  if (map.clusters.empty()) map.clusters.push_back(LinearPsf{});

  // Odometry prior: fills in where the image says nothing (weak dip) and pulls a cluster towards it.
  if (has_prior) {
    for (std::size_t k = 0; k < map.clusters.size(); ++k) {
      cv::Vec2d sum(0, 0);
      int n = 0;
      for (const auto& p : map.patches)
        if (p.cluster == static_cast<int>(k) || (k == 0 && p.cluster < 0)) {
          sum += doubled(prior_at(p));
          ++n;
        }
      if (n == 0) continue;
      LinearPsf& c = map.clusters[k];
      const double wc = c.length_px > 0 ? 1.0 : 0.0;
      const cv::Vec2d v = (doubled(c) * wc + sum / n * params.prior_weight) / (wc + params.prior_weight);
      c = from_doubled(v, c.confidence);
    }
  }
  // Flat patches take the dominant cluster: they hold no features, but their pixels must be filtered
  // consistently with their neighbours.
  int dom = 0;
  for (std::size_t k = 0; k < map.clusters.size(); ++k)
    if (map.clusters[k].confidence > map.clusters[static_cast<std::size_t>(dom)].confidence) dom = static_cast<int>(k);
  for (auto& p : map.patches)
    if (p.cluster < 0) p.cluster = dom;
  return map;
}

}  // namespace smartobj::core::vision
