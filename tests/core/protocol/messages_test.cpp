#include "core/protocol/messages.hpp"

#include <gtest/gtest.h>

namespace smartobj::core::protocol {
namespace {

template <typename T>
T round_trip(const T& m) {
  const Encoded e = encode(m);
  EXPECT_LE(e.payload.size(), kDefaultPayloadBytes);
  const DecodeResult r = decode(e.am_type, e.payload);
  EXPECT_EQ(r.error, DecodeError::kNone);
  EXPECT_TRUE(r.message.has_value());
  return std::get<T>(*r.message);
}

TEST(Messages, RoundTripEveryType) {
  EXPECT_EQ(round_trip(Hello{0x1234, 150}), (Hello{0x1234, 150}));
  const HelloReply reply{7, 0x0102, 300, "mug"};
  EXPECT_EQ(round_trip(reply), reply);
  EXPECT_EQ(round_trip(Sleep{60000}), Sleep{60000});
  EXPECT_EQ(round_trip(DescriptorRequest{}), DescriptorRequest{});
  DescriptorRequest some{false, 100, 10, {0b0000'0101, 0b10}};
  EXPECT_EQ(round_trip(some), some);
  EXPECT_TRUE(some.wants(100));
  EXPECT_FALSE(some.wants(101));
  EXPECT_TRUE(some.wants(102));
  EXPECT_TRUE(some.wants(109));
  EXPECT_FALSE(some.wants(110));
  DescriptorFragment f{0xBEEF, 3, 7, std::vector<std::uint8_t>(26, 0xAA)};
  EXPECT_EQ(round_trip(f), f);
}

TEST(Messages, ByteExactLayoutIsBigEndian) {
  const Encoded h = encode(Hello{0x1234, 0x00FA});
  EXPECT_EQ(h.am_type, kAmHello);
  EXPECT_EQ(h.payload, (std::vector<std::uint8_t>{0x12, 0x34, 0x00, 0xFA}));
  const Encoded s = encode(Sleep{0x01020304});
  EXPECT_EQ(s.payload, (std::vector<std::uint8_t>{1, 2, 3, 4}));
  const Encoded f = encode(DescriptorFragment{0xBEEF, 5, 6, {9, 8}});
  EXPECT_EQ(f.am_type, 0xC0 | (5 << 3) | 5);
  EXPECT_EQ(f.payload, (std::vector<std::uint8_t>{0xBE, 0xEF, 9, 8}));
  const Encoded r = encode(HelloReply{0x0007, 0x0001, 0x012C, "ab"});
  EXPECT_EQ(r.payload, (std::vector<std::uint8_t>{0, 7, 0, 1, 0x01, 0x2C, 2, 'a', 'b'}));
}

TEST(Messages, MalformedPayloadsAreRejectedWithAReason) {
  const std::vector<std::uint8_t> three{1, 2, 3};
  EXPECT_EQ(decode(kAmHello, three).error, DecodeError::kTooShort);
  EXPECT_EQ(decode(kAmHello, std::vector<std::uint8_t>(5)).error, DecodeError::kTooLong);
  EXPECT_EQ(decode(0x01, three).error, DecodeError::kUnknownAmType);
  EXPECT_EQ(decode(kAmHelloReply, std::vector<std::uint8_t>{0, 7, 0, 1, 0, 1, 5, 'a'}).error,
            DecodeError::kLengthMismatch);
  EXPECT_EQ(decode(kAmHelloReply, std::vector<std::uint8_t>{0, 7, 0, 1, 0, 1, 20}).error, DecodeError::kBadField);
  EXPECT_EQ(decode(kAmDescriptorRequest, std::vector<std::uint8_t>{7}).error, DecodeError::kBadField);
  EXPECT_EQ(decode(kAmDescriptorRequest, std::vector<std::uint8_t>{1, 0, 0, 0, 9, 0xFF}).error,
            DecodeError::kLengthMismatch);
  EXPECT_EQ(decode(kAmDescriptorRequest, std::vector<std::uint8_t>{1, 0xFF, 0xFF, 0, 9, 0xFF, 1}).error,
            DecodeError::kBadField);
  // SN 6 of a 3-fragment block, and a count of 8.
  EXPECT_EQ(decode(0xC0 | (6 << 3) | 2, three).error, DecodeError::kBadField);
  EXPECT_EQ(decode(0xC7, three).error, DecodeError::kBadField);
  EXPECT_EQ(decode(0xC0, std::vector<std::uint8_t>{1, 2}).error, DecodeError::kTooShort);
  EXPECT_EQ(decode(0xC0, std::vector<std::uint8_t>(29)).error, DecodeError::kTooLong);
  EXPECT_THROW(encode(HelloReply{1, 1, 1, std::string(17, 'x')}), std::invalid_argument);
}

TEST(Messages, RequestCapacityFitsThePayload) {
  EXPECT_EQ(max_request_sids(28), 184U);
  DescriptorRequest r{false, 0, 184, std::vector<std::uint8_t>(23, 0xFF)};
  EXPECT_EQ(encode(r).payload.size(), 28U);
}

}  // namespace
}  // namespace smartobj::core::protocol
