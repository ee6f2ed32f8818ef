#include "core/common/utf8.hpp"

#include <gtest/gtest.h>

namespace smartobj::core::common {
namespace {

TEST(Utf8Prefix, KeepsShortTextAndCutsAsciiAtTheBudget) {
  EXPECT_EQ(utf8_prefix("teapot", 16), "teapot");
  EXPECT_EQ(utf8_prefix("a_very_long_object_name", 16), "a_very_long_obje");
  EXPECT_EQ(utf8_prefix("", 0), "");
}

TEST(Utf8Prefix, NeverSplitsACharacter) {
  // "Kaffeebecher_grün": the 16-byte cut falls inside the two bytes of "ü".
  EXPECT_EQ(utf8_prefix("Kaffeebecher_gr\xC3\xBCn", 16), "Kaffeebecher_gr");
  EXPECT_EQ(utf8_prefix("Kaffeebecher_gr\xC3\xBCn", 17), "Kaffeebecher_gr\xC3\xBC");
  // A four-byte character cut at each of its inner bytes.
  const std::string emoji = "ab\xF0\x9F\x98\x80";
  for (std::size_t budget = 2; budget < 6; ++budget) EXPECT_EQ(utf8_prefix(emoji, budget), "ab") << budget;
  EXPECT_EQ(utf8_prefix(emoji, 6), emoji);
}

}  // namespace
}  // namespace smartobj::core::common
