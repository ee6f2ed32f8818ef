#pragma once
// The manufacturer's side of PAPER.md 4.2, once per smart object: reference views rendered by the
// simulator all around the object, their descriptors merged into one cloud within the mote's byte budget,
// and the cloud cut into the blocks the mote stores. Building takes seconds per object, so the blocks are
// cached on disk under a key made of everything they depend on (object shape and texture, camera optics and
// mount, extractor, views, budget, block format, and kAlgorithmVersion for the code itself): runs with the
// same inputs share them, and a changed input can never pick up a stale cloud.
//
// Cache folder: $SMARTOBJ_CACHE_DIR, else $XDG_CACHE_HOME/smartobj, else $HOME/.cache/smartobj; when none can
// be created the blocks are built in memory every time. Files are written to a temporary name and renamed,
// so concurrent runs (smartobj mc workers) never read a half-written cloud. A file is used only when it is
// whole and every block checks (sim/cosim/block_file.hpp: closing count, SID order, CRCs, one method, the
// scenario's method); otherwise the cloud is rebuilt and StoredBlocks::cache_note names the file and the reason.
// Temporary files of builders that were killed are removed by the next build.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/mote/mote_config.hpp"
#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"
#include "sim/cosim/block_file.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

// Bump when the reference views, the extractors or the cloud builder change what they produce.
// 2: MoBIF reference views are described without the whole-image contrast stretch (it clipped small objects).
// 3: each descriptor carries its view's depth of the object's centre along the optical axis, not the
//    horizontal distance (they differ by 12 % for an object on the floor 1 m from a pitched camera).
// 4: a dim MoBIF reference view (no object pixel above 127) is stretched on the object, never clipped.
inline constexpr int kAlgorithmVersion = 4;

struct StoredBlocks {
  std::vector<core::mote::DescriptorBlock> blocks;
  std::size_t views = 0;     // reference views the cloud was built from (0 when read from the cache)
  bool from_cache = false;
  std::string cache_file;    // empty when not cached
  std::string cache_note;    // what was wrong with the cache file (named), when it could not be used or written
};

// The cache folder from the environment, or nullopt.
std::optional<std::filesystem::path> default_cache_dir();

// The key of an object's cloud (hex), from everything the blocks depend on.
std::string descriptor_key(const camera::Solid& object, const camera::CameraConfig& camera,
                           const scenario::DescriptorConfig& settings);

// Renders and builds the blocks (no cache).
StoredBlocks build_descriptor_blocks(const camera::Solid& object, const camera::CameraConfig& camera,
                                     const scenario::DescriptorConfig& settings);

// From the cache when present and intact, else built (and stored when cache_dir is given).
StoredBlocks descriptor_blocks(const camera::Solid& object, const camera::CameraConfig& camera,
                               const scenario::DescriptorConfig& settings,
                               const std::optional<std::filesystem::path>& cache_dir);

}  // namespace smartobj::sim::cosim
