// merge checks every input before it writes anything: a damaged batch.json, variant.json or metrics.json is an
// error naming that file, and the output folder is left as it was.
#include "sim/batch/merge.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "sim/batch/layout.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::batch {
namespace {

// A batch folder of one variant with finished runs of the given seeds.
fs::path make_batch(const fs::path& dir, std::initializer_list<int> seeds) {
  write_variant_info(dir, Variant{"base", {}, 0});
  write_file_atomic(dir / "batch.json", "{\"scenario_fnv1a\": \"0123\", \"duration_s\": 2}\n");
  for (int seed : seeds)
    write_file_atomic(run_path(dir, "base", static_cast<std::uint64_t>(seed)) / "metrics.json", "{\"seed\": " + std::to_string(seed) + "}\n");
  return dir;
}

std::string merge_error(const std::vector<fs::path>& inputs, const fs::path& out) {
  try {
    merge_dirs(inputs, out);
  } catch (const MergeInputError& e) {
    return e.what();
  }
  return "";
}

bool holds_runs(const fs::path& out) {
  std::error_code ec;
  return fs::exists(run_path(out, "base", 1), ec) || fs::exists(run_path(out, "base", 2), ec);
}

TEST(Merge, GoodShardsAreCopied) {
  test::ScratchDir dir;
  const fs::path a = make_batch(dir.path() / "a", {1}), b = make_batch(dir.path() / "b", {2});
  const MergeReport r = merge_dirs({a, b}, dir.path() / "out");
  EXPECT_EQ(r.copied, 2u);
  EXPECT_TRUE(run_done(run_path(dir.path() / "out", "base", 2)));
}

TEST(Merge, AGarbageBatchJsonIsNamedAndNothingIsCopied) {
  test::ScratchDir dir;
  const fs::path a = make_batch(dir.path() / "a", {1}), b = make_batch(dir.path() / "b", {2});
  for (const std::string garbage : {"\x7f" "ELF\x01 not json", "[1, 2]", "{\"scenario_fnv1a\": 7}"}) {
    std::ofstream(b / "batch.json", std::ios::trunc) << garbage;
    const std::string error = merge_error({a, b}, dir.path() / "out");
    EXPECT_NE(error.find((b / "batch.json").string()), std::string::npos) << garbage << ": " << error;
    EXPECT_FALSE(holds_runs(dir.path() / "out")) << garbage;
    EXPECT_FALSE(fs::exists(dir.path() / "out" / "batch.json")) << garbage;
  }
}

// The damaged file is in the last input: the runs of the first must not be copied before it is found.
TEST(Merge, AGarbageMetricsJsonIsNamedBeforeAnythingIsCopied) {
  test::ScratchDir dir;
  const fs::path a = make_batch(dir.path() / "a", {1}), b = make_batch(dir.path() / "b", {2});
  const fs::path bad = run_path(b, "base", 2) / "metrics.json";
  std::ofstream(bad, std::ios::trunc) << "{\"seed\": 2, \"cut";
  const std::string error = merge_error({a, b}, dir.path() / "out");
  EXPECT_NE(error.find(bad.string() + ": not valid JSON"), std::string::npos) << error;
  EXPECT_FALSE(holds_runs(dir.path() / "out"));
}

TEST(Merge, AGarbageVariantJsonAndAFolderWithoutRunsAreNamed) {
  test::ScratchDir dir;
  const fs::path a = make_batch(dir.path() / "a", {1}), b = make_batch(dir.path() / "b", {2});
  std::ofstream(runs_root(b) / "base" / "variant.json", std::ios::trunc) << "nonsense";
  EXPECT_NE(merge_error({a, b}, dir.path() / "out").find((runs_root(b) / "base" / "variant.json").string()),
            std::string::npos);
  fs::create_directories(dir.path() / "empty");
  EXPECT_NE(merge_error({a, dir.path() / "empty"}, dir.path() / "out").find("not a batch folder"), std::string::npos);
  EXPECT_FALSE(holds_runs(dir.path() / "out"));
}

}  // namespace
}  // namespace smartobj::sim::batch
