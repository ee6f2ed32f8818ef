#include "core/protocol/reassembler.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace smartobj::core::protocol {

using core::common::Time;

std::string_view to_string(RejectReason r) {
  switch (r) {
    case RejectReason::kDecodeError: return "decode_error";
    case RejectReason::kBadDataLength: return "bad_data_length";
    case RejectReason::kInconsistentCount: return "inconsistent_count";
    case RejectReason::kConflictingData: return "conflicting_data";
    case RejectReason::kCount: break;
  }
  return "?";
}

std::uint64_t ReassemblerStats::rejected_total() const {
  std::uint64_t n = 0;
  for (auto v : rejected) n += v;
  return n;
}

Reassembler::Reassembler(ReassemblerConfig config) : config_(config) {
  if (config_.fragment_data_bytes == 0 || config_.max_partial_blocks == 0)
    throw std::invalid_argument("ReassemblerConfig: fragment_data_bytes and max_partial_blocks must be positive");
  partials_.reserve(config_.max_partial_blocks);
  recent_.reserve(4 * config_.max_partial_blocks);
}

FragmentOutcome Reassembler::reject(RejectReason r) {
  ++stats_.rejected[static_cast<std::size_t>(r)];
  return FragmentOutcome::kRejected;
}

std::size_t Reassembler::expire(Time now) {
  const auto before = partials_.size();
  std::erase_if(partials_, [&](const Partial& p) { return now - p.last_update > config_.timeout; });
  const auto dropped = before - partials_.size();
  stats_.timed_out += dropped;
  return dropped;
}

void Reassembler::forget(std::uint16_t source) {
  std::erase_if(partials_, [&](const Partial& p) { return p.source == source; });
}

bool Reassembler::has_partial(std::uint16_t source, std::uint16_t sid, std::uint8_t* received_mask) const {
  for (const auto& p : partials_)
    if (p.source == source && p.sid == sid) {
      if (received_mask) *received_mask = p.received;
      return true;
    }
  return false;
}

FragmentOutcome Reassembler::add_raw(std::uint16_t source, std::uint8_t am_type, std::span<const std::uint8_t> payload,
                                     Time now, CompletedBlock* out) {
  const DecodeResult r = decode(am_type, payload, config_.max_payload_bytes);
  const auto* f = r.message ? std::get_if<DescriptorFragment>(&*r.message) : nullptr;
  if (!f) return reject(RejectReason::kDecodeError);
  return add(source, *f, now, out);
}

FragmentOutcome Reassembler::add(std::uint16_t source, const DescriptorFragment& f, Time now, CompletedBlock* out) {
  if (f.count < 1 || f.count > kMaxFragmentsPerBlock || f.sn >= f.count || f.data.empty())
    return reject(RejectReason::kDecodeError);
  const std::size_t unit = config_.fragment_data_bytes;
  const bool last = f.sn + 1 == f.count;
  if (last ? f.data.size() > unit : f.data.size() != unit) return reject(RejectReason::kBadDataLength);
  expire(now);

  auto it = std::find_if(partials_.begin(), partials_.end(),
                         [&](const Partial& p) { return p.source == source && p.sid == f.sid; });
  if (it != partials_.end()) {
    if (it->count != f.count) return reject(RejectReason::kInconsistentCount);
    const std::uint8_t bit = static_cast<std::uint8_t>(1U << f.sn);
    if (it->received & bit) {
      const bool same = (!last || it->last_bytes == f.data.size()) &&
                        std::equal(f.data.begin(), f.data.end(), it->data.begin() + f.sn * unit);
      if (!same) return reject(RejectReason::kConflictingData);
      it->last_update = now;
      ++stats_.duplicates;
      return FragmentOutcome::kDuplicate;
    }
  } else {
    for (const auto& rc : recent_)
      if (rc.source == source && rc.sid == f.sid && now - rc.when <= config_.timeout) {
        ++stats_.duplicates;
        return FragmentOutcome::kDuplicate;
      }
    if (partials_.size() >= config_.max_partial_blocks) {
      // Evict the block fed least recently: it is the one most likely never to complete.
      auto oldest = std::min_element(partials_.begin(), partials_.end(),
                                     [](const Partial& a, const Partial& b) { return a.last_update < b.last_update; });
      partials_.erase(oldest);
      ++stats_.evicted;
    }
    Partial p;
    p.source = source;
    p.sid = f.sid;
    p.count = f.count;
    p.data.assign(f.count * unit, 0);
    partials_.push_back(std::move(p));
    it = partials_.end() - 1;
  }

  std::copy(f.data.begin(), f.data.end(), it->data.begin() + f.sn * unit);
  it->received = static_cast<std::uint8_t>(it->received | (1U << f.sn));
  if (last) it->last_bytes = f.data.size();
  it->last_update = now;
  ++stats_.accepted;

  const std::uint8_t all = static_cast<std::uint8_t>((1U << it->count) - 1U);
  if (it->received != all) return FragmentOutcome::kAccepted;
  if (out) {
    out->source = it->source;
    out->sid = it->sid;
    out->bytes.assign(it->data.begin(), it->data.begin() + (it->count - 1) * unit + it->last_bytes);
  }
  const Recent done{it->source, it->sid, now};
  if (recent_.size() < 4 * config_.max_partial_blocks) {
    recent_.push_back(done);
  } else {
    recent_[recent_next_] = done;
    recent_next_ = (recent_next_ + 1) % recent_.size();
  }
  partials_.erase(it);
  ++stats_.completed;
  return FragmentOutcome::kCompleted;
}

}  // namespace smartobj::core::protocol
