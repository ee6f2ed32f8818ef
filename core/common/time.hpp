#pragma once
// Integer simulated/robot time. One type serves as an instant and as a duration, as in ns-3:
// int64 nanoseconds, so time arithmetic is exact and a run never depends on floating-point rounding.
#include <compare>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace smartobj::core::common {

class Time {
 public:
  constexpr Time() = default;

  static constexpr Time ns(std::int64_t v) { return Time(v); }
  static constexpr Time us(std::int64_t v) { return Time(v * 1'000); }
  static constexpr Time ms(std::int64_t v) { return Time(v * 1'000'000); }
  static constexpr Time s(std::int64_t v) { return Time(v * 1'000'000'000); }
  // Rounds to the nearest nanosecond; the only place a double becomes a time. NaN and values beyond the
  // int64 count (about 292 years) throw: rounding them is undefined behaviour (llround overflows).
  static Time from_seconds(double seconds) {
    if (!(std::fabs(seconds) < kMaxSeconds)) throw std::out_of_range("time of " + std::to_string(seconds) + " s is not representable");
    return Time(static_cast<std::int64_t>(std::llround(seconds * 1e9)));
  }
  static constexpr double kMaxSeconds = 9.2e9;
  static constexpr Time zero() { return Time(0); }
  static constexpr Time max() { return Time(std::numeric_limits<std::int64_t>::max()); }

  constexpr std::int64_t count_ns() const { return ns_; }
  // Division, not multiplication by 1e-9: it is correctly rounded, so 6.8 s prints as 6.8.
  constexpr double seconds() const { return static_cast<double>(ns_) / 1e9; }
  constexpr double milliseconds() const { return static_cast<double>(ns_) / 1e6; }

  constexpr auto operator<=>(const Time&) const = default;
  constexpr Time operator+(Time o) const { return Time(ns_ + o.ns_); }
  constexpr Time operator-(Time o) const { return Time(ns_ - o.ns_); }
  constexpr Time operator-() const { return Time(-ns_); }
  constexpr Time operator*(std::int64_t k) const { return Time(ns_ * k); }
  constexpr std::int64_t operator/(Time o) const { return ns_ / o.ns_; }
  constexpr Time operator%(Time o) const { return Time(ns_ % o.ns_); }
  constexpr Time& operator+=(Time o) { ns_ += o.ns_; return *this; }
  constexpr Time& operator-=(Time o) { ns_ -= o.ns_; return *this; }

 private:
  constexpr explicit Time(std::int64_t v) : ns_(v) {}
  std::int64_t ns_ = 0;
};

namespace time_literals {
constexpr Time operator""_ns(unsigned long long v) { return Time::ns(static_cast<std::int64_t>(v)); }
constexpr Time operator""_us(unsigned long long v) { return Time::us(static_cast<std::int64_t>(v)); }
constexpr Time operator""_ms(unsigned long long v) { return Time::ms(static_cast<std::int64_t>(v)); }
constexpr Time operator""_s(unsigned long long v) { return Time::s(static_cast<std::int64_t>(v)); }
}  // namespace time_literals

}  // namespace smartobj::core::common
