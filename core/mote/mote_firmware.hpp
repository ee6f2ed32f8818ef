#pragma once
// The smart object's firmware, on the Radio and Timer ports only (it would run on a TMote Sky):
//  - HELLO: answers with a HELLO reply after a uniform jitter in [0, min(window, max_reply_jitter)), so the
//    replies of many motes spread out instead of colliding;
//  - SLEEP (to it or broadcast): radio off for the duration, pending work dropped;
//  - DESCRIPTOR_REQUEST (to it or broadcast): adds the requested SIDs to its pending set and streams them in
//    SID order, fragment by fragment, one frame in the radio at a time: the next goes when the previous
//    one's send-done arrives, which is exactly the pace CSMA/CA can carry. No acknowledgements.
// Malformed frames are counted by reason and dropped.
#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/common/rng.hpp"
#include "core/mote/mote_config.hpp"
#include "core/ports/radio.hpp"
#include "core/ports/timer.hpp"

namespace smartobj::core::mote {

struct MoteStats {
  std::uint64_t hellos_answered = 0;
  std::uint64_t sleeps = 0;
  std::uint64_t requests = 0;
  std::uint64_t fragments_sent = 0;  // send-done kSent
  std::uint64_t blocks_sent = 0;     // every fragment of the block went out
  std::uint64_t send_failures = 0;   // a frame given up (channel access, queue full, radio off)
  std::uint64_t malformed = 0;
  std::array<std::uint64_t, 6> malformed_by_reason{};  // indexed by protocol::DecodeError
};

class MoteFirmware {
 public:
  // Throws std::invalid_argument with check()'s message if the configuration does not fit the mote, or if
  // the radio's address is not config.id. Installs its handlers on `radio`; radio and timer must outlive it.
  MoteFirmware(MoteConfig config, core::ports::Radio& radio, core::ports::Timer& timer, core::common::Rng rng);
  ~MoteFirmware();
  MoteFirmware(const MoteFirmware&) = delete;
  MoteFirmware& operator=(const MoteFirmware&) = delete;

  bool asleep() const { return asleep_; }
  std::size_t pending_blocks() const { return pending_count_; }
  const MoteStats& stats() const { return stats_; }
  const MoteConfig& config() const { return config_; }
  MemoryUsage memory() const { return memory_usage(config_); }

 private:
  enum class Outgoing { kNone, kReply, kFragment };
  void on_receive(const core::ports::ReceivedFrame& f);
  void on_send_done(core::ports::SendStatus s);
  void go_to_sleep(std::uint32_t duration_ms);
  void pump();
  void advance_fragment();
  bool next_pending_block();

  MoteConfig config_;
  core::ports::Radio& radio_;
  core::ports::Timer& timer_;
  core::common::Rng rng_;
  std::size_t data_bytes_;

  bool asleep_ = false;
  core::ports::TimerHandle reply_timer_, wake_timer_, gap_timer_;
  bool reply_ready_ = false;  // a HELLO reply waits to be sent
  bool reply_scheduled_ = false;
  core::ports::RadioFrame reply_;
  Outgoing in_flight_ = Outgoing::kNone;
  int retries_ = 0;

  std::vector<bool> pending_;  // by SID: still to stream
  std::size_t pending_count_ = 0;
  bool streaming_ = false;     // cur_sid_/cur_sn_ name the next fragment
  std::uint16_t cur_sid_ = 0;
  std::uint8_t cur_sn_ = 0;
  MoteStats stats_;
};

}  // namespace smartobj::core::mote
