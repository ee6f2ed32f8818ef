#include "core/vision/descriptor_cloud.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "core/vision/cloud_block.hpp"

namespace smartobj::core::vision {

cv::Mat DescriptorCloud::descriptor_matrix() const {
  const int bytes = method_descriptor_bytes(method);
  cv::Mat m(static_cast<int>(entries.size()), bytes, CV_8U);
  for (std::size_t i = 0; i < entries.size(); ++i)
    std::copy(entries[i].descriptor.begin(), entries[i].descriptor.end(), m.ptr<std::uint8_t>(static_cast<int>(i)));
  return m;
}

double descriptor_distance(const std::uint8_t* a, const std::uint8_t* b, int bytes, DescriptorNorm norm) {
  if (norm == DescriptorNorm::kHamming) {
    int bits = 0;
    for (int i = 0; i < bytes; ++i) bits += std::popcount(static_cast<unsigned>(a[i] ^ b[i]));
    return bits;
  }
  double s = 0;
  for (int i = 0; i < bytes; ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    s += d * d;
  }
  return std::sqrt(s);
}

void merge_view(DescriptorCloud& cloud, const FeatureSet& fs, const cv::Size& image_size, const cv::Mat& mask,
                double distance_m, std::uint8_t view_id, const CloudConfig& params) {
  CV_Assert(fs.method == cloud.method);
  const int bytes = method_descriptor_bytes(cloud.method);
  const double merge = cloud.norm() == DescriptorNorm::kL2 ? params.merge_l2 : params.merge_hamming;
  cv::Rect box(0, 0, image_size.width, image_size.height);
  if (!mask.empty() && cv::countNonZero(mask) > 0) box = cv::boundingRect(mask);
  const float cx = box.x + box.width * 0.5f, cy = box.y + box.height * 0.5f;

  // Strongest first, at most max_features_per_view.
  std::vector<int> order(fs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return fs.keypoints[static_cast<std::size_t>(a)].response > fs.keypoints[static_cast<std::size_t>(b)].response;
  });
  if (params.max_features_per_view > 0 && order.size() > static_cast<std::size_t>(params.max_features_per_view))
    order.resize(static_cast<std::size_t>(params.max_features_per_view));

  // Distinctiveness inside the view: repeated structure yields near-identical descriptors that the
  // ratio test would reject anyway, so they only waste bytes on the mote.
  std::vector<bool> ambiguous(order.size(), false);
  const double distinct = params.distinct_factor * merge;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j)
      if (descriptor_distance(fs.descriptors.ptr<std::uint8_t>(order[i]), fs.descriptors.ptr<std::uint8_t>(order[j]),
                              bytes, cloud.norm()) < distinct)
        ambiguous[i] = ambiguous[j] = true;

  const std::size_t before = cloud.entries.size();  // merge against earlier views only
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (ambiguous[i]) continue;
    const std::uint8_t* d = fs.descriptors.ptr<std::uint8_t>(order[i]);
    int hit = -1;
    double best = merge;
    for (std::size_t e = 0; e < before; ++e) {
      const double dist = descriptor_distance(d, cloud.entries[e].descriptor.data(), bytes, cloud.norm());
      if (dist < best) {
        best = dist;
        hit = static_cast<int>(e);
      }
    }
    if (hit >= 0) {
      auto& s = cloud.entries[static_cast<std::size_t>(hit)].support;
      if (s < 0xFFFF) ++s;
      continue;
    }
    const cv::KeyPoint& kp = fs.keypoints[static_cast<std::size_t>(order[i])];
    CloudEntry e;
    e.descriptor.assign(d, d + bytes);
    e.ref_dx = kp.pt.x - cx;
    e.ref_dy = kp.pt.y - cy;
    e.size = kp.size;
    e.angle_deg = kp.angle;
    e.response = kp.response;
    e.view_id = view_id;
    e.view_distance_m = static_cast<float>(distance_m);
    e.half_width = box.width * 0.5f;
    e.half_height = box.height * 0.5f;
    cloud.entries.push_back(std::move(e));
  }
}

void apply_budget(DescriptorCloud& cloud, std::size_t byte_budget) {
  if (byte_budget == 0) return;
  std::stable_sort(cloud.entries.begin(), cloud.entries.end(), [](const CloudEntry& a, const CloudEntry& b) {
    if (a.support != b.support) return a.support > b.support;
    return a.response > b.response;
  });
  const std::size_t per = block_size(cloud.method);
  const std::size_t keep = std::min(cloud.entries.size(), byte_budget / per);
  cloud.entries.resize(keep);
}

DescriptorCloud build_cloud(const std::vector<ReferenceView>& views, const FeatureExtractor& extractor,
                            const CloudConfig& params, std::vector<ReferenceViewReport>* report) {
  DescriptorCloud cloud;
  cloud.method = extractor.method();
  if (report) report->clear();
  for (std::size_t v = 0; v < views.size(); ++v) {
    const ReferenceView& view = views[v];
    const std::size_t before = cloud.size();
    const std::vector<FeatureSet> sets = extractor.extract_reference(view.image, view.mask);
    for (const FeatureSet& fs : sets)
      merge_view(cloud, fs, view.image.size(), view.mask, view.distance_m, static_cast<std::uint8_t>(v & 0xFF), params);
    if (report) report->push_back({sets.empty() ? 0 : sets.front().size(), cloud.size() - before});
  }
  apply_budget(cloud, params.byte_budget);
  return cloud;
}

}  // namespace smartobj::core::vision
