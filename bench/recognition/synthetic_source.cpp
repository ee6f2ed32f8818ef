#include "bench/recognition/synthetic_source.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/rng.hpp"

namespace smartobj::bench::recognition {
namespace {

using core::common::Rng;

constexpr int kTexW = 500, kTexH = 375;  // 1 px = 1 mm: a 0.50 x 0.375 m poster
constexpr int kMargin = 48;              // canvas margin so rotated sub-exposures have data
constexpr double kPi = std::numbers::pi;

using Palette = std::vector<cv::Scalar>;

Palette random_palette(Rng& rng) {
  Palette p;
  for (int i = 0; i < 4; ++i) p.emplace_back(rng.uniform(20, 235), rng.uniform(20, 235), rng.uniform(20, 235));
  return p;
}

cv::Mat poster_texture(Rng& rng, const Palette& pal) {
  cv::Mat img(kTexH, kTexW, CV_8UC3, pal[0]);
  auto pt = [&] { return cv::Point(static_cast<int>(rng.uniform(0, kTexW)), static_cast<int>(rng.uniform(0, kTexH))); };
  auto colour = [&] {
    const cv::Scalar& c = pal[1 + rng.uniform_int(pal.size() - 1)];
    const double j = rng.uniform(-25, 25);
    return cv::Scalar(c[0] + j, c[1] + j, c[2] + j);
  };
  static const char* kGlyphs = "ABCDEFGHKLMNPRSTUVWXYZ0123456789";
  for (int i = 0; i < 70; ++i) {
    switch (rng.uniform_int(5)) {
      case 0:
        cv::circle(img, pt(), static_cast<int>(rng.uniform(8, 60)), colour(), cv::FILLED, cv::LINE_AA);
        break;
      case 1:
        cv::rectangle(img, cv::Rect(pt(), cv::Size(static_cast<int>(rng.uniform(15, 130)), static_cast<int>(rng.uniform(15, 130)))),
                      colour(), cv::FILLED, cv::LINE_AA);
        break;
      case 2: {
        const cv::Point c = pt();
        auto near = [&] { return c + cv::Point(static_cast<int>(rng.uniform(-110, 110)), static_cast<int>(rng.uniform(-110, 110))); };
        std::vector<cv::Point> poly{c, near(), near()};
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, colour(), cv::LINE_AA);
        break;
      }
      case 3:
        cv::line(img, pt(), pt(), colour(), static_cast<int>(rng.uniform(6, 20)), cv::LINE_AA);
        break;
      default: {
        std::string s;
        for (int k = 0; k < 3; ++k) s += kGlyphs[rng.uniform_int(32)];
        cv::putText(img, s, pt(), cv::FONT_HERSHEY_SIMPLEX, rng.uniform(1.2, 3.0), colour(),
                    static_cast<int>(rng.uniform(3, 8)), cv::LINE_AA);
      }
    }
  }
  cv::rectangle(img, cv::Rect(0, 0, kTexW, kTexH), pal[1], 6);
  return img;
}

cv::Matx33d camera_matrix(double shift) {
  const auto k = SyntheticFrameSource::intrinsics();
  return {k.fx, 0, k.cx + shift, 0, k.fy, k.cy + shift, 0, 0, 1};
}

// Texture px -> image px for a poster centred at camera point t, turned by yaw about the vertical.
cv::Matx33d plane_homography(const cv::Matx33d& K, const cv::Vec3d& t, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const cv::Matx33d rt(c, 0, t[0], 0, 1, t[1], -s, 0, t[2]);  // columns r1, r2, t
  const cv::Matx33d S(0.001, 0, -kTexW * 0.0005, 0, 0.001, -kTexH * 0.0005, 0, 0, 1);
  return K * rt * S;
}

void draw_poster(cv::Mat& canvas, const cv::Mat& tex, const cv::Matx33d& H, double shade) {
  cv::Mat warped, mask;
  cv::warpPerspective(tex * shade, warped, cv::Mat(H), canvas.size(), cv::INTER_AREA);
  cv::warpPerspective(cv::Mat(tex.size(), CV_8U, cv::Scalar(255)), mask, cv::Mat(H), canvas.size(), cv::INTER_NEAREST);
  warped.copyTo(canvas, mask);
}

std::vector<cv::Point2f> outline(const cv::Matx33d& H, double shift) {
  std::vector<cv::Point2f> src{{0, 0}, {kTexW, 0}, {kTexW, kTexH}, {0, kTexH}}, dst;
  cv::perspectiveTransform(src, dst, cv::Mat(H));
  for (auto& p : dst) p -= cv::Point2f(static_cast<float>(shift), static_cast<float>(shift));
  return dst;
}

cv::Mat clutter(Rng& rng, cv::Size size) {
  cv::Mat img(size, CV_8UC3, cv::Scalar(rng.uniform(60, 160), rng.uniform(60, 160), rng.uniform(60, 160)));
  for (int i = 0; i < 140; ++i) {
    const cv::Point c(static_cast<int>(rng.uniform(0, size.width)), static_cast<int>(rng.uniform(0, size.height)));
    const cv::Scalar col(rng.uniform(20, 230), rng.uniform(20, 230), rng.uniform(20, 230));
    if (rng.bernoulli(0.5))
      cv::ellipse(img, c, cv::Size(static_cast<int>(rng.uniform(4, 70)), static_cast<int>(rng.uniform(4, 70))),
                  rng.uniform(0, 180), 0, 360, col, cv::FILLED, cv::LINE_AA);
    else
      cv::rectangle(img, cv::Rect(c, cv::Size(static_cast<int>(rng.uniform(4, 90)), static_cast<int>(rng.uniform(4, 90)))),
                    col, cv::FILLED, cv::LINE_AA);
  }
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.2);  // farther than the posters, slightly defocused
  return img;
}

cv::Matx33d rotation_homography(const cv::Matx33d& K, const cv::Vec3d& omega) {
  cv::Matx33d R;
  cv::Rodrigues(omega, R);
  return K * R * K.inv();
}

cv::Point2d apply(const cv::Matx33d& H, double x, double y) {
  const cv::Vec3d v = H * cv::Vec3d(x, y, 1);
  return {v[0] / v[2], v[1] / v[2]};
}

}  // namespace

core::ports::CameraIntrinsics SyntheticFrameSource::intrinsics() {
  core::ports::CameraIntrinsics k;
  k.fx = k.fy = 525;
  k.cx = 319.5;
  k.cy = 239.5;
  k.width = 640;
  k.height = 480;
  return k;
}

SyntheticFrameSource::SyntheticFrameSource(SyntheticConfig params) : params_(std::move(params)) {
  Rng rng = Rng::stream(params_.seed, "synthetic-posters");
  std::vector<Palette> palettes;
  for (int i = 0; i < params_.objects; ++i) {
    palettes.push_back(random_palette(rng));
    object_textures_.push_back(poster_texture(rng, palettes.back()));
  }
  // Look-alikes first: the same palette as smart object d, another pattern.
  for (int d = 0; d < params_.dummies; ++d) {
    const Palette pal = d < params_.objects ? palettes[static_cast<std::size_t>(d)] : random_palette(rng);
    dummy_textures_.push_back(poster_texture(rng, pal));
  }
  const cv::Matx33d K = camera_matrix(0);
  for (int i = 0; i < params_.objects; ++i) {
    ObjectModel m;
    m.name = "poster" + std::to_string(i);
    for (double dist : params_.view_distance_m)
      for (double yaw_deg : params_.view_yaw_deg) {
        cv::Mat canvas(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
        const cv::Matx33d H = plane_homography(K, {0, 0, dist}, yaw_deg * kPi / 180);
        draw_poster(canvas, object_textures_[static_cast<std::size_t>(i)], H, 1.0);
        cv::Mat mask = cv::Mat::zeros(canvas.size(), CV_8U);
        std::vector<cv::Point> poly;
        for (const auto& p : outline(H, 0)) poly.emplace_back(cvRound(p.x), cvRound(p.y));
        cv::fillConvexPoly(mask, poly, cv::Scalar(255));
        // Crop to the object plus a margin: reference views are small, so clouds build fast.
        const cv::Rect box = (cv::boundingRect(poly) + cv::Size(32, 32) - cv::Point(16, 16)) & cv::Rect(0, 0, 640, 480);
        m.views.push_back({canvas(box).clone(), mask(box).clone(), dist, yaw_deg * kPi / 180});
      }
    objects_.push_back(std::move(m));
  }
}

TestFrame SyntheticFrameSource::frame(int index, double blur_px) const {
  Rng rng = Rng::stream(params_.seed, "synthetic-frame-" + std::to_string(index));
  const core::ports::CameraIntrinsics k = intrinsics();
  const cv::Matx33d K = camera_matrix(kMargin);
  cv::Mat canvas = clutter(rng, cv::Size(k.width + 2 * kMargin, k.height + 2 * kMargin));
  TestFrame tf;
  const bool positive = rng.bernoulli(params_.positive_fraction);
  tf.object = positive ? static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(params_.objects))) : -1;
  auto place = [&](const cv::Mat& tex, double dmin, double dmax, double u, double v) {
    const double d = rng.uniform(dmin, dmax);
    const double yaw = rng.uniform(-45, 45) * kPi / 180;
    const cv::Vec3d t((u - k.cx) * d / k.fx, (v - k.cy) * d / k.fy, d);
    const cv::Matx33d H = plane_homography(K, t, yaw);
    draw_poster(canvas, tex, H, rng.uniform(0.7, 1.0));
    return H;
  };
  // Dummies (look-alikes among them) left or right of centre; the smart object on top.
  const int n_dummies = 2 + static_cast<int>(rng.uniform_int(2));
  for (int i = 0; i < n_dummies; ++i) {
    const auto& tex = dummy_textures_[rng.uniform_int(dummy_textures_.size())];
    place(tex, 1.5, 5.0, rng.uniform(60, 580), rng.uniform(80, 400));
  }
  if (positive) {
    const cv::Matx33d H = place(object_textures_[static_cast<std::size_t>(tf.object)], 1.0, 3.0, rng.uniform(120, 520),
                                rng.uniform(110, 370));
    tf.outline = outline(H, kMargin);
  }

  // Camera rotation during the exposure: image motion of blur_px at the centre along a random
  // direction, with some roll so the blur varies over the image.
  const double dir = rng.uniform(0, kPi);
  const double roll_sign = rng.bernoulli(0.5) ? 1 : -1;
  const double w = blur_px / k.fx;
  const cv::Vec3d omega(-w * std::sin(dir), w * std::cos(dir), roll_sign * 0.3 * w);
  const int n = std::max(1, static_cast<int>(std::ceil(blur_px)) + 1);
  const cv::Matx33d crop(1, 0, -kMargin, 0, 1, -kMargin, 0, 0, 1);
  cv::Mat acc = cv::Mat::zeros(k.height, k.width, CV_32FC3);
  for (int i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : -0.5 + static_cast<double>(i) / (n - 1);
    cv::Mat sub;
    cv::warpPerspective(canvas, sub, cv::Mat(crop * rotation_homography(K, omega * t)), cv::Size(k.width, k.height),
                        cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::accumulate(sub, acc);
  }
  acc /= n;

  // Odometry's prediction of the same blur, with 10 % length and 5 deg direction error.
  const double err_len = 1.0 + 0.1 * rng.normal(), err_dir = 5.0 * kPi / 180 * rng.normal();
  cv::Matx33d Rz;
  cv::Rodrigues(cv::Vec3d(0, 0, err_dir), Rz);
  const cv::Vec3d omega_odo = Rz * omega * err_len;
  const cv::Matx33d K0 = camera_matrix(0);
  const cv::Matx33d Ha = rotation_homography(K0, omega_odo * 0.5), Hb = rotation_homography(K0, omega_odo * -0.5);
  tf.prior.field = cv::Mat(k.height, k.width, CV_32FC2);
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      const cv::Point2d d = apply(Ha, x, y) - apply(Hb, x, y);
      tf.prior.field.at<cv::Vec2f>(y, x) = cv::Vec2f(static_cast<float>(d.x), static_cast<float>(d.y));
    }

  tf.dim = index % 3 == 2;
  tf.frame.gain = tf.dim ? 0.3 : 1.0;
  if (tf.dim) {
    // Low light: the signal shrinks, the sensor noise does not.
    Rng noise = Rng::stream(params_.seed, "synthetic-noise-" + std::to_string(index));
    acc *= 0.3;
    for (int y = 0; y < acc.rows; ++y) {
      auto* p = acc.ptr<float>(y);
      for (int x = 0; x < acc.cols * 3; ++x) p[x] += static_cast<float>(2.0 * noise.normal());
    }
  }
  acc.convertTo(tf.frame.image, CV_8UC3);
  tf.frame.intrinsics = k;
  tf.blur_px = blur_px;
  return tf;
}

}  // namespace smartobj::bench::recognition
