#pragma once
// Numeric flags are read like the settings they stand for: a finite number (an integer where one is meant)
// inside a declared range, with the scenario's own message ("expected a number in [0.001, 10000000], got 'nan'"),
// so a flag cannot run what the scenario file would refuse.
#include <optional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "core/common/config_fields.hpp"

namespace smartobj::sim::cli {

CLI::Validator number_in(core::config::Range range);
CLI::Validator integer_in(core::config::Range range);  // a range within [0, 2^64)

// A seed: the range of the scenario's run.seed.
CLI::Validator seed_value();

// The range the setting `key` of `Config` declares (its fields()), for a flag that sets it.
template <core::config::Configurable Config>
core::config::Range range_of(const std::string& key) {
  Config config;
  std::optional<core::config::Range> range;
  core::config::for_each_field(config, [&](const std::string& k, const auto&, const core::config::Field& f, const char*) {
    if (k == key) range = f.range;
  });
  if (!range) throw std::logic_error("range_of: no setting '" + key + "'");
  return *range;
}

}  // namespace smartobj::sim::cli
