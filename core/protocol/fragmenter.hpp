#pragma once
// Splits a descriptor block (opaque bytes, at most 7 fragments of data) into DESCRIPTOR_FRAGMENTs.
#include <cstdint>
#include <span>
#include <vector>

#include "core/protocol/messages.hpp"

namespace smartobj::core::protocol {

// Number of fragments a block of `block_bytes` needs; 0 if it is empty or does not fit in 7 fragments.
std::size_t fragment_count(std::size_t block_bytes, std::size_t data_bytes = kDefaultFragmentDataBytes);

// All fragments of one block in SN order. Empty or oversized blocks: std::invalid_argument naming the SID.
std::vector<DescriptorFragment> fragment_block(std::uint16_t sid, std::span<const std::uint8_t> block,
                                               std::size_t data_bytes = kDefaultFragmentDataBytes);
// Just fragment `sn` of that block (the mote streams one at a time, without building the whole list).
DescriptorFragment fragment_of(std::uint16_t sid, std::span<const std::uint8_t> block, std::uint8_t sn,
                               std::size_t data_bytes = kDefaultFragmentDataBytes);

}  // namespace smartobj::core::protocol
