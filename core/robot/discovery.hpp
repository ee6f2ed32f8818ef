#pragma once
// The robot's side of the protocol, on its gateway mote's Radio and a Timer:
//  - discovery: a HELLO broadcast every hello_period while running; HELLO replies fill the table of motes
//    (id, name, block count, first/last heard);
//  - ranging: every valid packet a mote sends (reply or fragment) yields an RSSI observation
//    (time, mote id, RSSI in dBm = register + RSSI_OFFSET) for SLAM;
//  - Discovery Mode: SLEEP to motes not of interest, DESCRIPTOR_REQUEST to the target; fragments are
//    reassembled into blocks; when the stream goes idle the blocks still missing are requested again, for a
//    bounded number of rounds. Blocks any mote broadcasts are collected even without a request.
// Malformed packets are counted by reason and dropped (no observation either: their bytes are not trusted).
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/common/config_fields.hpp"
#include "core/common/time.hpp"
#include "core/ports/radio.hpp"
#include "core/ports/timer.hpp"
#include "core/protocol/messages.hpp"
#include "core/protocol/reassembler.hpp"
#include "core/robot/robot_observer.hpp"

namespace smartobj::core::robot {

using core::common::Time;

// One RSSI reading of a mote (and a ranging radio's range, if the gateway has one): what SLAM's
// RangeObservation is made from.
struct RssiObservation {
  Time time;
  std::uint16_t mote_id = 0;
  double rssi_dbm = 0.0;
  std::optional<double> range_m = std::nullopt;
};

struct DiscoveredMote {
  std::uint16_t id = 0;
  std::string name;
  std::uint16_t block_count = 0;
  Time first_heard;
  Time last_heard;
  std::uint64_t packets = 0;  // valid packets heard from it
  double last_rssi_dbm = 0.0;
  bool replied = false;  // a HELLO reply was heard (name and block count are known)
};

struct DiscoveryConfig {
  Time hello_period = Time::s(1);
  std::uint16_t reply_window_ms = 100;  // carried in the HELLO: motes reply within it
  double rssi_offset_dbm = -45.0;       // CC2420 RSSI_OFFSET
  std::size_t payload_bytes = protocol::kDefaultPayloadBytes;
  protocol::ReassemblerConfig reassembly;
  Time transfer_idle_timeout = Time::ms(300);  // no new fragment for this long: request what is missing
  int max_request_rounds = 4;                  // the first request plus up to 3 re-requests
  int sleep_repeats = 2;                       // SLEEP is unacknowledged: send it this many times

  static constexpr const char* kDefinedIn = "core/robot/discovery.hpp";
  // rssi_offset_dbm and payload_bytes are the radio's (radio.phy), not listed.
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using config::Range;
    v.field(c.hello_period, {"hello_period_s", "s", Range::between(0.05, 600), "HELLO broadcast period while exploring"});
    v.field(c.reply_window_ms, {"reply_window_ms", "ms", Range::between(1, 10000), "carried in the HELLO: motes reply at a random time within it"});
    v.field(c.transfer_idle_timeout, {"transfer_idle_timeout_s", "s", Range::between(0.01, 60), "no new descriptor fragment for this long: request what is missing"});
    v.field(c.max_request_rounds, {"max_request_rounds", "", Range::between(1, 100), "descriptor requests per transfer (the first plus re-requests)"});
    v.field(c.sleep_repeats, {"sleep_repeats", "", Range::between(1, 100), "SLEEP is unacknowledged: sent this many times"});
  }
};

struct TransferStatus {
  std::uint16_t mote_id = 0;
  std::uint16_t block_count = 0;
  std::size_t blocks_received = 0;
  int rounds = 0;         // requests sent
  bool finished = false;  // complete, or rounds exhausted
  Time started;
  Time finished_at;
  bool complete() const { return blocks_received == block_count; }
};

struct DiscoveryStats {
  std::uint64_t hellos_sent = 0;
  std::uint64_t requests_sent = 0;
  std::uint64_t sleeps_sent = 0;
  std::uint64_t send_failures = 0;  // send-done other than kSent
  std::uint64_t observations = 0;
  std::uint64_t blocks = 0;
  std::uint64_t malformed = 0;  // all reasons below
  std::array<std::uint64_t, 6> malformed_by_decode_error{};  // indexed by protocol::DecodeError
  std::uint64_t malformed_id_mismatch = 0;  // HELLO reply whose mote id is not its sender
  std::uint64_t malformed_fragment = 0;     // well-formed frame the reassembler rejected (see its stats)
};

class Discovery {
 public:
  // Installs its handlers on `radio`; radio and timer must outlive it.
  Discovery(DiscoveryConfig config, core::ports::Radio& radio, core::ports::Timer& timer);
  ~Discovery();
  Discovery(const Discovery&) = delete;
  Discovery& operator=(const Discovery&) = delete;

  void start();  // first HELLO now, then every hello_period
  void stop();
  bool running() const { return !hello_timer_.is_null(); }

  // Gets on_rssi, on_mote_discovered, on_block and on_transfer; null: reports nobody.
  void set_observer(RobotObserver* observer) { observer_ = observer; }

  // SLEEP for `duration` to one mote (or kBroadcastAddress for all).
  void send_sleep(std::uint16_t mote_id, Time duration);
  // Starts (or restarts) a transfer of all blocks of a mote whose HELLO reply gave its block count.
  // False if the mote is unknown or holds no blocks. A mote this robot told to SLEEP is asked when it
  // wakes: asleep, it hears no request, and every round would be spent on it in a second.
  bool request_descriptors(std::uint16_t mote_id);
  // Every block of the mote is in hand (a transfer would finish at once).
  bool holds_all_blocks(std::uint16_t mote_id) const;

  const std::map<std::uint16_t, DiscoveredMote>& motes() const { return motes_; }
  std::optional<TransferStatus> transfer(std::uint16_t mote_id) const;
  // The blocks received from a mote, by SID.
  const std::map<std::uint16_t, std::vector<std::uint8_t>>* blocks(std::uint16_t mote_id) const;
  const DiscoveryStats& stats() const { return stats_; }
  const protocol::ReassemblerStats& reassembly_stats() const { return reassembler_.stats(); }

 private:
  struct Transfer {
    TransferStatus status;
    std::vector<bool> have;
    Time last_activity;
    core::ports::TimerHandle check;
  };
  void send_hello();
  void send(std::uint16_t destination, const protocol::Encoded& e);
  void on_receive(const core::ports::ReceivedFrame& f);
  void on_block(const protocol::CompletedBlock& b);
  void arm_check(Transfer& t);
  void check_transfer(std::uint16_t mote_id);
  void request_missing(Transfer& t);
  void ask(std::uint16_t mote_id);
  void finish(Transfer& t);

  DiscoveryConfig config_;
  core::ports::Radio& radio_;
  core::ports::Timer& timer_;
  protocol::Reassembler reassembler_;
  core::ports::TimerHandle hello_timer_;
  std::uint16_t hello_sequence_ = 0;
  std::map<std::uint16_t, DiscoveredMote> motes_;
  std::map<std::uint16_t, Transfer> transfers_;
  std::map<std::uint16_t, std::map<std::uint16_t, std::vector<std::uint8_t>>> blocks_;
  std::map<std::uint16_t, Time> awake_at_;  // when a mote told to SLEEP listens again
  DiscoveryStats stats_;
  RobotObserver* observer_ = nullptr;
};

}  // namespace smartobj::core::robot
