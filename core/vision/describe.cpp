#include "core/vision/describe.hpp"

namespace smartobj::core::vision {

FeatureSet describe(const cv::Mat& image, Method method, const cv::Mat& mask) {
  return make_extractor(method)->extract(image, mask);
}

MatchResult match_cloud(const cv::Mat& image, const DescriptorCloud& cloud, const RecogniserConfig& config,
                        const BlurPrior* prior) {
  MatchResult out;
  out.features = make_extractor(cloud.method)->extract(image, cv::Mat(), prior);
  out.verdict = Recogniser(cloud, config).recognise(out.features, ports::CameraIntrinsics{}, &out.correspondences);
  return out;
}

ImageMatch match_images(const cv::Mat& reference, const cv::Mat& query, Method method, const cv::Mat& reference_mask,
                        const RecogniserConfig& config) {
  const auto extractor = make_extractor(method);
  ImageMatch out;
  out.reference = build_cloud({ReferenceView{reference, reference_mask, 1.0, 0.0}}, *extractor);
  out.features = extractor->extract(query);
  out.verdict = Recogniser(out.reference, config).recognise(out.features, ports::CameraIntrinsics{}, &out.correspondences);
  return out;
}

}  // namespace smartobj::core::vision
