#include "bench/recognition/photo_source.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/recognition/synthetic_source.hpp"
#include "core/common/rng.hpp"
#include "core/vision/mobif.hpp"

namespace smartobj::bench::recognition {
namespace {

using core::common::Rng;
constexpr double kPi = std::numbers::pi;
constexpr double kObjectWidthM = 0.5;  // every photograph is printed 0.5 m wide (sets the views' depths)

// The brick wall first: the fine periodic texture on which a blur estimator is most easily fooled.
const char* const kObjectFiles[] = {"brick.png", "coffee.png", "chelsea.png", "astronaut.png", "rocket.jpg", "camera.png"};
// Backgrounds and distractors: photographs that are never objects.
const char* const kBackgroundFiles[] = {"gravel.png", "grass.png", "cell.png", "hubble_deep_field.jpg", "text.png"};

cv::Mat load(const std::string& dir, const char* name) {
  const std::string path = dir + "/" + name;
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  if (img.empty())
    throw std::runtime_error(path + ": cannot read the photograph (python3-skimage installs it; .ci/setup.sh)");
  return img;
}

// Object px -> frame px: scaled to `width_px`, turned by `yaw` about its vertical axis (perspective at
// f = 525 px), rotated by `roll` in the image, centred at `centre`.
cv::Matx33d placement(cv::Size obj, double width_px, double yaw, double roll, cv::Point2d centre) {
  const double s = width_px / obj.width;
  const cv::Matx33d to_centre(s, 0, -s * obj.width / 2, 0, s, -s * obj.height / 2, 0, 0, 1);
  const cv::Matx33d slant(std::cos(yaw), 0, 0, 0, 1, 0, std::sin(yaw) / 525.0, 0, 1);
  const double c = std::cos(roll), r = std::sin(roll);
  const cv::Matx33d turn(c, -r, centre.x, r, c, centre.y, 0, 0, 1);
  return turn * slant * to_centre;
}

std::vector<cv::Point2f> corners(cv::Size obj, const cv::Matx33d& H) {
  std::vector<cv::Point2f> out;
  for (const cv::Point2d p : {cv::Point2d(0, 0), cv::Point2d(obj.width, 0), cv::Point2d(obj.width, obj.height), cv::Point2d(0, obj.height)}) {
    const cv::Vec3d v = H * cv::Vec3d(p.x, p.y, 1);
    out.emplace_back(static_cast<float>(v[0] / v[2]), static_cast<float>(v[1] / v[2]));
  }
  return out;
}

void paste(cv::Mat& canvas, const cv::Mat& img, const cv::Matx33d& H) {
  cv::Mat warped, mask;
  cv::warpPerspective(img, warped, cv::Mat(H), canvas.size(), cv::INTER_AREA);
  cv::warpPerspective(cv::Mat(img.size(), CV_8U, cv::Scalar(255)), mask, cv::Mat(H), canvas.size(), cv::INTER_NEAREST);
  warped.copyTo(canvas, mask);
}

// A random crop of `photo` resized to `size` (covering it, aspect kept).
cv::Mat crop_to(const cv::Mat& photo, cv::Size size, Rng& rng) {
  const double s = std::max(static_cast<double>(size.width) / photo.cols, static_cast<double>(size.height) / photo.rows) *
                   rng.uniform(1.0, 1.6);
  cv::Mat big;
  cv::resize(photo, big, cv::Size(), s, s, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const int x = static_cast<int>(rng.uniform(0, big.cols - size.width + 1));
  const int y = static_cast<int>(rng.uniform(0, big.rows - size.height + 1));
  return big(cv::Rect(x, y, size.width, size.height)).clone();
}

}  // namespace

double PhotoFrameSource::direction(int index) { return kPi * (index % 8) / 8.0; }

PhotoFrameSource::PhotoFrameSource(PhotoConfig params) : params_(std::move(params)) {
  const int n = std::clamp(params_.objects, 1, static_cast<int>(std::size(kObjectFiles)));
  for (int i = 0; i < n; ++i) object_photos_.push_back(load(params_.data_dir, kObjectFiles[i]));
  for (const char* f : kBackgroundFiles) background_photos_.push_back(load(params_.data_dir, f));
  const double f = SyntheticFrameSource::intrinsics().fx;
  for (int i = 0; i < n; ++i) {
    const cv::Mat& photo = object_photos_[static_cast<std::size_t>(i)];
    ObjectModel m;
    m.name = kObjectFiles[i];
    for (double width : {300.0, 180.0, 110.0})
      for (double yaw_deg : {-30.0, 0.0, 30.0}) {
        const double yaw = yaw_deg * kPi / 180;
        const double h = width * photo.rows / photo.cols;
        const cv::Size canvas_size(static_cast<int>(width) + 64, static_cast<int>(h) + 64);
        cv::Mat canvas(canvas_size, CV_8UC3, cv::Scalar(128, 128, 128));
        const cv::Matx33d H = placement(photo.size(), width, yaw, 0.0, {canvas_size.width / 2.0, canvas_size.height / 2.0});
        paste(canvas, photo, H);
        cv::Mat mask = cv::Mat::zeros(canvas_size, CV_8U);
        std::vector<cv::Point> poly;
        for (const auto& p : corners(photo.size(), H)) poly.emplace_back(cvRound(p.x), cvRound(p.y));
        cv::fillConvexPoly(mask, poly, cv::Scalar(255));
        m.views.push_back({canvas, mask, kObjectWidthM * f / width, yaw});
      }
    objects_.push_back(std::move(m));
  }
}

TestFrame PhotoFrameSource::frame(int index, double blur_px) const {
  Rng rng = Rng::stream(params_.seed, "photo-frame-" + std::to_string(index));
  const core::ports::CameraIntrinsics k = SyntheticFrameSource::intrinsics();
  const cv::Size size(k.width, k.height);
  TestFrame tf;
  const std::size_t bg = rng.uniform_int(background_photos_.size());
  cv::Mat canvas = crop_to(background_photos_[bg], size, rng);
  // Two photograph distractors, then the object on top.
  for (int d = 0; d < 2; ++d) {
    const cv::Mat& src = background_photos_[(bg + 1 + rng.uniform_int(background_photos_.size() - 1)) % background_photos_.size()];
    const cv::Mat patch = crop_to(src, cv::Size(static_cast<int>(rng.uniform(120, 260)), static_cast<int>(rng.uniform(100, 220))), rng);
    paste(canvas, patch, placement(patch.size(), patch.cols, rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3),
                                   {rng.uniform(80, 560), rng.uniform(80, 400)}));
  }
  const bool positive = rng.bernoulli(params_.positive_fraction);
  if (positive) {
    tf.object = static_cast<int>(rng.uniform_int(object_photos_.size()));
    const cv::Mat& photo = object_photos_[static_cast<std::size_t>(tf.object)];
    const double width = rng.uniform(150, 330);
    const double half_w = width / 2, half_h = width * photo.rows / photo.cols / 2;
    const cv::Point2d centre(rng.uniform(half_w + 10, k.width - half_w - 10),
                             rng.uniform(std::min(half_h + 10, k.height / 2.0), std::max(k.height - half_h - 10, k.height / 2.0)));
    const cv::Matx33d H = placement(photo.size(), width, rng.uniform(-30, 30) * kPi / 180, rng.uniform(-10, 10) * kPi / 180, centre);
    paste(canvas, photo, H);
    tf.outline = corners(photo.size(), H);
  }

  cv::Mat img;
  canvas.convertTo(img, CV_32FC3);
  const double dir = direction(index);
  if (blur_px > 0) {
    const cv::Mat kernel = params_.blur == PhotoBlur::kMotion ? core::vision::line_kernel(dir, blur_px)
                                                              : core::vision::disc_kernel(blur_px);
    cv::filter2D(img, img, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  }
  Rng noise = Rng::stream(params_.seed, "photo-noise-" + std::to_string(index));
  for (int y = 0; y < img.rows; ++y) {
    auto* p = img.ptr<float>(y);
    for (int x = 0; x < img.cols * 3; ++x) p[x] += static_cast<float>(noise.normal());
  }
  img.convertTo(tf.frame.image, CV_8UC3);
  tf.frame.intrinsics = k;
  tf.blur_px = blur_px;

  // Odometry predicts the motion (none for a defocus: the camera stood still).
  if (params_.blur == PhotoBlur::kMotion && blur_px > 0) {
    tf.prior.length_px = blur_px;
    tf.prior.angle_rad = dir;
    if (params_.prior == PriorQuality::kNoisy) {
      tf.prior.length_px *= 1.0 + 0.1 * rng.normal();
      tf.prior.angle_rad += 5.0 * kPi / 180 * rng.normal();
    } else if (params_.prior == PriorQuality::kWrong) {
      tf.prior.angle_rad += kPi / 2;
    }
  }
  return tf;
}

}  // namespace smartobj::bench::recognition
