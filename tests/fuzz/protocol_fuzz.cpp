// libFuzzer target: every consumer of untrusted radio payloads (decoder, reassembler, mote firmware,
// robot discovery) fed a stream of arbitrary frames. Input layout, repeated until the bytes run out:
//   [source u8] [am_type u8] [length u8, taken mod 40] [payload: length bytes]
// Properties checked (abort = finding): a payload that decodes re-encodes to exactly the same bytes (the
// formats are canonical); the reassembler never holds more partial blocks than its cap; completed blocks
// never exceed 7 fragments of data; nothing throws.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/mote/mote_firmware.hpp"
#include "core/protocol/messages.hpp"
#include "core/protocol/reassembler.hpp"
#include "core/robot/discovery.hpp"
#include "tests/core/mote/fake_ports.hpp"

namespace proto = smartobj::core::protocol;
using smartobj::core::common::Time;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  smartobj::testing::FakeRadio mote_radio(7), robot_radio(1);
  smartobj::testing::FakeTimer timer;
  smartobj::core::mote::MoteConfig mc;
  mc.id = 7;
  mc.name = "fuzz";
  for (std::uint16_t i = 0; i < 12; ++i) mc.blocks.push_back({i, std::vector<std::uint8_t>(20 + 13 * i, 0xA5)});
  smartobj::core::mote::MoteFirmware mote(mc, mote_radio, timer, smartobj::core::common::Rng(1));
  smartobj::core::robot::Discovery discovery({}, robot_radio, timer);
  proto::Reassembler reassembler({.max_partial_blocks = 8, .timeout = Time::ms(50)});

  std::size_t at = 0;
  while (at + 3 <= size) {
    const std::uint16_t source = data[at];
    const std::uint8_t am_type = data[at + 1];
    const std::size_t len = std::min<std::size_t>(data[at + 2] % 40, size - at - 3);
    const std::span<const std::uint8_t> payload(data + at + 3, len);
    at += 3 + len;
    timer.advance(Time::ms(source % 16));

    const proto::DecodeResult r = proto::decode(am_type, payload);
    if (r.message) {
      const proto::Encoded e = proto::encode(*r.message);
      if (e.am_type != am_type || !std::equal(e.payload.begin(), e.payload.end(), payload.begin(), payload.end()))
        std::abort();  // not canonical: two byte strings mean the same message
    }
    proto::CompletedBlock block;
    if (reassembler.add_raw(source, am_type, payload, timer.now(), &block) == proto::FragmentOutcome::kCompleted &&
        block.bytes.size() > proto::kMaxBlockBytes)
      std::abort();
    if (reassembler.partial_count() > 8) std::abort();

    const smartobj::core::ports::RadioFrame frame{source, static_cast<std::uint16_t>(source & 1 ? 7 : 0xFFFF), am_type,
                                                  std::vector<std::uint8_t>(payload.begin(), payload.end())};
    mote_radio.deliver(frame, timer.now());
    robot_radio.deliver(frame, timer.now(), static_cast<std::int8_t>(source));
    // Complete whatever the mote queued, so its streaming state machine runs too.
    if (!mote_radio.sent.empty()) {
      mote_radio.sent.clear();
      mote_radio.complete(source & 2 ? smartobj::core::ports::SendStatus::kSent
                                     : smartobj::core::ports::SendStatus::kChannelAccessFailure);
    }
    if (source == 0x2A) discovery.request_descriptors(static_cast<std::uint16_t>(data[at - 1]));
  }
  timer.advance(Time::s(5));
  return 0;
}
