#include "sim/camera/frame_output.hpp"
#include "tests/support/scratch_dir.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace smartobj::sim::camera {
namespace {

namespace fs = std::filesystem;

// A moving disc, so the encoder has motion to code.
std::string write_clip(const std::string& name, cv::Size size, int frames, VideoCodec* codec = nullptr) {
  const std::string path = (smartobj::test::temp_path(name)).string();
  VideoRecorder video(path, 10.0, size);
  for (int i = 0; i < frames; ++i) {
    cv::Mat img(size, CV_8UC3, cv::Scalar(200, 180, 40));
    cv::circle(img, {4 * i, size.height / 2}, 8, cv::Scalar(0, 0, 0), cv::FILLED);
    video.write(img);
  }
  if (codec) *codec = video.codec();
  return video.path();
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(VideoRecorder, FileHoldsTheCodecTheRecorderClaims) {
  VideoCodec codec{};
  const std::string path = write_clip("smartobj_codec_test.mp4", {96, 64}, 12, &codec);
  cv::VideoCapture in(path);
  ASSERT_TRUE(in.isOpened()) << path;
  EXPECT_EQ(static_cast<int>(in.get(cv::CAP_PROP_FOURCC)), codec_fourcc(codec)) << codec_name(codec);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_COUNT), 12);
  EXPECT_EQ(fs::path(path).extension() == ".mp4", codec != VideoCodec::kMjpeg);
  in.release();
  fs::remove(path);
}

TEST(VideoRecorder, SameFramesGiveTheSameBytes) {
  const std::string a = write_clip("smartobj_determinism_a.mp4", {128, 96}, 20);
  const std::string b = write_clip("smartobj_determinism_b.mp4", {128, 96}, 20);
  const std::string bytes = bytes_of(a);
  EXPECT_FALSE(bytes.empty());
  EXPECT_EQ(bytes, bytes_of(b));
  fs::remove(a);
  fs::remove(b);
}

TEST(VideoRecorder, OddFrameSizeIsPaddedToEvenAndEncoded) {
  VideoCodec codec{};
  const std::string path = write_clip("smartobj_odd_size.mp4", {95, 63}, 6, &codec);
  cv::VideoCapture in(path);
  ASSERT_TRUE(in.isOpened());
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 96);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_HEIGHT), 64);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_COUNT), 6);
  in.release();
  fs::remove(path);
}

TEST(CodecFallbackNotice, NamesEachVideoThatIsNotH264AndIsSilentOtherwise) {
  EXPECT_EQ(codec_fallback_notice({{"camera.mp4", VideoCodec::kH264}, {"map.mp4", VideoCodec::kH264}}), "");
  const std::string notice = codec_fallback_notice({{"camera.mp4", VideoCodec::kMpeg4}, {"map.mp4", VideoCodec::kH264},
                                                    {"other.avi", VideoCodec::kMjpeg}});
  EXPECT_NE(notice.find("no H.264 encoder"), std::string::npos);
  EXPECT_NE(notice.find("camera.mp4 as MPEG-4 Part 2 (mp4v)"), std::string::npos);
  EXPECT_NE(notice.find("other.avi as Motion-JPEG"), std::string::npos);
  EXPECT_EQ(notice.find("map.mp4"), std::string::npos);
  EXPECT_EQ(notice.find('\n'), std::string::npos);  // one line
}

}  // namespace
}  // namespace smartobj::sim::camera
