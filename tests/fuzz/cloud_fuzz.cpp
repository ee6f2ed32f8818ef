// libFuzzer target: what a mote's descriptor blocks can do to the robot once the radio layer has delivered
// them intact. protocol_fuzz covers the packets; here the bytes inside the blocks are the attacker's, with a
// valid header and CRC when the input asks for them, so decoding gets past the checks a radio error fails
// and the recogniser meets whatever geometry the mote claims (huge offsets, tiny sizes, zero extents).
// Input layout:
//   [method u8, taken mod 4] [frame scale u8] then blocks, repeated until the bytes run out:
//   [flags u8] [block_size(method) bytes, fewer at the end]
//   flags bit 0: write a valid version, method and descriptor length; bit 1: write a valid CRC;
//   bit 2: drop (flags >> 4) trailing bytes first (wrong lengths).
// Properties checked (abort = finding): every block is either decoded or rejected with a reason; a decoded
// block re-encodes to exactly its bytes (the format is canonical); recognition against the decoded cloud of
// a frame made from the cloud's own descriptors never throws and reports finite, consistent results.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/robot/object_sighting.hpp"
#include "core/vision/cloud_block.hpp"
#include "core/vision/recogniser.hpp"

namespace vision = smartobj::core::vision;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

std::vector<vision::Block> blocks_from(const std::uint8_t* data, std::size_t size, vision::Method method) {
  std::vector<vision::Block> blocks;
  const std::size_t full = vision::block_size(method);
  std::size_t at = 2;
  while (at < size && blocks.size() < 64) {
    const std::uint8_t flags = data[at++];
    const std::size_t n = std::min(full, size - at);
    std::vector<std::uint8_t> b(data + at, data + at + n);
    at += n;
    if ((flags & 4) != 0) b.resize(b.size() - std::min<std::size_t>(b.size(), flags >> 4));
    if ((flags & 1) != 0 && b.size() >= 3) {
      b[0] = vision::kBlockVersion;
      b[1] = static_cast<std::uint8_t>(method);
      b[2] = static_cast<std::uint8_t>(vision::method_descriptor_bytes(method));
    }
    if ((flags & 2) != 0 && b.size() >= 2) {
      const std::uint16_t crc = vision::crc16_ccitt(b.data(), b.size() - 2);
      b[b.size() - 2] = static_cast<std::uint8_t>(crc & 0xFF);
      b[b.size() - 1] = static_cast<std::uint8_t>(crc >> 8);
    }
    blocks.push_back({static_cast<std::uint16_t>(blocks.size()), std::move(b)});
  }
  return blocks;
}

// A frame showing the cloud's own descriptors where the cloud says they sit around the object, so the
// ratio test passes and the geometric check runs on the mote's claimed geometry.
vision::FeatureSet frame_from(const vision::DescriptorCloud& cloud, double scale) {
  vision::FeatureSet f;
  f.method = cloud.method;
  const int bytes = vision::method_descriptor_bytes(cloud.method);
  f.descriptors = cv::Mat(static_cast<int>(cloud.size()), bytes, CV_8U);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const vision::CloudEntry& e = cloud.entries[i];
    f.keypoints.emplace_back(static_cast<float>(320 + scale * e.ref_dx), static_cast<float>(240 + scale * e.ref_dy),
                             static_cast<float>(scale * e.size), e.angle_deg, static_cast<float>(i));
    for (int j = 0; j < bytes; ++j) f.descriptors.at<std::uint8_t>(static_cast<int>(i), j) = e.descriptor[static_cast<std::size_t>(j)];
  }
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const auto method = static_cast<vision::Method>(data[0] % 4);
  const double scale = 0.25 + data[1] / 64.0;  // 0.25 .. 4.2: the frame sees the object nearer or farther
  const std::vector<vision::Block> blocks = blocks_from(data, size, method);
  try {
    const vision::CloudDecode decoded = vision::cloud_from_blocks(blocks);
    check(decoded.cloud.size() + decoded.rejected.size() == blocks.size());
    for (const auto& why : decoded.rejected) check(!why.empty());
    std::size_t next = 0;
    for (const auto& b : blocks) {
      const vision::BlockDecode d = vision::decode_block(b.data);
      if (!d.ok || d.method != decoded.cloud.method) continue;
      check(next < decoded.cloud.size());
      const vision::CloudEntry& e = decoded.cloud.entries[next++];
      check(e.descriptor.size() == static_cast<std::size_t>(vision::method_descriptor_bytes(d.method)));
      check(e.size > 0 && e.view_distance_m > 0);
      check(vision::encode_block(d.method, e) == b.data);
    }
    check(next == decoded.cloud.size());
    if (decoded.cloud.size() == 0) return 0;

    smartobj::core::ports::CameraIntrinsics k;
    k.fx = k.fy = 320;
    k.cx = 319.5;
    k.cy = 239.5;
    k.width = 640;
    k.height = 480;
    const vision::Recogniser recogniser(decoded.cloud);
    const vision::Recognition r = recogniser.recognise(frame_from(decoded.cloud, scale), k);
    check(r.inliers >= 0 && r.inliers <= r.correspondences);
    check(r.inlier_points.size() == static_cast<std::size_t>(r.inliers) || r.inliers == 0);
    check(r.confidence >= 0 && r.confidence < 1);
    if (r.present) {
      check(std::isfinite(r.centre.x) && std::isfinite(r.centre.y) && std::isfinite(r.bearing_rad));
      check(!(r.distance_m < 0));
      smartobj::core::robot::CameraMount2D mount;
      const smartobj::core::common::Point2D p = smartobj::core::robot::sighted_position({1, 2, 0.3}, mount, r, k);
      if (smartobj::core::robot::plausible_sighting(r, k)) check(std::isfinite(p.x) && std::isfinite(p.y));
    }
  } catch (...) {
    std::abort();  // nothing a mote sends may throw out of the robot's decoding and recognition
  }
  return 0;
}
