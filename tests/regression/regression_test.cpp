// Regression suite: short scenarios run by the real smartobj binary, their metrics compared with the
// golden values in tests/regression/golden.json under the per-metric tolerances written (and justified)
// there. Regenerate the goldens after an intended change of behaviour with
//   SMARTOBJ_UPDATE_GOLDEN=1 ctest --test-dir build/release -R regression
// and review the diff of golden.json like code.
#include <fnmatch.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/batch/collect.hpp"
#include "tests/support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using smartobj::sim::batch::flatten_metrics;

const char* kGolden = "tests/regression/golden.json";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The metrics of one run as flat "key" -> value (null = missing): scalars and per-item values; the
// per-run item means ("motes[*].error_m") are derived from the items and not checked twice.
json run_case(const json& c, const fs::path& out) {
  const char* build = std::getenv("SMARTOBJ_BUILD_DIR");
  const std::string exe = std::string(build ? build : "build/release") + "/sim/cli/smartobj";
  const std::string cmd = exe + " run " + c.at("scenario").get<std::string>() + " --seed " +
                          std::to_string(c.at("seed").get<int>()) + " --duration " +
                          c.at("duration_s").dump() + " --out " + out.string() + " >/dev/null";
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << "failed: " << cmd;
    return nullptr;
  }
  const auto run = flatten_metrics(nlohmann::json::parse(slurp(out / "metrics.json")), 0);
  json flat = json::object();
  for (const auto& [k, v] : run.scalars)
    if (k.find("[*]") == std::string::npos) flat[k] = v ? json(*v) : json(nullptr);
  for (const auto& iv : run.items) flat[iv.list + "." + iv.item + "." + iv.field] = iv.value ? json(*iv.value) : json(nullptr);
  return flat;
}

// The first tolerance whose pattern (fnmatch glob) matches the key; "*" is the default.
const json& tolerance_for(const json& tolerances, const std::string& key) {
  for (const auto& [pattern, t] : tolerances.items())
    if (pattern != "*" && ::fnmatch(pattern.c_str(), key.c_str(), 0) == 0) return t;
  return tolerances.at("*");
}

TEST(Regression, MetricsMatchTheGoldenValues) {
  json golden = json::parse(slurp(kGolden));
  const bool update = std::getenv("SMARTOBJ_UPDATE_GOLDEN") && std::string(std::getenv("SMARTOBJ_UPDATE_GOLDEN")) == "1";
  const fs::path tmp = smartobj::test::temp_path("smartobj-regression");
  fs::remove_all(tmp);
  for (json& c : golden.at("cases")) {
    const std::string name = c.at("name").get<std::string>();
    SCOPED_TRACE(name);
    const json actual = run_case(c, tmp / name);
    if (actual.is_null()) continue;
    if (update) {
      c["metrics"] = actual;
      continue;
    }
    const json& expected = c.at("metrics");
    if (expected.empty()) ADD_FAILURE() << name << ": no golden metrics (SMARTOBJ_UPDATE_GOLDEN=1 to record them)";
    for (const auto& [key, g] : expected.items()) {
      if (!actual.contains(key)) {
        ADD_FAILURE() << name << ": metric " << key << " is gone (regenerate goldens if intended)";
        continue;
      }
      const json& a = actual[key];
      if (g.is_null() || a.is_null()) {
        EXPECT_EQ(g.is_null(), a.is_null()) << name << ": " << key << " expected " << g.dump() << ", got " << a.dump();
        continue;
      }
      const json& t = tolerance_for(golden.at("tolerances"), key);
      const double gv = g.get<double>(), av = a.get<double>();
      const double allowed = t.value("abs", 0.0) + t.value("rel", 0.0) * std::fabs(gv);
      EXPECT_LE(std::fabs(av - gv), allowed) << name << ": " << key << " = " << av << ", golden " << gv << " +- "
                                             << allowed << " (" << t.value("why", "") << ")";
    }
    for (const auto& [key, a] : actual.items())
      if (!expected.contains(key))
        std::cout << "note: " << name << ": new metric " << key << " = " << a.dump()
                  << " is not in the goldens yet (SMARTOBJ_UPDATE_GOLDEN=1 to add it)\n";
  }
  if (update) {
    std::ofstream(kGolden, std::ios::binary) << golden.dump(2) << "\n";
    std::cout << "updated " << kGolden << "\n";
  }
}

}  // namespace
