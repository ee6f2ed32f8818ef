#pragma once
// Ratio-test matching of a frame against a cloud (paper section 4.3): for each frame descriptor the
// two nearest cloud descriptors y1, y2 under the method's norm; accepted when d1/d2 < ratio.
#include <memory>
#include <vector>

#include <opencv2/features2d.hpp>

#include "core/vision/descriptor_cloud.hpp"

namespace smartobj::core::vision {

enum class MatcherBackend {
  kBruteForce,  // exact; the default: clouds are small (a mote holds tens to hundreds of blocks), where
                // brute force is as fast as FLANN and never misses a neighbour (bench: --matcher-stats)
  kFlann,       // randomised kd-trees (L2) / LSH (Hamming): approximate, pays off for large clouds only
};

struct MatchConfig {
  double ratio = 0.49;  // the paper's value
  // The paper's 0.49 is 0.7 squared: implementations of the SIFT ratio test commonly compare squared
  // distances (Lowe's own demo does), and 0.49 on plain distances is far stricter than any published
  // use. Default: the ratio applies to squared distances (d1/d2 < 0.7); false = plain distances
  // (d1/d2 < 0.49). Both measured in bench/recognition/README.md.
  bool squared_ratio = true;
  int early_stop = 0;   // stop once this many correspondences are found (0 = match the whole frame)
  MatcherBackend backend = MatcherBackend::kBruteForce;
  // The ratio test asks "is y1 unambiguous?". A cloud holds the same place of the object several
  // times (views, distances, blur levels) with descriptors just beyond the merge threshold: such a
  // y2 is no ambiguity, both predict the same object position. With this on, y2 is the nearest
  // neighbour at another place (normalised offset from the object centre differs by > 6 % of the
  // object's half extent); off = the paper's literal 2-NN.
  bool distinct_second = true;
};

struct Correspondence {
  int query = 0;   // index into the frame's FeatureSet
  int cloud = 0;   // index into the cloud's entries
  float distance = 0;
};

// Prepared once per cloud (descriptor matrix, index), then used for many frames.
class CloudMatcher {
 public:
  CloudMatcher(const DescriptorCloud& cloud, MatcherBackend backend);
  const DescriptorCloud& cloud() const { return *cloud_; }
  // Frame descriptors are visited strongest response first, so an early stop keeps the best ones.
  // `start` lets the caller resume after an early stop (the number of frame descriptors already visited
  // is returned in `visited`).
  std::vector<Correspondence> match(const FeatureSet& frame, const MatchConfig& params, std::size_t start,
                                    std::size_t& visited) const;
  std::vector<Correspondence> match(const FeatureSet& frame, const MatchConfig& params) const {
    std::size_t visited = 0;
    return match(frame, params, 0, visited);
  }

 private:
  static constexpr int kNeighbours = 6;
  static constexpr float kSamePlace = 0.06f;
  bool same_place(int a, int b) const;
  const DescriptorCloud* cloud_;
  std::vector<cv::Point2f> place_;  // entry offset / object half extent
  MatcherBackend backend_;
  cv::Mat train_;  // CV_32F for L2, CV_8U for Hamming
  cv::Ptr<cv::DescriptorMatcher> matcher_;
};

}  // namespace smartobj::core::vision
