#include "core/common/config_text.hpp"
#include "core/common/quoted_value.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <utility>
#include <sstream>

namespace smartobj::core::config {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_double(std::string_view s) {
  s = trim(s);
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_integer(std::string_view s) {
  s = trim(s);
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string got(std::string_view text) { return ", got " + core::common::quoted_value(text); }

template <class Int>
std::optional<std::string> integer_from_text(std::string_view text, const Field& f, Int& out) {
  const auto v = parse_integer(text);
  const bool fits = v && std::cmp_greater_equal(*v, std::numeric_limits<Int>::min()) &&
                    std::cmp_less_equal(*v, std::numeric_limits<Int>::max());
  if (!fits || !f.range.contains(static_cast<double>(*v))) return "expected " + f.range.describe_integer() + got(text);
  out = static_cast<Int>(*v);
  return std::nullopt;
}

}  // namespace

// Bounds in the stream's default format (6 significant digits): they are round numbers. Whole bounds are
// printed whole, so an integer's range reads exactly.
static std::string bound(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e16) return std::to_string(static_cast<long long>(v));
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string Range::describe_integer() const {
  const std::string d = describe();
  return d == "a number" ? "an integer" : "an integer" + d.substr(std::string("a number").size());
}

std::string Range::describe() const {
  const bool has_min = min > -1e299, has_max = max < 1e299;
  if (has_min && has_max) return "a number in [" + bound(min) + ", " + bound(max) + "]";
  if (has_min) return std::string("a number ") + (min_exclusive ? "> " : ">= ") + bound(min);
  if (has_max) return std::string("a number ") + (max_exclusive ? "< " : "<= ") + bound(max);
  return "a number";
}

std::string shortest(double v) {
  if (v == 0.0) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string exact_number(double v) {
  const double magnitude = std::abs(v);
  if (v == 0.0 || magnitude < 1e-4 || magnitude >= 1e15 || !std::isfinite(v)) return shortest(v);
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  return std::string(buf, r.ptr);
}

std::string to_text(double v) { return shortest(v); }
std::string to_text(int v) { return std::to_string(v); }
std::string to_text(bool v) { return v ? "true" : "false"; }
std::string to_text(std::size_t v) { return std::to_string(v); }
std::string to_text(std::uint16_t v) { return std::to_string(v); }
std::string to_text(common::Time v) { return shortest(v.seconds()); }
std::string to_text(const std::string& v) { return v; }
std::string to_text(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}
std::string to_text(const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + shortest(v[i]);
  return out;
}

std::optional<std::string> from_text(std::string_view text, const Field& f, double& out) {
  const auto v = parse_double(text);
  if (!v) return "expected " + f.range.describe() + got(text);
  if (!f.range.contains(*v)) return "expected " + f.range.describe() + ", got " + shortest(*v);
  out = *v;
  return std::nullopt;
}

std::optional<std::string> from_text(std::string_view text, const Field& f, int& out) {
  return integer_from_text(text, f, out);
}
std::optional<std::string> from_text(std::string_view text, const Field& f, std::size_t& out) {
  return integer_from_text(text, f, out);
}
std::optional<std::string> from_text(std::string_view text, const Field& f, std::uint16_t& out) {
  return integer_from_text(text, f, out);
}

std::optional<std::string> from_text(std::string_view text, const Field&, bool& out) {
  const std::string_view t = trim(text);
  if (t == "true" || t == "1") out = true;
  else if (t == "false" || t == "0") out = false;
  else return "expected true or false" + got(text);
  return std::nullopt;
}

std::optional<std::string> from_text(std::string_view text, const Field& f, common::Time& out) {
  double s = 0.0;
  if (auto error = from_text(text, f, s)) return error;
  out = common::Time::from_seconds(s);
  return std::nullopt;
}

std::optional<std::string> from_text(std::string_view text, const Field&, std::string& out) {
  out = std::string(trim(text));
  return std::nullopt;
}

std::optional<std::string> from_text(std::string_view text, const Field&, std::vector<std::string>& out) {
  std::vector<std::string> items;
  std::string_view s = trim(text);
  while (!s.empty()) {
    const auto c = s.find(',');
    items.emplace_back(trim(s.substr(0, c)));
    if (c == std::string_view::npos) break;
    s.remove_prefix(c + 1);
  }
  out = std::move(items);
  return std::nullopt;
}

std::optional<std::string> from_text(std::string_view text, const Field& f, std::vector<double>& out) {
  std::vector<double> items;
  std::string_view s = trim(text);
  while (true) {
    const auto c = s.find(',');
    double v = 0.0;
    if (auto error = from_text(s.substr(0, c), f, v)) return "expected a comma-separated list of " + f.range.describe() + "s" + got(text);
    items.push_back(v);
    if (c == std::string_view::npos) break;
    s.remove_prefix(c + 1);
  }
  out = std::move(items);
  return std::nullopt;
}

}  // namespace smartobj::core::config
