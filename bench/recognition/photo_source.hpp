#pragma once
// Real photographs as objects: scikit-image's sample images as Debian ships them (python3-skimage,
// /usr/lib/python3/dist-packages/skimage/data/; CC0 or public domain, credited in assets/README.md),
// pasted at several scales and slants into other sample photographs with photograph distractors. The
// blur is a known PSF applied to the whole frame: a box of `blur_px` along one of 8 directions (frame
// index mod 8, so a run over frames averages over directions), or a defocus disc of radius `blur_px`;
// then sensor noise (sigma 1 grey level) and 8-bit quantisation. The odometry prior is the true blur,
// the true blur with 10 % length and 5 deg axis error, or a wrong one (the axis turned by 90 deg).
#include <cstdint>
#include <string>

#include "bench/recognition/frame_source.hpp"

namespace smartobj::bench::recognition {

enum class PhotoBlur { kMotion, kDefocus };
enum class PriorQuality { kTrue, kNoisy, kWrong };

struct PhotoConfig {
  std::uint64_t seed = 1;
  std::string data_dir = "/usr/lib/python3/dist-packages/skimage/data";
  PhotoBlur blur = PhotoBlur::kMotion;
  PriorQuality prior = PriorQuality::kNoisy;
  double positive_fraction = 0.75;  // frames showing an object
  int objects = 6;                  // the first n of the object photographs (brick wall first)
};

class PhotoFrameSource final : public FrameSource {
 public:
  // Throws std::runtime_error naming the file when a photograph cannot be read.
  explicit PhotoFrameSource(PhotoConfig params);
  const std::vector<ObjectModel>& objects() const override { return objects_; }
  TestFrame frame(int index, double blur_px) const override;
  // The direction of frame `index`'s motion blur (rad).
  static double direction(int index);

 private:
  PhotoConfig params_;
  std::vector<cv::Mat> object_photos_;
  std::vector<cv::Mat> background_photos_;
  std::vector<ObjectModel> objects_;
};

}  // namespace smartobj::bench::recognition
