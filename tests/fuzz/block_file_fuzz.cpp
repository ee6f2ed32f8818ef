// libFuzzer target: any text as a descriptor block file (sim/cosim/block_file.hpp), what the descriptor cache
// reads before it trusts a cached cloud. Properties checked (abort = finding): nothing throws; a file that parses
// formats back to a file that parses to the same blocks; the cloud check names a SID or passes, and the blocks it
// passes decode as one cloud with no rejected block.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/vision/cloud_block.hpp"
#include "sim/cosim/block_file.hpp"

namespace cosim = smartobj::sim::cosim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const cosim::BlockFile file = cosim::parse_block_file(text);
  if (!file) {
    if (file.error.rfind("line ", 0) != 0) std::abort();  // every rejection names its line
    return 0;
  }
  const cosim::BlockFile again = cosim::parse_block_file(cosim::format_block_file(file.blocks, "fuzz"));
  if (!again || again.blocks.size() != file.blocks.size()) std::abort();
  for (std::size_t i = 0; i < file.blocks.size(); ++i)
    if (again.blocks[i].sid != file.blocks[i].sid || again.blocks[i].bytes != file.blocks[i].bytes) std::abort();
  const std::string problem = cosim::check_cloud_blocks(file.blocks);
  if (!problem.empty()) {
    if (problem.find("block") != 0) std::abort();
    return 0;
  }
  std::vector<smartobj::core::vision::Block> blocks;
  for (const auto& b : file.blocks) blocks.push_back({b.sid, b.bytes});
  const auto cloud = smartobj::core::vision::cloud_from_blocks(blocks);
  if (!cloud.rejected.empty() || cloud.cloud.entries.size() != blocks.size()) {
    std::fprintf(stderr, "checked blocks rejected by the cloud decoder: %s\n",
                 cloud.rejected.empty() ? "(entries lost)" : cloud.rejected.front().c_str());
    std::abort();
  }
  return 0;
}
