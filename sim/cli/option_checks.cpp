#include "sim/cli/option_checks.hpp"

#include <cstddef>
#include <string>

#include "core/common/config_text.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cli {

namespace {

template <class Value>
CLI::Validator checked_as(core::config::Range range, const std::string& description) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const core::config::Field field{"", "", range, ""};
        Value value{};
        return core::config::from_text(text, field, value).value_or("");
      },
      description);
}

}  // namespace

CLI::Validator number_in(core::config::Range range) { return checked_as<double>(range, range.describe()); }

CLI::Validator integer_in(core::config::Range range) {
  return checked_as<std::size_t>(range, range.describe_integer());
}

CLI::Validator seed_value() { return integer_in(scenario::kSeedRange); }

}  // namespace smartobj::sim::cli
