#pragma once
// A generated building as scenario YAML: fixed number formatting (millimetres, no exponent) and a fixed key
// order, so the text depends on nothing but the building and the config.
#include <string>

#include "sim/generator/building.hpp"
#include "sim/generator/generator_config.hpp"

namespace smartobj::sim::generator {

// "1.2", "14", "0.755": at most three decimals, trailing zeros dropped.
std::string number(double v);

std::string emit_scenario(const Building& b, const GeneratorConfig& config, const std::string& header);

}  // namespace smartobj::sim::generator
