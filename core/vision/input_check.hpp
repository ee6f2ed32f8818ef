#pragma once
// The one check of what every extractor is given. An image or mask an extractor cannot use is a caller's
// error and is reported as such (InputError, naming the parameter, what was expected and what was given),
// not passed on to OpenCV or adapted silently: a mask resized to fit would select the wrong pixels.
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace smartobj::core::vision {

// Bad input to the vision module's extractors and its public API (describe.hpp).
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Images narrower or shorter than this give an empty feature set, as they always did where they did
// not throw: SIFT (and MoBIF's SIFT machinery) keeps a 5 px border in its doubled first octave, so under
// 6 px no extremum fits (measured: the first keypoints appear at 7 px); ORB's and AKAZE's borders are
// larger (none below 64 px). Refusing them instead would make a caller's crop at an image edge an error.
inline constexpr int kMinImageSide = 6;

// "CV_8UC3", "CV_16UC1", ... for messages.
std::string type_name(int type);

// Accepted images: CV_8UC1 (grey), CV_8UC3 (BGR) and CV_8UC4 (BGRA, the alpha channel is ignored). Any
// other depth is refused rather than scaled: a 16-bit image may hold 10, 12 or 16 significant bits, and
// only the caller knows which. Accepted masks: empty, or CV_8UC1 of the image's size (non-zero = use).
// Throws InputError; returns the grey CV_8UC1 image (a view of `image` when it already is grey).
cv::Mat checked_gray(const cv::Mat& image, const cv::Mat& mask);

// True when `image` is too small for any keypoint (see kMinImageSide); an empty image is.
bool too_small_for_features(const cv::Mat& image);

}  // namespace smartobj::core::vision
