#include "core/mote/mote_firmware.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/protocol/fragmenter.hpp"

namespace smartobj::core::mote {

namespace proto = core::protocol;
using core::ports::RadioFrame;
using core::ports::SendStatus;

namespace {
MoteConfig checked(MoteConfig c, const core::ports::Radio& radio) {
  if (const auto problem = check(c)) throw std::invalid_argument(*problem);
  if (radio.address() != c.id)
    throw std::invalid_argument("mote " + std::to_string(c.id) + ": radio address is " +
                                std::to_string(radio.address()));
  return c;
}
}  // namespace

MoteFirmware::MoteFirmware(MoteConfig config, core::ports::Radio& radio, core::ports::Timer& timer,
                           core::common::Rng rng)
    : config_(checked(std::move(config), radio)),
      radio_(radio),
      timer_(timer),
      rng_(rng),
      data_bytes_(config_.payload_bytes - proto::kSidBytes),
      pending_(config_.blocks.size(), false) {
  radio_.set_receive_handler([this](const core::ports::ReceivedFrame& f) { on_receive(f); });
  radio_.set_send_done_handler([this](SendStatus s) { on_send_done(s); });
}

MoteFirmware::~MoteFirmware() {
  timer_.cancel(reply_timer_);
  timer_.cancel(wake_timer_);
  timer_.cancel(gap_timer_);
  radio_.set_receive_handler(nullptr);
  radio_.set_send_done_handler(nullptr);
}

void MoteFirmware::on_receive(const core::ports::ReceivedFrame& rf) {
  if (asleep_) return;
  const auto& f = rf.frame;
  const bool for_me = f.destination == config_.id || f.destination == core::ports::kBroadcastAddress;
  if (!for_me) return;
  const proto::DecodeResult r = proto::decode(f.am_type, f.payload, config_.payload_bytes);
  if (!r.message) {
    ++stats_.malformed;
    ++stats_.malformed_by_reason[static_cast<std::size_t>(r.error)];
    return;
  }
  if (const auto* hello = std::get_if<proto::Hello>(&*r.message)) {
    if (reply_scheduled_ || reply_ready_) return;  // one reply per HELLO round is enough
    const proto::Encoded e = proto::encode(proto::HelloReply{
        config_.id, hello->sequence, static_cast<std::uint16_t>(config_.blocks.size()), config_.name});
    reply_ = RadioFrame{config_.id, f.source, e.am_type, e.payload};
    const Time window = std::min(Time::ms(hello->reply_window_ms), config_.max_reply_jitter);
    const Time jitter = window > Time::zero()
                            ? Time::ns(static_cast<std::int64_t>(rng_.uniform_int(static_cast<std::uint64_t>(window.count_ns()))))
                            : Time::zero();
    reply_scheduled_ = true;
    reply_timer_ = timer_.call_in(jitter, [this] {
      reply_scheduled_ = false;
      reply_ready_ = true;
      pump();
    });
  } else if (const auto* sleep = std::get_if<proto::Sleep>(&*r.message)) {
    ++stats_.sleeps;
    go_to_sleep(sleep->duration_ms);
  } else if (const auto* req = std::get_if<proto::DescriptorRequest>(&*r.message)) {
    ++stats_.requests;
    for (std::size_t sid = 0; sid < pending_.size(); ++sid)
      if (!pending_[sid] && req->wants(static_cast<std::uint16_t>(sid))) {
        pending_[sid] = true;
        ++pending_count_;
      }
    pump();
  }
  // HELLO replies and fragments come from other motes: not for the firmware.
}

void MoteFirmware::go_to_sleep(std::uint32_t duration_ms) {
  timer_.cancel(reply_timer_);
  timer_.cancel(gap_timer_);
  timer_.cancel(wake_timer_);
  reply_scheduled_ = reply_ready_ = false;
  std::fill(pending_.begin(), pending_.end(), false);
  pending_count_ = 0;
  streaming_ = false;
  asleep_ = true;
  radio_.set_power(false);
  wake_timer_ = timer_.call_in(Time::ms(duration_ms), [this] {
    asleep_ = false;
    radio_.set_power(true);
  });
}

bool MoteFirmware::next_pending_block() {
  if (pending_count_ == 0) return false;
  // Continue after the block just finished, wrapping: a re-request never starves the blocks behind it.
  const std::size_t n = pending_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t sid = (cur_sid_ + k) % n;
    if (pending_[sid]) {
      cur_sid_ = static_cast<std::uint16_t>(sid);
      cur_sn_ = 0;
      streaming_ = true;
      return true;
    }
  }
  return false;
}

void MoteFirmware::pump() {
  if (asleep_ || in_flight_ != Outgoing::kNone || !gap_timer_.is_null()) return;
  if (reply_ready_) {
    in_flight_ = Outgoing::kReply;
    radio_.send(reply_);
    return;
  }
  if (!streaming_ && !next_pending_block()) return;
  const auto& block = config_.blocks[cur_sid_].bytes;
  const proto::Encoded e = proto::encode(proto::fragment_of(cur_sid_, block, cur_sn_, data_bytes_));
  in_flight_ = Outgoing::kFragment;
  radio_.send(RadioFrame{config_.id, config_.stream_broadcast ? core::ports::kBroadcastAddress : config_.id,
                         e.am_type, e.payload});
}

void MoteFirmware::advance_fragment() {
  retries_ = 0;
  const std::size_t count = proto::fragment_count(config_.blocks[cur_sid_].bytes.size(), data_bytes_);
  if (++cur_sn_ < count) return;
  pending_[cur_sid_] = false;
  --pending_count_;
  ++stats_.blocks_sent;
  streaming_ = false;
  cur_sid_ = static_cast<std::uint16_t>((cur_sid_ + 1) % std::max<std::size_t>(pending_.size(), 1));
}

void MoteFirmware::on_send_done(SendStatus s) {
  const Outgoing was = in_flight_;
  in_flight_ = Outgoing::kNone;
  if (asleep_ || was == Outgoing::kNone) return;  // a frame dropped by SLEEP: nothing to resume
  if (was == Outgoing::kReply) {
    reply_ready_ = false;
    if (s == SendStatus::kSent) ++stats_.hellos_answered;
    else ++stats_.send_failures;
  } else if (s == SendStatus::kSent) {
    ++stats_.fragments_sent;
    advance_fragment();
  } else if (s == SendStatus::kChannelAccessFailure && retries_ < config_.max_send_retries) {
    ++retries_;  // resend the same fragment
  } else {
    ++stats_.send_failures;
    advance_fragment();
  }
  if (config_.inter_fragment_gap > Time::zero() && was == Outgoing::kFragment) {
    gap_timer_ = timer_.call_in(config_.inter_fragment_gap, [this] {
      gap_timer_ = {};
      pump();
    });
    return;
  }
  pump();
}

}  // namespace smartobj::core::mote
