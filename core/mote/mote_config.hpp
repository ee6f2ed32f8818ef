#pragma once
// What a smart object's mote holds and how it behaves, and the TMote Sky memory budget it must fit.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/time.hpp"
#include "core/protocol/messages.hpp"

namespace smartobj::core::mote {

using core::common::Time;

// One appearance descriptor block as the manufacturer stores it: opaque bytes (at most 182 = 7 x 26) and
// its SID. A mote's blocks carry SIDs 0..n-1 (the robot asks for missing blocks by SID range).
struct DescriptorBlock {
  std::uint16_t sid = 0;
  std::vector<std::uint8_t> bytes;
};

// TMote Sky: 1 MB external flash (ST M25P80) for the blocks; 10 KB MSP430 RAM, of which the OS, radio stack
// and buffers take `ram_reserved_bytes` (a TinyOS CC2420 application uses about 4 KB).
struct MemoryBudget {
  std::size_t flash_bytes = 1024 * 1024;
  std::size_t ram_bytes = 10 * 1024;
  std::size_t ram_reserved_bytes = 4 * 1024;
};

struct MoteConfig {
  std::uint16_t id = 0;  // must equal the radio's address
  std::string name;      // object name or class, at most 16 bytes
  std::vector<DescriptorBlock> blocks;
  Time max_reply_jitter = Time::ms(200);  // cap on the HELLO reply jitter (the HELLO carries the window)
  Time inter_fragment_gap = Time::zero();  // extra pause between fragments, on top of send-done pacing
  int max_send_retries = 3;               // resend a fragment after a channel-access failure this often
  bool stream_broadcast = true;           // fragments to 0xFFFF, so every robot in range can listen
  std::size_t payload_bytes = protocol::kDefaultPayloadBytes;
  MemoryBudget budget;
};

struct MemoryUsage {
  std::size_t flash_bytes = 0;  // header + name + per block (SID 2 + length 1 + bytes)
  std::size_t ram_bytes = 0;    // reserved + firmware state + pending-block bitmap + one frame buffer
};
MemoryUsage memory_usage(const MoteConfig& config);

// Why this configuration cannot run on the mote (over budget, bad SIDs, oversized blocks, long name), or
// nullopt when it can. The message names the mote and the offending figure.
std::optional<std::string> check(const MoteConfig& config);

}  // namespace smartobj::core::mote
