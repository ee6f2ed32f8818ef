#include "sim/cosim/cloud_progress.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace smartobj::sim::cosim {
namespace {

StoredBlocks blocks(bool from_cache, std::size_t count, std::string cache_file) {
  StoredBlocks b;
  b.blocks.resize(count);
  b.views = from_cache ? 0 : 36;
  b.from_cache = from_cache;
  b.cache_file = std::move(cache_file);
  return b;
}

// Seconds vary, so they are cut out: "built in 0.0 s" -> "built in T s".
std::string without_seconds(std::string text) {
  for (std::size_t at = text.find(" in "); at != std::string::npos; at = text.find(" in ", at + 1)) {
    const std::size_t end = text.find(" s", at + 4);
    if (end != std::string::npos) text.replace(at + 4, end - at - 4, "T");
  }
  return text;
}

TEST(CloudProgress, ReportsEachBuiltCloudAndATotalButNothingReadFromTheCache) {
  std::ostringstream out;
  CloudProgress progress(&out, 3);
  EXPECT_EQ(progress.fetch("mug", [] { return blocks(true, 4, "/c/aa.blocks"); }).blocks.size(), 4u);
  progress.fetch("teapot", [] { return blocks(false, 7, "/c/bb.blocks"); });
  progress.fetch("shoe", [] { return blocks(false, 2, "/c/cc.blocks"); });
  progress.finish();
  EXPECT_EQ(without_seconds(out.str()),
            "descriptor cloud 2/3 (teapot): 36 views, 7 blocks, built in T s\n"
            "descriptor cloud 3/3 (shoe): 36 views, 2 blocks, built in T s\n"
            "descriptor clouds: 2 of 3 built in T s, cached in /c for later runs\n");
}

TEST(CloudProgress, AllFromTheCacheOrNoStreamIsSilentAndAnUncachedBuildSaysHowToKeepIt) {
  std::ostringstream out;
  CloudProgress cached(&out, 1);
  cached.fetch("mug", [] { return blocks(true, 4, "/c/aa.blocks"); });
  cached.finish();
  EXPECT_EQ(out.str(), "");
  CloudProgress silent(nullptr, 1);
  EXPECT_EQ(silent.fetch("mug", [] { return blocks(false, 4, ""); }).blocks.size(), 4u);
  silent.finish();
  CloudProgress uncached(&out, 1);
  uncached.fetch("mug", [] { return blocks(false, 4, ""); });
  uncached.finish();
  EXPECT_EQ(without_seconds(out.str()),
            "descriptor cloud 1/1 (mug): 36 views, 4 blocks, built in T s\n"
            "descriptor clouds: 1 of 1 built in T s (no cache folder: set SMARTOBJ_CACHE_DIR or HOME to keep them)\n");
}

// A damaged cache file is reported before the cloud rebuilt in its place.
TEST(CloudProgress, SaysWhichCacheFileWasDamagedAndWhy) {
  std::ostringstream out;
  CloudProgress progress(&out, 1);
  progress.fetch("mug", [] {
    StoredBlocks b = blocks(false, 3, "/c/aa.blocks");
    b.cache_note = "descriptor cache /c/aa.blocks: line 9: no closing 'end,count' line (the file was cut short); rebuilt";
    return b;
  });
  EXPECT_EQ(without_seconds(out.str()).substr(0, out.str().find('\n') + 1),
            "descriptor cache /c/aa.blocks: line 9: no closing 'end,count' line (the file was cut short); rebuilt\n");
}

}  // namespace
}  // namespace smartobj::sim::cosim
