#include "core/mote/mote_config.hpp"

#include "core/protocol/fragmenter.hpp"

namespace smartobj::core::mote {

namespace {
constexpr std::size_t kFlashHeaderBytes = 16;   // magic, version, counts
constexpr std::size_t kFlashPerBlockBytes = 3;  // SID + length
constexpr std::size_t kFirmwareStateBytes = 64; // timers, counters, cursor
}  // namespace

MemoryUsage memory_usage(const MoteConfig& c) {
  MemoryUsage u;
  u.flash_bytes = kFlashHeaderBytes + c.name.size();
  for (const auto& b : c.blocks) u.flash_bytes += kFlashPerBlockBytes + b.bytes.size();
  u.ram_bytes = c.budget.ram_reserved_bytes + kFirmwareStateBytes + (c.blocks.size() + 7) / 8 + c.payload_bytes;
  return u;
}

std::optional<std::string> check(const MoteConfig& c) {
  const std::string who = "mote " + std::to_string(c.id) + " ('" + c.name + "'): ";
  if (c.name.size() > protocol::kMaxNameBytes)
    return who + "name is " + std::to_string(c.name.size()) + " bytes, at most " +
           std::to_string(protocol::kMaxNameBytes) + " fit in a HELLO reply";
  if (c.payload_bytes <= protocol::kSidBytes || c.payload_bytes > 114)
    return who + "payload_bytes " + std::to_string(c.payload_bytes) + " is outside 3..114";
  if (c.blocks.size() > 0xFFFF) return who + "more than 65535 blocks";
  const std::size_t data_bytes = c.payload_bytes - protocol::kSidBytes;
  for (std::size_t i = 0; i < c.blocks.size(); ++i) {
    const auto& b = c.blocks[i];
    if (b.sid != i)
      return who + "block " + std::to_string(i) + " has SID " + std::to_string(b.sid) + "; SIDs must be 0..n-1 in order";
    if (protocol::fragment_count(b.bytes.size(), data_bytes) == 0)
      return who + "block SID " + std::to_string(b.sid) + " is " + std::to_string(b.bytes.size()) +
             " bytes; it must be 1.." + std::to_string(protocol::kMaxFragmentsPerBlock * data_bytes);
  }
  if (c.max_send_retries < 0) return who + "max_send_retries must be >= 0";
  const MemoryUsage u = memory_usage(c);
  if (u.flash_bytes > c.budget.flash_bytes)
    return who + "appearance needs " + std::to_string(u.flash_bytes) + " bytes of flash, the budget is " +
           std::to_string(c.budget.flash_bytes) + " bytes";
  if (u.ram_bytes > c.budget.ram_bytes)
    return who + "working state needs " + std::to_string(u.ram_bytes) + " bytes of RAM, the budget is " +
           std::to_string(c.budget.ram_bytes) + " bytes";
  return std::nullopt;
}

}  // namespace smartobj::core::mote
