#include "sim/cosim/descriptor_store.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

#include "core/vision/cloud_block.hpp"
#include "core/vision/features.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "sim/camera/reference_views.hpp"
#include "sim/cosim/block_file.hpp"
#include "sim/textures/texture_catalog.hpp"

namespace smartobj::sim::cosim {

namespace {

// FNV-1a, 64 bit: stable across platforms and runs (std::hash is neither).
class KeyHasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
  }
  void text(const std::string& s) {
    bytes(s.data(), s.size());
    bytes("|", 1);
  }
  // Numbers by their shortest exact decimal form, so the key does not depend on memory layout.
  void number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    text(buf);
  }
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
    return buf;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The object covers the pixels that differ from the neutral background.
cv::Mat object_mask(const cv::Mat& image, const cv::Scalar& background) {
  cv::Mat diff;
  cv::absdiff(image, background, diff);
  std::vector<cv::Mat> ch;
  cv::split(diff, ch);
  return (ch[0] > 8) | (ch[1] > 8) | (ch[2] > 8);
}

// Removes the temporary files ("<name>.partial-<pid>") of builders that died before renaming theirs (kill -9,
// a crash): a live process's file is left alone, so concurrent runs never delete each other's writes.
void remove_orphaned_partials(const std::filesystem::path& dir) {
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(".partial-");
    if (at == std::string::npos) continue;
    const std::string digits = name.substr(at + 9);
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) std::filesystem::remove(it->path(), ec);
  }
}

// Written to a name unique to this process, then renamed: concurrent builders each write their own file, and a
// reader never sees half of one. On failure nothing is left behind and `why` says what failed.
bool store_atomically(const std::filesystem::path& file, const std::string& text, std::string& why) {
  const std::filesystem::path temp =
      file.string() + ".partial-" + std::to_string(static_cast<unsigned long long>(::getpid()));
  std::error_code ec;
  {
    std::ofstream f(temp, std::ios::binary);
    f << text;
    f.flush();
    if (!f) {
      why = "cannot write " + temp.string();
      f.close();
      std::filesystem::remove(temp, ec);
      return false;
    }
  }
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    why = "cannot rename " + temp.string() + " to it: " + ec.message();
    std::filesystem::remove(temp, ec);
    return false;
  }
  return true;
}

std::string safe_name(const std::string& name) {
  std::string s;
  for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return s.substr(0, 40);
}

}  // namespace

std::optional<std::filesystem::path> default_cache_dir() {
  if (const char* d = std::getenv("SMARTOBJ_CACHE_DIR"); d && *d) return std::filesystem::path(d);
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::filesystem::path(d) / "smartobj";
  if (const char* d = std::getenv("HOME"); d && *d) return std::filesystem::path(d) / ".cache" / "smartobj";
  return std::nullopt;
}

std::string descriptor_key(const camera::Solid& o, const camera::CameraConfig& c, const scenario::DescriptorConfig& s) {
  KeyHasher h;
  h.text("smartobj descriptor cloud");
  h.number(kAlgorithmVersion);
  h.number(core::vision::kBlockVersion);
  h.number(static_cast<int>(o.shape));
  h.number(o.base_z);
  h.number(o.size_x);
  h.number(o.size_y);
  h.number(o.size_z);
  h.text(o.texture.builtin);
  h.number(static_cast<double>(o.texture.seed));
  if (!o.texture.builtin.empty()) {
    // The built-in texture's pixels, not only its name: a change to its recipe must not reuse old clouds.
    const cv::Mat img = textures::make_texture(o.texture.builtin, o.texture.seed);
    h.bytes(img.data, img.total() * img.elemSize());
  }
  h.text(o.texture.file.empty() ? std::string() : read_file(o.texture.file));
  if (!o.texture.image.empty()) {
    const cv::Mat img = o.texture.image.isContinuous() ? o.texture.image : o.texture.image.clone();
    h.bytes(img.data, img.total() * img.elemSize());
  }
  h.number(o.texture.flat ? 1 : 0);
  for (int i = 0; i < 3; ++i) h.number(o.texture.flat_bgr[i]);
  h.number(c.width);
  h.number(c.height);
  h.number(c.hfov_deg);
  h.number(c.k1);
  h.number(c.k2);
  h.number(c.mount.height);
  h.number(c.mount.pitch);
  h.number(c.near_m);
  h.number(c.far_m);
  h.number(static_cast<int>(s.method));
  for (double d : s.distances_m) h.number(d);
  h.number(std::round(s.step_rad * 180.0 / 3.14159265358979323846 * 1e6) / 1e6);  // degrees, as keyed before radians
  h.number(static_cast<double>(s.budget_bytes));
  return h.hex();
}

StoredBlocks build_descriptor_blocks(const camera::Solid& object, const camera::CameraConfig& camera,
                                     const scenario::DescriptorConfig& settings) {
  camera::ReferenceViewConfig options;
  camera::ReferenceViewRenderer renderer(object, camera, options);
  std::vector<core::vision::ReferenceView> views;
  for (const auto& v : renderer.render_ring(settings.distances_m, settings.step_rad * 180.0 / 3.14159265358979323846))
    views.push_back({v.image, object_mask(v.image, options.background_bgr), v.depth_m, v.bearing_rad});
  core::vision::CloudConfig params;
  params.byte_budget = settings.budget_bytes;
  const auto extractor = core::vision::make_extractor(settings.method);
  const core::vision::DescriptorCloud cloud = core::vision::build_cloud(views, *extractor, params);
  StoredBlocks out;
  out.views = views.size();
  for (const auto& b : core::vision::cloud_to_blocks(cloud)) out.blocks.push_back({b.sid, b.data});
  return out;
}

StoredBlocks descriptor_blocks(const camera::Solid& object, const camera::CameraConfig& camera,
                               const scenario::DescriptorConfig& settings,
                               const std::optional<std::filesystem::path>& cache_dir) {
  if (!cache_dir) return build_descriptor_blocks(object, camera, settings);
  const std::filesystem::path file =
      *cache_dir / (safe_name(object.name) + "-" + descriptor_key(object, camera, settings) + ".blocks");
  std::string problem;
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (std::filesystem::is_regular_file(status)) {
    const BlockFile cached = parse_block_file(read_file(file));
    problem = cached ? check_cloud_blocks(cached.blocks) : cached.error;
    if (problem.empty() && !cached.blocks.empty() &&
        core::vision::decode_block(cached.blocks.front().bytes).method != settings.method)
      problem = "its blocks are of another descriptor method than the scenario's";
    if (problem.empty()) {
      StoredBlocks out;
      out.blocks = cached.blocks;
      out.from_cache = true;
      out.cache_file = file.string();
      return out;
    }
  } else if (std::filesystem::exists(status)) {
    problem = "not a regular file";
  }
  StoredBlocks out = build_descriptor_blocks(object, camera, settings);
  if (!problem.empty()) out.cache_note = "descriptor cache " + file.string() + ": " + problem + "; rebuilt";
  std::filesystem::create_directories(*cache_dir, ec);
  if (ec) return out;  // no cache folder: still correct, only slower next time
  remove_orphaned_partials(*cache_dir);
  std::string why_not;
  if (store_atomically(file, format_block_file(out.blocks, "object " + object.name + ", " +
                                                                std::to_string(out.views) + " views"),
                       why_not)) {
    out.cache_file = file.string();
  } else {
    out.cache_note += (out.cache_note.empty() ? "descriptor cache " + file.string() + ": " : ", and ") +
                      "not stored (" + why_not + "); the cloud is used from memory";
  }
  return out;
}

}  // namespace smartobj::sim::cosim
