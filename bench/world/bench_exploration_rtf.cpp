// Real-time factor of an exploration-only run: a scenario's route with the radio, HELLO discovery and SLAM,
// without the mission (so no camera, no rendering, no vision) and without the run's files, as the
// co-simulator runs it. Prints, per seed, simulated and wall seconds, the real-time factor and the run's
// cost breakdown (timing.json's components), then the median real-time factor.
//
// Usage: bench_exploration_rtf [--scenario PATH] [--seeds N] [--first-seed N]   (default scenarios/office.yaml, 5, 1)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "sim/cosim/co_simulation.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace {

bool parse_count(const char* text, std::uint64_t& out) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (end == text || *end != '\0' || v == 0) return false;
  out = v;
  return true;
}

int usage(const char* why) {
  std::fprintf(stderr, "bench_exploration_rtf: %s\nusage: bench_exploration_rtf [--scenario PATH] [--seeds N] [--first-seed N]\n",
               why);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = "scenarios/office.yaml";
  std::uint64_t seeds = 5, first_seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (i + 1 >= argc) return usage(("missing value after " + std::string(arg)).c_str());
    if (arg == "--scenario") path = argv[++i];
    else if (arg == "--seeds" && parse_count(argv[i + 1], seeds)) ++i;
    else if (arg == "--first-seed" && parse_count(argv[i + 1], first_seed)) ++i;
    else return usage(("unknown option or bad value: " + std::string(arg) + " " + argv[i + 1]).c_str());
  }
  smartobj::sim::scenario::Scenario s;
  try {
    s = smartobj::sim::scenario::load_scenario(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_exploration_rtf: %s\n", e.what());
    return 2;
  }
  s.mission.reset();  // explore only: the route, HELLO discovery and SLAM; no camera
  s.run.outputs = {};
  s.run.outputs.map_png = false;
  s.run.outputs.events = smartobj::sim::scenario::EventSelection::none();

  std::printf("bench_exploration_rtf: %s without its mission, outputs off, %llu seeds\n", path.c_str(),
              static_cast<unsigned long long>(seeds));
  std::vector<double> factors;
  for (std::uint64_t seed = first_seed; seed < first_seed + seeds; ++seed) {
    smartobj::sim::cosim::CoSimulation cosim(s, {seed, std::nullopt, "bench_exploration_rtf"});
    const smartobj::sim::output::RunRecord record = cosim.run();
    const double sim_s = record.metrics.value("sim_time_s", 0.0);
    const double rtf = record.wall_time_s > 0 ? sim_s / record.wall_time_s : 0.0;
    factors.push_back(rtf);
    std::printf("seed %llu: sim %.1f s, wall %.4f s, real_time_factor %.0f |", static_cast<unsigned long long>(seed),
                sim_s, record.wall_time_s, rtf);
    for (const auto& [name, n] : record.costs.counts)
      if (n > 0) std::printf(" %s %llu", name.c_str(), static_cast<unsigned long long>(n));
    std::printf(" |");
    for (const auto& c : record.costs.components)
      if (c.wall_s > 0.0) std::printf(" %s %.1f%%", c.name.c_str(), 100.0 * c.wall_s / record.wall_time_s);
    std::printf("\n");
  }
  std::sort(factors.begin(), factors.end());
  std::printf("real_time_factor_median %.0f (min %.0f, max %.0f)\n", factors[factors.size() / 2], factors.front(),
              factors.back());
  return 0;
}
