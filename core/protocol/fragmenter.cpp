#include "core/protocol/fragmenter.hpp"

#include <stdexcept>
#include <string>

namespace smartobj::core::protocol {

std::size_t fragment_count(std::size_t block_bytes, std::size_t data_bytes) {
  if (block_bytes == 0 || data_bytes == 0) return 0;
  const std::size_t n = (block_bytes + data_bytes - 1) / data_bytes;
  return n <= kMaxFragmentsPerBlock ? n : 0;
}

DescriptorFragment fragment_of(std::uint16_t sid, std::span<const std::uint8_t> block, std::uint8_t sn,
                               std::size_t data_bytes) {
  const std::size_t n = fragment_count(block.size(), data_bytes);
  if (n == 0)
    throw std::invalid_argument("descriptor block SID " + std::to_string(sid) + ": " + std::to_string(block.size()) +
                                " bytes does not fit in 1.." + std::to_string(kMaxFragmentsPerBlock) +
                                " fragments of " + std::to_string(data_bytes) + " bytes");
  if (sn >= n) throw std::invalid_argument("descriptor block SID " + std::to_string(sid) + ": no fragment " +
                                           std::to_string(sn));
  const std::size_t begin = sn * data_bytes;
  const std::size_t end = std::min(block.size(), begin + data_bytes);
  return DescriptorFragment{sid, sn, static_cast<std::uint8_t>(n),
                            std::vector<std::uint8_t>(block.begin() + static_cast<std::ptrdiff_t>(begin),
                                                      block.begin() + static_cast<std::ptrdiff_t>(end))};
}

std::vector<DescriptorFragment> fragment_block(std::uint16_t sid, std::span<const std::uint8_t> block,
                                               std::size_t data_bytes) {
  const std::size_t n = fragment_count(block.size(), data_bytes);
  std::vector<DescriptorFragment> out;
  out.reserve(n);
  for (std::size_t sn = 0; sn < std::max<std::size_t>(n, 1); ++sn)
    out.push_back(fragment_of(sid, block, static_cast<std::uint8_t>(sn), data_bytes));
  return out;
}

}  // namespace smartobj::core::protocol
