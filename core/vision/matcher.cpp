#include "core/vision/matcher.hpp"

#include <algorithm>
#include <numeric>

#include <opencv2/flann.hpp>

namespace smartobj::core::vision {

CloudMatcher::CloudMatcher(const DescriptorCloud& cloud, MatcherBackend backend) : cloud_(&cloud), backend_(backend) {
  const cv::Mat u8 = cloud.descriptor_matrix();
  const bool l2 = cloud.norm() == DescriptorNorm::kL2;
  if (l2) u8.convertTo(train_, CV_32F);
  else train_ = u8;
  if (backend_ == MatcherBackend::kFlann && train_.rows >= 2) {
    if (l2) {
      matcher_ = cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::KDTreeIndexParams>(4),
                                                    cv::makePtr<cv::flann::SearchParams>(64));
    } else {
      matcher_ = cv::makePtr<cv::FlannBasedMatcher>(cv::makePtr<cv::flann::LshIndexParams>(6, 12, 1),
                                                    cv::makePtr<cv::flann::SearchParams>(64));
    }
  } else {
    matcher_ = cv::BFMatcher::create(l2 ? cv::NORM_L2 : cv::NORM_HAMMING);
  }
  for (const auto& e : cloud.entries)
    place_.emplace_back(e.ref_dx / std::max(e.half_width, 1.0f), e.ref_dy / std::max(e.half_height, 1.0f));
  if (train_.rows >= 2) {
    matcher_->add(std::vector<cv::Mat>{train_});
    matcher_->train();
  }
}

bool CloudMatcher::same_place(int a, int b) const {
  const cv::Point2f d = place_[static_cast<std::size_t>(a)] - place_[static_cast<std::size_t>(b)];
  return d.dot(d) < kSamePlace * kSamePlace;
}

std::vector<Correspondence> CloudMatcher::match(const FeatureSet& frame, const MatchConfig& params, std::size_t start,
                                                std::size_t& visited) const {
  std::vector<Correspondence> out;
  visited = start;
  if (train_.rows < 2 || frame.size() == 0) {
    visited = frame.size();
    return out;
  }
  CV_Assert(frame.method == cloud_->method);
  std::vector<int> order(frame.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return frame.keypoints[static_cast<std::size_t>(a)].response > frame.keypoints[static_cast<std::size_t>(b)].response;
  });
  // Chunks keep the early stop cheap without calling the matcher once per descriptor.
  constexpr std::size_t kChunk = 64;
  const bool l2 = cloud_->norm() == DescriptorNorm::kL2;
  while (visited < order.size()) {
    const std::size_t end = std::min(order.size(), visited + kChunk);
    cv::Mat q(static_cast<int>(end - visited), frame.descriptors.cols, frame.descriptors.type());
    for (std::size_t i = visited; i < end; ++i) frame.descriptors.row(order[i]).copyTo(q.row(static_cast<int>(i - visited)));
    if (l2) q.convertTo(q, CV_32F);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher_->knnMatch(q, knn, params.distinct_second ? kNeighbours : 2);
    for (std::size_t i = 0; i < knn.size(); ++i) {
      if (knn[i].size() < 2) continue;
      const auto& a = knn[i][0];
      // y2: the nearest neighbour that is another place on the object. The last neighbour examined
      // bounds it from below when all of them are the same place.
      const cv::DMatch* b = &knn[i].back();
      for (std::size_t j = 1; j < knn[i].size(); ++j)
        if (!params.distinct_second || !same_place(a.trainIdx, knn[i][j].trainIdx)) {
          b = &knn[i][j];
          break;
        }
      const double d1 = a.distance, d2 = b->distance;
      const bool accept = params.squared_ratio ? d1 * d1 < params.ratio * d2 * d2 : d1 < params.ratio * d2;
      if (accept) out.push_back({order[visited + i], a.trainIdx, a.distance});
    }
    visited = end;
    if (params.early_stop > 0 && static_cast<int>(out.size()) >= params.early_stop) break;
  }
  return out;
}

}  // namespace smartobj::core::vision
