#include "sim/textures/texture_catalog.hpp"
#include "tests/support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace smartobj::sim::textures {
namespace {

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(TextureCatalog, HasTwelveSmartTypesWithLookalikesAndMaterials) {
  int smart = 0, lookalike = 0, material = 0;
  for (const auto& t : builtin_textures()) {
    smart += t.kind == TextureKind::kSmart;
    lookalike += t.kind == TextureKind::kLookalike;
    material += t.kind == TextureKind::kMaterial;
  }
  EXPECT_GE(smart, 12);
  EXPECT_EQ(lookalike, smart);
  EXPECT_GE(material, 6);
  EXPECT_TRUE(is_builtin_texture("cereal_box_lookalike"));
  EXPECT_TRUE(is_builtin_texture("floor_tiles"));
}

TEST(TextureCatalog, EveryTextureIsDeterministicBgr) {
  for (const auto& name : builtin_texture_names()) {
    const cv::Mat a = make_texture(name), b = make_texture(name);
    ASSERT_EQ(a.type(), CV_8UC3) << name;
    EXPECT_TRUE(same_bytes(a, b)) << name;
  }
  EXPECT_FALSE(same_bytes(make_texture("mug", 0), make_texture("mug", 1)));
}

TEST(TextureCatalog, LookalikeSharesColoursButNotPattern) {
  const cv::Mat smart = make_texture("cereal_box"), look = make_texture("cereal_box_lookalike");
  ASSERT_EQ(smart.size(), look.size());
  EXPECT_FALSE(same_bytes(smart, look));
  // Same palette: the mean colours are close (the patterns are not).
  const cv::Scalar d = cv::mean(smart) - cv::mean(look);
  EXPECT_LT(std::sqrt(d.dot(d)), 40.0);
}

// Smart textures must give a keypoint detector plenty to work with; materials much less.
TEST(TextureCatalog, SmartTexturesAreFeatureRich) {
  auto detector = cv::SIFT::create();
  for (const auto& t : builtin_textures()) {
    if (t.kind != TextureKind::kSmart) continue;
    std::vector<cv::KeyPoint> kps;
    detector->detect(make_texture(t.name), kps);
    EXPECT_GE(kps.size(), 150u) << t.name;
  }
}

// ... and keep it at the size the robot sees them. A smart object 0.3 m across and tall, 2 m from the
// 90-degree, 640-pixel camera, spans about 50 x 50 px, and a cylinder shows half its texture's width
// there: the texture is sampled down to 96 x 50 px. Detail finer than that (thin outlines, shapes a few
// grey levels from their background) is gone in every frame, and the object cannot be recognised from it
// however rich the full-size texture is (plant_pot's first design: 23 here, the others 85-520).
TEST(TextureCatalog, SmartTexturesKeepDetailAtMissionDistance) {
  auto detector = cv::SIFT::create();
  for (const auto& t : builtin_textures()) {
    if (t.kind != TextureKind::kSmart) continue;
    cv::Mat small, grey;
    cv::resize(make_texture(t.name), small, cv::Size(96, 50), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, grey, cv::COLOR_BGR2GRAY);
    cv::resize(grey, grey, cv::Size(), 4.0, 4.0, cv::INTER_LINEAR);  // SIFT's smallest scale is ~1.6 px
    std::vector<cv::KeyPoint> kps;
    detector->detect(grey, kps);
    EXPECT_GE(kps.size(), 60u) << t.name;
  }
}

TEST(TextureCatalog, UnknownNameAndMissingFileAreClearErrors) {
  try {
    make_texture("no_such_texture");
    FAIL();
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_texture"), std::string::npos);
  }
  try {
    load_texture_image("/nonexistent/dir/label.png");
    FAIL();
  } catch (const TextureError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/label.png"), std::string::npos);
  }
  const auto junk = smartobj::test::temp_path("smartobj_not_an_image.png");
  std::ofstream(junk) << "not an image";
  EXPECT_THROW(load_texture_image(junk.string()), TextureError);
  std::filesystem::remove(junk);
}

TEST(TextureCatalog, LoadsUserImage) {
  const auto path = smartobj::test::temp_path("smartobj_user_texture.png");
  ASSERT_TRUE(cv::imwrite(path.string(), make_texture("book")));
  EXPECT_TRUE(same_bytes(load_texture_image(path.string()), make_texture("book")));
  std::filesystem::remove(path);
}


// The photographs the scenarios wrap objects in (assets/README.md): PNG and JPEG, odd widths, up to 1000 px,
// one of them with a colour profile libpng warns about; each must decode to BGR at its own size.
TEST(TextureCatalog, LoadsThePhotographsTheScenariosUse) {
  const std::string dir = "/usr/lib/python3/dist-packages/skimage/data/";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "python3-skimage is not installed (.ci/setup.sh installs it)";
  const struct {
    const char* file;
    int width, height;
  } photos[] = {{"coffee.png", 600, 400}, {"chelsea.png", 451, 300}, {"rocket.jpg", 640, 427},
                {"astronaut.png", 512, 512}, {"hubble_deep_field.jpg", 1000, 872}};
  for (const auto& p : photos) {
    const cv::Mat img = load_texture_image(dir + p.file);
    EXPECT_EQ(img.type(), CV_8UC3) << p.file;
    EXPECT_EQ(img.cols, p.width) << p.file;
    EXPECT_EQ(img.rows, p.height) << p.file;
  }
}

}  // namespace
}  // namespace smartobj::sim::textures
