#pragma once
// Rebuilds descriptor blocks from unacknowledged fragments. Tolerates loss, duplicates, reordering and
// fragments of several blocks (and several motes) interleaved; an incomplete block is dropped once no
// fragment of it arrived for `timeout`; memory is bounded by max_partial_blocks x 7 x fragment_data_bytes.
// Malformed input is rejected with a counted reason, never an exception. A fragment of a block completed
// less than `timeout` ago counts as a duplicate (the robot never re-requests a block it holds).
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/common/time.hpp"
#include "core/protocol/messages.hpp"

namespace smartobj::core::protocol {

struct ReassemblerConfig {
  std::size_t fragment_data_bytes = kDefaultFragmentDataBytes;  // payload bytes - 2 (SID)
  std::size_t max_partial_blocks = 32;  // blocks being rebuilt at once; the least recently fed is evicted
  core::common::Time timeout = core::common::Time::s(2);  // since the block's last fragment
  std::size_t max_payload_bytes = kDefaultPayloadBytes;
};

struct CompletedBlock {
  std::uint16_t source = 0;
  std::uint16_t sid = 0;
  std::vector<std::uint8_t> bytes;
};

enum class FragmentOutcome { kAccepted, kCompleted, kDuplicate, kRejected };

enum class RejectReason : std::size_t {
  kDecodeError,        // the payload is not a well-formed fragment
  kBadDataLength,      // a non-last fragment not exactly fragment_data_bytes long, or a last one longer
  kInconsistentCount,  // fragment count differs from earlier fragments of the same (source, SID)
  kConflictingData,    // same SN received again with different bytes
  kCount
};
std::string_view to_string(RejectReason r);

struct ReassemblerStats {
  std::uint64_t accepted = 0;  // new fragments stored (including the completing ones)
  std::uint64_t completed = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t timed_out = 0;  // incomplete blocks dropped after the timeout
  std::uint64_t evicted = 0;    // incomplete blocks dropped to make room
  std::array<std::uint64_t, static_cast<std::size_t>(RejectReason::kCount)> rejected{};
  std::uint64_t rejected_total() const;
};

class Reassembler {
 public:
  explicit Reassembler(ReassemblerConfig config = {});

  // On kCompleted, *out (if given) receives the block.
  FragmentOutcome add(std::uint16_t source, const DescriptorFragment& fragment, core::common::Time now,
                      CompletedBlock* out = nullptr);
  // Decodes a raw frame first; anything that is not a valid fragment is a kDecodeError rejection.
  FragmentOutcome add_raw(std::uint16_t source, std::uint8_t am_type, std::span<const std::uint8_t> payload,
                          core::common::Time now, CompletedBlock* out = nullptr);
  // Drops incomplete blocks idle for longer than the timeout; returns how many. add() calls it too.
  std::size_t expire(core::common::Time now);
  // Discards every partial block of `source` (e.g. the mote was put to sleep).
  void forget(std::uint16_t source);

  std::size_t partial_count() const { return partials_.size(); }
  // Whether fragments of (source, sid) are buffered, and which SNs (bit i = SN i).
  bool has_partial(std::uint16_t source, std::uint16_t sid, std::uint8_t* received_mask = nullptr) const;
  const ReassemblerStats& stats() const { return stats_; }
  const ReassemblerConfig& config() const { return config_; }

 private:
  struct Partial {
    std::uint16_t source = 0;
    std::uint16_t sid = 0;
    std::uint8_t count = 0;
    std::uint8_t received = 0;  // bit i: SN i present
    std::size_t last_bytes = 0; // data bytes of the last fragment, once it arrived
    core::common::Time last_update;
    std::vector<std::uint8_t> data;  // count x fragment_data_bytes
  };
  struct Recent {
    std::uint16_t source;
    std::uint16_t sid;
    core::common::Time when;
  };
  FragmentOutcome reject(RejectReason r);

  ReassemblerConfig config_;
  std::vector<Partial> partials_;  // small (bounded): linear search beats a map here
  // Blocks completed within the timeout: a late duplicate of one is a duplicate, not a new block.
  std::vector<Recent> recent_;     // ring of 4 x max_partial_blocks entries
  std::size_t recent_next_ = 0;
  ReassemblerStats stats_;
};

}  // namespace smartobj::core::protocol
