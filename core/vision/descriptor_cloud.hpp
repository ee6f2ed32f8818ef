#pragma once
// Descriptor clouds (paper section 4.2): the descriptors of all reference views of one object merged
// into one set, so a frame is matched once against the cloud rather than once per view.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/vision/features.hpp"

namespace smartobj::core::vision {

// One cloud descriptor and what the recogniser needs to turn a match into an object position,
// extent and distance.
struct CloudEntry {
  std::vector<std::uint8_t> descriptor;  // method_descriptor_bytes(method) bytes
  float ref_dx = 0, ref_dy = 0;          // keypoint minus object centre in its reference view (px)
  float size = 0;                        // keypoint diameter in the reference view (px)
  float angle_deg = 0;                   // keypoint orientation in the reference view
  float response = 0;
  std::uint8_t view_id = 0;
  float view_distance_m = 0;             // the reference view's depth of the object's centre (optical axis)
  float half_width = 0, half_height = 0; // object extent in the reference view (px)
  std::uint16_t support = 1;             // views in which this descriptor was seen (merge hits)
};

struct ReferenceView {
  cv::Mat image;            // CV_8UC1/CV_8UC3
  cv::Mat mask;             // optional CV_8UC1, non-zero on the object
  // Depth of the object's centre along the camera's optical axis when taken: what the view's image scale
  // measures (sim/camera/reference_views.hpp computes it from the view's geometry).
  double distance_m = 1.0;
  double yaw_rad = 0.0;     // viewpoint around the object (information only)
};

struct CloudConfig {
  // Merge: a new descriptor closer than this to one already in the cloud is a duplicate (its support
  // is counted on the kept one). L2 on uint8 SIFT-like vectors (norm ~512) and Hamming bits for binary
  // descriptors. Values chosen from bench_recognition --merge-stats (see bench/recognition/README.md):
  // the same physical point in views 30 deg apart is mostly within these, different points almost never.
  double merge_l2 = 150.0;
  double merge_hamming = 40.0;
  // Distinctiveness within one view: a descriptor whose nearest other descriptor in the same view
  // is closer than `distinct_factor x merge` is ambiguous (repeated pattern) and dropped with its twin.
  double distinct_factor = 1.0;
  // Byte budget of the whole cloud (0 = unlimited); each entry costs its block size.
  std::size_t byte_budget = 0;
  int max_features_per_view = 400;  // strongest responses per reference view
};

struct DescriptorCloud {
  Method method = Method::kMobif;
  std::vector<CloudEntry> entries;
  DescriptorNorm norm() const { return method_norm(method); }
  std::size_t size() const { return entries.size(); }
  // Descriptors as a CV_8U matrix, one row per entry (for the matcher).
  cv::Mat descriptor_matrix() const;
};

// Distance between two descriptors under the method's norm.
double descriptor_distance(const std::uint8_t* a, const std::uint8_t* b, int bytes, DescriptorNorm norm);

// Adds one view's features; object centre/extent from the mask (or the whole image). Incremental:
// a descriptor too similar to one already in the cloud is dropped and that entry's support grows.
void merge_view(DescriptorCloud& cloud, const FeatureSet& features, const cv::Size& image_size, const cv::Mat& mask,
                double distance_m, std::uint8_t view_id, const CloudConfig& params = {});

// Keeps the most useful entries that fit in `byte_budget`: usefulness = support (seen in many views,
// so likely seen again) first, then detector response (stable under noise and blur).
void apply_budget(DescriptorCloud& cloud, std::size_t byte_budget);

// A reference view with fewer features than this in its sharp set weakens the cloud without failing:
// the geometric check needs 5 agreeing correspondences out of those a frame matches.
inline constexpr std::size_t kFewReferenceFeatures = 20;

// What one reference view gave build_cloud, so that the caller can warn about a dim, flat or tiny view
// (the core reports, it does not print).
struct ReferenceViewReport {
  std::size_t features = 0;  // in the view's sharp feature set (the first of extract_reference)
  std::size_t entries = 0;   // cloud entries it added, before the byte budget
  bool sparse() const { return features < kFewReferenceFeatures; }
};

// The entry point for `smartobj cloud` and the co-simulator: extract, merge and budget. Throws InputError
// for a view the extractor refuses (input_check.hpp). `report`, when given, gets one line per view.
DescriptorCloud build_cloud(const std::vector<ReferenceView>& views, const FeatureExtractor& extractor,
                            const CloudConfig& params = {}, std::vector<ReferenceViewReport>* report = nullptr);

}  // namespace smartobj::core::vision
