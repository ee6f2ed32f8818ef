#pragma once
// A small, fully specified random generator: xoshiro256** seeded through SplitMix64, with its own
// distributions. The standard library's distributions are implementation-defined, so using them would
// make a run's numbers depend on the C++ library; these do not.
#include <array>
#include <cstdint>
#include <string_view>

namespace smartobj::core::common {

// SplitMix64 step: the seed expander recommended by the xoshiro authors.
std::uint64_t splitmix64(std::uint64_t& state);
// FNV-1a of a name, used to derive a stream's seed from (master seed, stream name).
std::uint64_t hash_name(std::string_view name);

class Rng {
 public:
  using result_type = std::uint64_t;

  explicit Rng(std::uint64_t seed = 0);
  // The stream named `name` under `master_seed`: independent of every other name.
  static Rng stream(std::uint64_t master_seed, std::string_view name);

  std::uint64_t next_u64();
  result_type operator()() { return next_u64(); }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  double uniform();                      // [0, 1), 53 random bits
  double uniform(double lo, double hi);  // [lo, hi)
  std::uint64_t uniform_int(std::uint64_t n);  // [0, n), unbiased; n > 0
  double normal();                       // standard normal (Marsaglia polar method)
  double normal(double mean, double stddev);
  double exponential(double rate);
  bool bernoulli(double p);

 private:
  std::array<std::uint64_t, 4> s_{};
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace smartobj::core::common
