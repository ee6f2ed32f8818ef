#pragma once
// Named random streams: every stochastic model draws from Rng::stream(master seed, its own name), so
// adding a model or drawing more numbers in one never changes another model's numbers.
#include <cstdint>
#include <string_view>

#include "core/common/rng.hpp"

namespace smartobj::sim::kernel {

class RandomStreams {
 public:
  explicit RandomStreams(std::uint64_t master_seed) : master_seed_(master_seed) {}
  core::common::Rng stream(std::string_view name) const { return core::common::Rng::stream(master_seed_, name); }
  std::uint64_t master_seed() const { return master_seed_; }

 private:
  std::uint64_t master_seed_;
};

}  // namespace smartobj::sim::kernel
