#pragma once
// The descriptor block file, shared by the descriptor cache and `smartobj cloud`: "# comments", a "sid,data"
// header, one "sid,hex bytes" line per block, and a closing "end,N" line giving the block count. The closing
// line is what tells a whole file from one cut short at a line boundary (a kill or a full disk mid-write),
// which would otherwise read as a smaller, valid-looking cloud.
#include <string>
#include <vector>

#include "core/mote/mote_config.hpp"

namespace smartobj::sim::cosim {

struct BlockFile {
  std::vector<core::mote::DescriptorBlock> blocks;
  std::string error;  // "line N: what is wrong"; empty when the file is whole and well-formed
  explicit operator bool() const { return error.empty(); }
};

std::string format_block_file(const std::vector<core::mote::DescriptorBlock>& blocks, const std::string& comment);

// The syntax only: every line well-formed, the closing count matching.
BlockFile parse_block_file(const std::string& text);

// What a cloud's blocks must also be (core/vision/cloud_block.hpp): SIDs 0, 1, 2, ... in file order (as
// cloud_to_blocks numbers them; two swapped lines break it), each block decoding with its CRC (a flipped hex
// digit breaks it), all of one method. Returns the first problem, naming the block's SID, or "".
std::string check_cloud_blocks(const std::vector<core::mote::DescriptorBlock>& blocks);

}  // namespace smartobj::sim::cosim
