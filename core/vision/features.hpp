#pragma once
// Local features behind one interface, so MoBIF and the OpenCV baselines run on identical frames and
// feed the same clouds, matcher and recogniser. The descriptor norm travels with the features because
// comparing a float-like SIFT vector by Hamming distance (or ORB bits by L2) is meaningless.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/config_fields.hpp"
#include "core/vision/input_check.hpp"

namespace smartobj::core::vision {

enum class DescriptorNorm {
  kL2,       // MoBIF, SIFT: 128 x uint8, Euclidean distance on the byte values
  kHamming,  // ORB, AKAZE (MLDB): packed bits, Hamming distance
};

// Known extractors; the numeric value is the method id written into cloud blocks (never renumber).
enum class Method : std::uint8_t { kMobif = 0, kSift = 1, kOrb = 2, kAkaze = 3 };

std::string_view method_name(Method m);
// Parses "mobif", "sift", "orb", "akaze"; false if unknown.
bool parse_method(std::string_view name, Method& out);
DescriptorNorm method_norm(Method m);
int method_descriptor_bytes(Method m);
}  // namespace smartobj::core::vision

template <>
struct smartobj::core::config::EnumNames<smartobj::core::vision::Method> {
  static constexpr std::array values{std::pair{vision::Method::kMobif, "mobif"}, std::pair{vision::Method::kSift, "sift"},
                                     std::pair{vision::Method::kOrb, "orb"}, std::pair{vision::Method::kAkaze, "akaze"}};
};

namespace smartobj::core::vision {

// Motion blur predicted from odometry over the exposure (optional input of an extractor).
// Either a uniform blur (angle, length) or, when `field` is set, a per-pixel blur vector field
// (CV_32FC2, same size as the image, (dx, dy) = image displacement over the exposure in px), as
// produced by a rotation during the exposure. The sign of the vector is irrelevant (a PSF is symmetric).
struct BlurPrior {
  double angle_rad = 0.0;
  double length_px = 0.0;
  cv::Mat field;
  // True when the blur is known rather than predicted (a still reference view, a calibrated exposure):
  // extractors then skip their own estimation.
  bool exact = false;
  // Blur vector (dx, dy) at pixel (x, y).
  cv::Vec2f at(int x, int y) const;
};

struct FeatureSet {
  Method method = Method::kSift;
  // OpenCV keypoints: pt (px), size (diameter px), angle (degrees, [0, 360)), response.
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_8U, one row per keypoint, method_descriptor_bytes(method) columns
  DescriptorNorm norm() const { return method_norm(method); }
  std::size_t size() const { return keypoints.size(); }
};

// No keypoints, and a 0-row descriptor matrix of the method's width (what an image without features gives).
FeatureSet empty_features(Method m);

class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;
  virtual Method method() const = 0;
  // image: CV_8UC1, CV_8UC3 (BGR) or CV_8UC4 (BGRA). mask: empty or CV_8UC1 of the image's size
  // (non-zero = use). prior may be null. Anything else throws InputError (input_check.hpp); an image
  // smaller than kMinImageSide gives an empty set.
  FeatureSet extract(const cv::Mat& image, const cv::Mat& mask = cv::Mat(), const BlurPrior* prior = nullptr) const;
  // Features of a sharp reference view for a cloud, same checks as extract(). Default: one set from
  // extract() with an exact zero blur. MoBIF adds sets from blurred copies of the view (see MOBIF.md,
  // reference blur levels). The sets' sizes tell the caller how much the view gave (a dim or flat view
  // gives few features; build_cloud reports them per view).
  std::vector<FeatureSet> extract_reference(const cv::Mat& image, const cv::Mat& mask) const;

 protected:
  // What each extractor implements, on input already checked: `gray` is CV_8UC1 of at least
  // kMinImageSide on each side, `mask` empty or CV_8UC1 of its size.
  virtual FeatureSet extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior* prior) const = 0;
  virtual std::vector<FeatureSet> extract_reference_checked(const cv::Mat& gray, const cv::Mat& mask) const {
    BlurPrior sharp;
    sharp.exact = true;
    return {extract_checked(gray, mask, &sharp)};
  }
};

// The extractor for `m` with its default parameters.
std::unique_ptr<FeatureExtractor> make_extractor(Method m);

// Grey CV_8UC1 view/copy of a grey, BGR or BGRA image; throws InputError for any other type.
cv::Mat to_gray(const cv::Mat& image);

}  // namespace smartobj::core::vision
