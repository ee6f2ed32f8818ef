#include "core/protocol/reassembler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "core/common/rng.hpp"
#include "core/protocol/fragmenter.hpp"

namespace smartobj::core::protocol {
namespace {

using core::common::Rng;
using core::common::Time;

std::vector<std::uint8_t> random_block(Rng& rng, std::size_t max_bytes = kMaxBlockBytes) {
  std::vector<std::uint8_t> b(1 + rng.uniform_int(max_bytes));
  for (auto& x : b) x = static_cast<std::uint8_t>(rng.uniform_int(256));
  return b;
}

TEST(Fragmenter, SplitsIntoAtMostSevenFragmentsOf26Bytes) {
  EXPECT_EQ(fragment_count(1), 1U);
  EXPECT_EQ(fragment_count(26), 1U);
  EXPECT_EQ(fragment_count(27), 2U);
  EXPECT_EQ(fragment_count(182), 7U);
  EXPECT_EQ(fragment_count(183), 0U);
  std::vector<std::uint8_t> block(130, 1);
  const auto frags = fragment_block(9, block);
  ASSERT_EQ(frags.size(), 5U);
  for (const auto& f : frags) EXPECT_EQ(encode(f).payload.size(), f.sn < 4 ? 28U : 2U + 26U);
  EXPECT_THROW(fragment_block(1, std::vector<std::uint8_t>(183)), std::invalid_argument);
  EXPECT_THROW(fragment_block(1, std::vector<std::uint8_t>{}), std::invalid_argument);
}

// Several motes' blocks, interleaved, shuffled, duplicated and 20 % lost: exactly the blocks whose every
// fragment arrived come out, byte for byte, and nothing else.
TEST(Reassembler, RoundTripUnderRandomLossYieldsExactlyTheCompleteBlocks) {
  Rng rng(42);
  struct Sent {
    std::uint16_t source;
    DescriptorFragment f;
  };
  std::map<std::pair<std::uint16_t, std::uint16_t>, std::vector<std::uint8_t>> blocks;
  std::vector<Sent> air;
  for (std::uint16_t source = 1; source <= 3; ++source)
    for (std::uint16_t sid = 0; sid < 60; ++sid) {
      auto b = random_block(rng);
      for (auto& f : fragment_block(sid, b)) air.push_back({source, f});
      blocks[{source, sid}] = b;
    }
  std::set<std::pair<std::uint16_t, std::uint16_t>> expected_complete;
  std::map<std::pair<std::uint16_t, std::uint16_t>, int> lost;
  std::vector<Sent> delivered;
  for (const auto& s : air) {
    if (rng.bernoulli(0.2)) {
      ++lost[{s.source, s.f.sid}];
      continue;
    }
    delivered.push_back(s);
    if (rng.bernoulli(0.1)) delivered.push_back(s);  // duplicate
  }
  for (const auto& [key, b] : blocks)
    if (!lost.count(key)) expected_complete.insert(key);
  // Local reordering: shuffle within windows of 16 so blocks interleave but each stays within the timeout.
  for (std::size_t i = 0; i + 16 <= delivered.size(); i += 16)
    for (std::size_t k = 15; k > 0; --k) std::swap(delivered[i + k], delivered[i + rng.uniform_int(k + 1)]);

  Reassembler r({.max_partial_blocks = 64});
  std::set<std::pair<std::uint16_t, std::uint16_t>> got;
  Time t = Time::zero();
  for (const auto& s : delivered) {
    t += Time::ms(2);
    CompletedBlock out;
    const Encoded e = encode(s.f);
    if (r.add_raw(s.source, e.am_type, e.payload, t, &out) == FragmentOutcome::kCompleted) {
      EXPECT_EQ(out.bytes, blocks.at({out.source, out.sid}));
      EXPECT_TRUE(got.insert({out.source, out.sid}).second) << "block completed twice";
    }
  }
  EXPECT_EQ(got, expected_complete);
  EXPECT_EQ(r.stats().rejected_total(), 0U);
  EXPECT_GT(r.stats().duplicates, 0U);
  r.expire(t + Time::s(10));
  EXPECT_EQ(r.partial_count(), 0U);
}

TEST(Reassembler, MalformedFragmentsAreCountedAndDropped) {
  Reassembler r;
  const Time t = Time::zero();
  EXPECT_EQ(r.add_raw(1, 0x50, std::vector<std::uint8_t>{0, 0, 0, 0}, t), FragmentOutcome::kRejected);
  EXPECT_EQ(r.add_raw(1, 0xC7, std::vector<std::uint8_t>{0, 0, 1}, t), FragmentOutcome::kRejected);
  // A non-last fragment shorter than 26 data bytes.
  EXPECT_EQ(r.add(1, DescriptorFragment{5, 0, 2, std::vector<std::uint8_t>(10, 1)}, t), FragmentOutcome::kRejected);
  EXPECT_EQ(r.add(1, DescriptorFragment{5, 0, 2, std::vector<std::uint8_t>(26, 1)}, t), FragmentOutcome::kAccepted);
  EXPECT_EQ(r.add(1, DescriptorFragment{5, 0, 3, std::vector<std::uint8_t>(26, 1)}, t), FragmentOutcome::kRejected);
  EXPECT_EQ(r.add(1, DescriptorFragment{5, 0, 2, std::vector<std::uint8_t>(26, 2)}, t), FragmentOutcome::kRejected);
  EXPECT_EQ(r.add(1, DescriptorFragment{5, 0, 2, std::vector<std::uint8_t>(26, 1)}, t), FragmentOutcome::kDuplicate);
  const auto& s = r.stats();
  EXPECT_EQ(s.rejected[static_cast<std::size_t>(RejectReason::kDecodeError)], 2U);
  EXPECT_EQ(s.rejected[static_cast<std::size_t>(RejectReason::kBadDataLength)], 1U);
  EXPECT_EQ(s.rejected[static_cast<std::size_t>(RejectReason::kInconsistentCount)], 1U);
  EXPECT_EQ(s.rejected[static_cast<std::size_t>(RejectReason::kConflictingData)], 1U);
  CompletedBlock out;
  EXPECT_EQ(r.add(1, DescriptorFragment{5, 1, 2, {7}}, t, &out), FragmentOutcome::kCompleted);
  EXPECT_EQ(out.bytes.size(), 27U);
}

TEST(Reassembler, TimeoutAndCapacityBoundMemory) {
  Reassembler r({.max_partial_blocks = 4, .timeout = Time::ms(100)});
  for (std::uint16_t sid = 0; sid < 10; ++sid)
    r.add(1, DescriptorFragment{sid, 0, 2, std::vector<std::uint8_t>(26, 1)}, Time::ms(sid));
  EXPECT_EQ(r.partial_count(), 4U);
  EXPECT_EQ(r.stats().evicted, 6U);
  EXPECT_TRUE(r.has_partial(1, 9));
  EXPECT_FALSE(r.has_partial(1, 0));
  EXPECT_EQ(r.expire(Time::ms(150)), 4U);
  EXPECT_EQ(r.stats().timed_out, 4U);
}

}  // namespace
}  // namespace smartobj::core::protocol
