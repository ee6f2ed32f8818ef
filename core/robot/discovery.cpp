#include "core/robot/discovery.hpp"

#include <algorithm>

namespace smartobj::core::robot {

namespace proto = core::protocol;
using core::ports::kBroadcastAddress;
using core::ports::SendStatus;

namespace {
// A SLEEP reaches its mote after the channel access delay and the airtime (a few ms), and the mote sleeps
// from then on: asking it a little after the nominal wake-up is asking an awake mote.
constexpr Time kSleepMargin = Time::ms(100);
}  // namespace

Discovery::Discovery(DiscoveryConfig config, core::ports::Radio& radio, core::ports::Timer& timer)
    : config_(std::move(config)), radio_(radio), timer_(timer), reassembler_([&] {
        auto r = config_.reassembly;
        r.max_payload_bytes = config_.payload_bytes;
        r.fragment_data_bytes = config_.payload_bytes - proto::kSidBytes;
        return r;
      }()) {
  radio_.set_receive_handler([this](const core::ports::ReceivedFrame& f) { on_receive(f); });
  radio_.set_send_done_handler([this](SendStatus s) {
    if (s != SendStatus::kSent) ++stats_.send_failures;
  });
}

Discovery::~Discovery() {
  timer_.cancel(hello_timer_);
  for (auto& [id, t] : transfers_) timer_.cancel(t.check);
  radio_.set_receive_handler(nullptr);
  radio_.set_send_done_handler(nullptr);
}

void Discovery::start() {
  if (running()) return;
  send_hello();
}

void Discovery::stop() {
  timer_.cancel(hello_timer_);
  hello_timer_ = {};
}

void Discovery::send_hello() {
  send(kBroadcastAddress, proto::encode(proto::Hello{hello_sequence_++, config_.reply_window_ms}));
  ++stats_.hellos_sent;
  hello_timer_ = timer_.call_in(config_.hello_period, [this] { send_hello(); });
}

void Discovery::send(std::uint16_t destination, const proto::Encoded& e) {
  radio_.send(core::ports::RadioFrame{radio_.address(), destination, e.am_type, e.payload});
}

void Discovery::send_sleep(std::uint16_t mote_id, Time duration) {
  const auto ms = static_cast<std::uint32_t>(std::clamp<std::int64_t>(duration.count_ns() / 1'000'000, 0, 0xFFFFFFFF));
  for (int i = 0; i < std::max(1, config_.sleep_repeats); ++i) {
    send(mote_id, proto::encode(proto::Sleep{ms}));
    ++stats_.sleeps_sent;
  }
  const Time awake = timer_.now() + duration + kSleepMargin;
  if (mote_id == kBroadcastAddress) {
    for (const auto& [id, m] : motes_) awake_at_[id] = std::max(awake_at_[id], awake);
  } else {
    awake_at_[mote_id] = std::max(awake_at_[mote_id], awake);
  }
}

bool Discovery::holds_all_blocks(std::uint16_t mote_id) const {
  const auto m = motes_.find(mote_id);
  const auto* got = blocks(mote_id);
  if (m == motes_.end() || m->second.block_count == 0 || !got) return false;
  std::size_t held = 0;
  for (const auto& [sid, bytes] : *got) held += sid < m->second.block_count ? 1 : 0;
  return held == m->second.block_count;
}

bool Discovery::request_descriptors(std::uint16_t mote_id) {
  const auto m = motes_.find(mote_id);
  if (m == motes_.end() || m->second.block_count == 0) return false;
  auto& t = transfers_[mote_id];
  timer_.cancel(t.check);
  t = Transfer{};
  t.status.mote_id = mote_id;
  t.status.block_count = m->second.block_count;
  t.status.started = timer_.now();
  t.have.assign(t.status.block_count, false);
  if (const auto* got = blocks(mote_id))
    for (const auto& [sid, bytes] : *got)
      if (sid < t.have.size() && !t.have[sid]) {
        t.have[sid] = true;
        ++t.status.blocks_received;
      }
  if (t.status.complete()) {
    finish(t);
    return true;
  }
  const auto awake = awake_at_.find(mote_id);
  if (awake != awake_at_.end() && awake->second > timer_.now()) {
    t.check = timer_.call_in(awake->second - timer_.now(), [this, mote_id] { ask(mote_id); });
    return true;
  }
  ask(mote_id);
  return true;
}

// The transfer's first round: everything, or only what earlier transfers missed.
void Discovery::ask(std::uint16_t mote_id) {
  Transfer& t = transfers_.at(mote_id);
  t.check = {};
  if (t.status.blocks_received == 0) {
    send(mote_id, proto::encode(proto::DescriptorRequest{}));
    ++stats_.requests_sent;
    ++t.status.rounds;
    t.last_activity = timer_.now();
    arm_check(t);
  } else {
    request_missing(t);
  }
}

void Discovery::arm_check(Transfer& t) {
  const std::uint16_t id = t.status.mote_id;
  t.check = timer_.call_in(t.last_activity + config_.transfer_idle_timeout - timer_.now(), [this, id] { check_transfer(id); });
}

void Discovery::check_transfer(std::uint16_t mote_id) {
  auto it = transfers_.find(mote_id);
  if (it == transfers_.end() || it->second.status.finished) return;
  Transfer& t = it->second;
  t.check = {};
  if (timer_.now() - t.last_activity < config_.transfer_idle_timeout) {
    arm_check(t);  // fragments kept coming: look again when the stream may have gone quiet
    return;
  }
  if (t.status.rounds >= config_.max_request_rounds) {
    finish(t);
    return;
  }
  request_missing(t);
}

// Asks for the missing SIDs in windows of at most max_request_sids(payload) each (bitmap requests).
void Discovery::request_missing(Transfer& t) {
  const std::size_t window = proto::max_request_sids(config_.payload_bytes);
  std::size_t sid = 0;
  const std::size_t n = t.have.size();
  while (sid < n) {
    while (sid < n && t.have[sid]) ++sid;
    if (sid >= n) break;
    proto::DescriptorRequest r;
    r.all = false;
    r.first_sid = static_cast<std::uint16_t>(sid);
    const std::size_t end = std::min(n, sid + window);
    // Trim the window to its last missing SID, so the bitmap is as short as it can be.
    std::size_t last = end;
    while (last > sid && t.have[last - 1]) --last;
    r.count = static_cast<std::uint16_t>(last - sid);
    r.bitmap.assign((r.count + 7U) / 8U, 0);
    for (std::size_t i = 0; i < r.count; ++i)
      if (!t.have[sid + i]) r.bitmap[i / 8] = static_cast<std::uint8_t>(r.bitmap[i / 8] | (1U << (i % 8)));
    send(t.status.mote_id, proto::encode(r));
    ++stats_.requests_sent;
    sid = end;
  }
  ++t.status.rounds;
  t.last_activity = timer_.now();
  arm_check(t);
}

void Discovery::finish(Transfer& t) {
  timer_.cancel(t.check);
  t.check = {};
  t.status.finished = true;
  t.status.finished_at = timer_.now();
  if (observer_) observer_->on_transfer(t.status);
}

std::optional<TransferStatus> Discovery::transfer(std::uint16_t mote_id) const {
  const auto it = transfers_.find(mote_id);
  if (it == transfers_.end()) return std::nullopt;
  return it->second.status;
}

const std::map<std::uint16_t, std::vector<std::uint8_t>>* Discovery::blocks(std::uint16_t mote_id) const {
  const auto it = blocks_.find(mote_id);
  return it == blocks_.end() ? nullptr : &it->second;
}

void Discovery::on_receive(const core::ports::ReceivedFrame& rf) {
  const auto& f = rf.frame;
  const proto::DecodeResult r = proto::decode(f.am_type, f.payload, config_.payload_bytes);
  if (!r.message) {
    ++stats_.malformed;
    ++stats_.malformed_by_decode_error[static_cast<std::size_t>(r.error)];
    return;
  }
  const auto* reply = std::get_if<proto::HelloReply>(&*r.message);
  const auto* fragment = std::get_if<proto::DescriptorFragment>(&*r.message);
  if (!reply && !fragment) return;  // another robot's HELLO/SLEEP/REQUEST: not a mote, not a range
  if (reply && reply->mote_id != f.source) {
    ++stats_.malformed;
    ++stats_.malformed_id_mismatch;
    return;
  }
  if (fragment) {
    proto::CompletedBlock block;
    const auto outcome = reassembler_.add(f.source, *fragment, rf.time, &block);
    if (outcome == proto::FragmentOutcome::kRejected) {
      ++stats_.malformed;
      ++stats_.malformed_fragment;
      return;
    }
    if (outcome == proto::FragmentOutcome::kCompleted) on_block(block);
    auto t = transfers_.find(f.source);
    if (t != transfers_.end() && !t->second.status.finished) t->second.last_activity = rf.time;
  }

  const double rssi_dbm = rf.rssi_register + config_.rssi_offset_dbm;
  ++stats_.observations;
  if (observer_) observer_->on_rssi(RssiObservation{rf.time, f.source, rssi_dbm, rf.range_m});

  auto [it, inserted] = motes_.try_emplace(f.source);
  DiscoveredMote& m = it->second;
  if (inserted) {
    m.id = f.source;
    m.first_heard = rf.time;
  }
  m.last_heard = rf.time;
  m.last_rssi_dbm = rssi_dbm;
  ++m.packets;
  if (reply) {
    const bool first_reply = !m.replied;
    m.replied = true;
    m.name = reply->name;
    m.block_count = reply->block_count;
    if (first_reply && observer_) observer_->on_mote_discovered(m);
  }
}

void Discovery::on_block(const proto::CompletedBlock& b) {
  auto& mine = blocks_[b.source];
  if (mine.count(b.sid)) return;
  mine.emplace(b.sid, b.bytes);
  ++stats_.blocks;
  if (observer_) observer_->on_block(b);
  auto it = transfers_.find(b.source);
  if (it == transfers_.end() || it->second.status.finished) return;
  Transfer& t = it->second;
  if (b.sid < t.have.size() && !t.have[b.sid]) {
    t.have[b.sid] = true;
    ++t.status.blocks_received;
    if (t.status.complete()) finish(t);
  }
}

}  // namespace smartobj::core::robot
