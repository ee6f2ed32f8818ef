#include "sim/cosim/descriptor_store.hpp"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

#include "core/vision/cloud_block.hpp"
#include "core/vision/descriptor_cloud.hpp"
#include "sim/camera/reference_views.hpp"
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

std::string hex_bytes(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  s.reserve(bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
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

std::string format_block_file(const std::vector<core::mote::DescriptorBlock>& blocks, const std::string& comment) {
  std::ostringstream out;
  out << "# smartobj descriptor blocks: sid,hex bytes (core/vision/cloud_block.hpp, format v"
      << static_cast<int>(core::vision::kBlockVersion) << ")\n";
  if (!comment.empty()) out << "# " << comment << "\n";
  out << "sid,data\n";
  for (const auto& b : blocks) out << b.sid << "," << hex_bytes(b.bytes) << "\n";
  return out.str();
}

std::optional<std::vector<core::mote::DescriptorBlock>> parse_block_file(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool header = false;
  std::vector<core::mote::DescriptorBlock> blocks;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "sid,data") return std::nullopt;
      header = true;
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string::npos || comma == 0 || comma > 5) return std::nullopt;
    unsigned long sid = 0;
    for (std::size_t i = 0; i < comma; ++i) {
      if (!std::isdigit(static_cast<unsigned char>(line[i]))) return std::nullopt;
      sid = sid * 10 + static_cast<unsigned long>(line[i] - '0');
    }
    const std::string hex = line.substr(comma + 1);
    if (sid > 65535 || hex.empty() || hex.size() % 2 != 0) return std::nullopt;
    core::mote::DescriptorBlock b;
    b.sid = static_cast<std::uint16_t>(sid);
    for (std::size_t i = 0; i < hex.size(); i += 2) {
      const int hi = hex_digit(hex[i]), lo = hex_digit(hex[i + 1]);
      if (hi < 0 || lo < 0) return std::nullopt;
      b.bytes.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    }
    blocks.push_back(std::move(b));
  }
  if (!header) return std::nullopt;
  return blocks;
}

StoredBlocks descriptor_blocks(const camera::Solid& object, const camera::CameraConfig& camera,
                               const scenario::DescriptorConfig& settings,
                               const std::optional<std::filesystem::path>& cache_dir) {
  if (!cache_dir) return build_descriptor_blocks(object, camera, settings);
  const std::filesystem::path file =
      *cache_dir / (safe_name(object.name) + "-" + descriptor_key(object, camera, settings) + ".blocks");
  std::error_code ec;
  if (std::filesystem::is_regular_file(file, ec)) {
    if (auto blocks = parse_block_file(read_file(file))) {
      StoredBlocks out;
      out.blocks = std::move(*blocks);
      out.from_cache = true;
      out.cache_file = file.string();
      return out;
    }
  }
  StoredBlocks out = build_descriptor_blocks(object, camera, settings);
  std::filesystem::create_directories(*cache_dir, ec);
  if (ec) return out;  // no cache folder: still correct, only slower next time
  // A name unique to this process: concurrent builders each write their own file and rename it.
  const std::filesystem::path temp =
      file.string() + ".partial-" + std::to_string(static_cast<unsigned long long>(::getpid()));
  {
    std::ofstream f(temp, std::ios::binary);
    f << format_block_file(out.blocks, "object " + object.name + ", " + std::to_string(out.views) + " views");
    if (!f) return out;
  }
  std::filesystem::rename(temp, file, ec);
  if (!ec) out.cache_file = file.string();
  return out;
}

}  // namespace smartobj::sim::cosim
