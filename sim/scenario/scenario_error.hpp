#pragma once
// The one error type of scenario loading: it always knows where (file:line:column) and says what was
// expected, so `smartobj validate` can print it as a compiler would.
#include <stdexcept>
#include <string>

#include "sim/scenario/source_location.hpp"

namespace smartobj::sim::scenario {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(SourceLocation where, std::string message)
      : std::runtime_error(where.to_string() + ": error: " + message), where_(std::move(where)),
        message_(std::move(message)) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace smartobj::sim::scenario
