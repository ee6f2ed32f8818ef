// A setting's value as text: shortest exact numbers, ranges checked, integers whole, booleans and enums by name.
#include "core/common/config_text.hpp"

#include <gtest/gtest.h>

namespace smartobj::core::config {
namespace {

enum class Colour { kRed, kGreen };

}  // namespace

template <>
struct EnumNames<Colour> {
  static constexpr std::array values{std::pair{Colour::kRed, "red"}, std::pair{Colour::kGreen, "green"}};
};

namespace {

TEST(ConfigText, NumbersRoundTripExactlyAndOutOfRangeIsRefusedWithWhatWasExpected) {
  const Field f{"x", "m", Range::between(0.1, 30), ""};
  double v = 1.0;
  EXPECT_EQ(from_text(to_text(0.1 + 0.2), f, v), std::nullopt);
  EXPECT_EQ(v, 0.1 + 0.2);
  EXPECT_EQ(from_text("31", f, v), std::optional<std::string>("expected a number in [0.1, 30], got 31"));
  EXPECT_EQ(from_text("nan", f, v), std::optional<std::string>("expected a number in [0.1, 30], got 'nan'"));
  EXPECT_EQ(from_text("inf", f, v).has_value(), true);
  EXPECT_EQ(v, 0.1 + 0.2);  // untouched on failure
}

TEST(ConfigText, IntegersMustBeWholeAndFitTheirType) {
  const Field f{"n", "", Range::between(50, 1e6), ""};
  int n = 0;
  EXPECT_EQ(from_text("1000", f, n), std::nullopt);
  EXPECT_EQ(n, 1000);
  EXPECT_TRUE(from_text("12.5", f, n).has_value());
  EXPECT_TRUE(from_text("-5", f, n).has_value());
  std::uint16_t id = 0;
  EXPECT_TRUE(from_text("70000", Field{"id"}, id).has_value());
  EXPECT_TRUE(from_text("-1", Field{"id"}, id).has_value());
  int signed_n = 0;
  EXPECT_EQ(from_text("-5", Field{"n", "", Range::between(-10, 10)}, signed_n), std::nullopt);
  EXPECT_EQ(signed_n, -5);
  EXPECT_EQ(from_text("12.5", f, n), std::optional<std::string>("expected an integer in [50, 1000000], got '12.5'"));
}

TEST(ConfigText, BooleansEnumsAndTimes) {
  bool b = false;
  EXPECT_EQ(from_text("true", Field{"b"}, b), std::nullopt);
  EXPECT_TRUE(b);
  EXPECT_EQ(from_text("0", Field{"b"}, b), std::nullopt);
  EXPECT_FALSE(b);
  EXPECT_TRUE(from_text("yes", Field{"b"}, b).has_value());
  Colour c = Colour::kRed;
  EXPECT_EQ(from_text("green", Field{"c"}, c), std::nullopt);
  EXPECT_EQ(c, Colour::kGreen);
  EXPECT_EQ(from_text("blue", Field{"c"}, c), std::optional<std::string>("expected 'red' or 'green', got 'blue'"));
  EXPECT_EQ(to_text(Colour::kGreen), "green");
  common::Time t;
  EXPECT_EQ(from_text("0.6", Field{"t", "s", Range::between(0, 10)}, t), std::nullopt);
  EXPECT_EQ(t, common::Time::ms(600));
  EXPECT_EQ(to_text(t), "0.6");
}

}  // namespace
}  // namespace smartobj::core::config
