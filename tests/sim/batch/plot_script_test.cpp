// Runs the real make_plots.py against a stand-in matplotlib that records what would be drawn, so the
// placement of bars and the labels are checked without matplotlib (or a display) on the machine.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/batch/collect.hpp"
#include "sim/batch/plot_script.hpp"
#include "sim/batch/plots.hpp"
#include "sim/batch/python_interpreter.hpp"
#include "sim/batch/summary.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::batch {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Every Axes call becomes {"call": name, "args": [...], "kwargs": {...}} in calls.json, by figure file name.
constexpr const char* kFakePyplot = R"PY(import atexit, json, os
log = {}
current = []
def _plain(v):
    try:
        json.dumps(v)
        return v
    except TypeError:
        return [_plain(e) for e in v] if hasattr(v, "__iter__") else repr(v)
class Axes:
    def __getattr__(self, name):
        def record(*args, **kwargs):
            current.append({"call": name, "args": _plain(list(args)), "kwargs": _plain(kwargs)})
        return record
class Figure:
    def tight_layout(self): pass
    def savefig(self, path, **kwargs):
        global current
        log[os.path.basename(path)] = current
        current = []
        open(path, "wb").close()
def subplots(*args, **kwargs):
    return Figure(), Axes()
def close(fig): pass
atexit.register(lambda: json.dump(log, open(os.environ["FAKE_PLOT_LOG"], "w")))
)PY";

json mote_metrics(const std::vector<std::pair<int, bool>>& motes) {
  json list = json::array();
  for (const auto& [id, localised] : motes)
    list.push_back({{"id", id}, {"true_xy", {1.0 * id, 0.0}}, {"est_xy", localised ? json{1.0 * id, 0.5} : json(nullptr)}});
  return {{"motes", list}};
}

// Draws the plots of `data` with the fake matplotlib; returns the recorded calls per PNG (null without Python).
json draw(const std::vector<VariantData>& data, const std::string& test) {
  const PythonChoice python = choose_python_from_environment();
  if (python.path.empty()) return nullptr;
  const fs::path dir = smartobj::test::temp_path("smartobj-plot-script-" + test);
  fs::remove_all(dir);
  fs::create_directories(dir / "fake" / "matplotlib");
  std::ofstream(dir / "fake" / "matplotlib" / "__init__.py") << "def use(backend): pass\n";
  std::ofstream(dir / "fake" / "matplotlib" / "pyplot.py") << kFakePyplot;
  std::ofstream(dir / "plot_data.json") << plot_data_json(data, summarise(data));
  std::ofstream(dir / "make_plots.py") << kPlotScript;
  const std::string cmd = "PYTHONPATH=" + (dir / "fake").string() + " FAKE_PLOT_LOG=" + (dir / "calls.json").string() +
                          " " + python.path + " " + (dir / "make_plots.py").string() + " > " +
                          (dir / "out.txt").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir / "calls.json");
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  fs::remove_all(dir);
  return json::parse(text.str());
}

std::vector<json> calls_named(const json& calls, const std::string& name) {
  std::vector<json> out;
  for (const json& c : calls)
    if (c["call"] == name) out.push_back(c);
  return out;
}

// Variant "a" localises motes 10 and 2 (listed in that order), "b" only 2. Placed by list position under the
// first variant's tick labels, b's bar for mote 2 stood above the label "10".
TEST(PlotScript, EachMoteBarStandsAboveItsOwnMotesTickLabel) {
  std::vector<VariantData> data(2);
  data[0].variant = {"a", {}, 0};
  data[1].variant = {"b", {{"k", "2"}}, 1};
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    data[0].runs.push_back(flatten_metrics(mote_metrics({{10, true}, {2, true}}), seed));
    data[1].runs.push_back(flatten_metrics(mote_metrics({{10, false}, {2, true}}), seed));
  }
  const json log = draw(data, "bars");
  if (log.is_null()) GTEST_SKIP() << "no Python to run the script";
  ASSERT_TRUE(log.contains("mote_errors.png")) << log.dump();
  const json& calls = log["mote_errors.png"];
  const auto ticks = calls_named(calls, "set_xticks");
  const auto labels = calls_named(calls, "set_xticklabels");
  ASSERT_EQ(ticks.size(), 1u);
  ASSERT_EQ(labels.size(), 1u);
  std::map<std::string, double> tick_of;  // mote id -> x of its label
  for (std::size_t i = 0; i < labels[0]["args"][0].size(); ++i)
    tick_of[labels[0]["args"][0][i]] = ticks[0]["args"][0][i];
  const auto bars = calls_named(calls, "bar");
  ASSERT_EQ(bars.size(), 2u);
  const std::vector<std::vector<std::string>> motes_of = {{"10", "2"}, {"2"}};  // summary order: as first met
  for (std::size_t v = 0; v < bars.size(); ++v) {
    const json& xs = bars[v]["args"][0];
    ASSERT_EQ(xs.size(), motes_of[v].size()) << bars[v].dump();
    for (std::size_t i = 0; i < xs.size(); ++i) {
      ASSERT_TRUE(tick_of.count(motes_of[v][i]));
      EXPECT_NEAR(xs[i].get<double>(), tick_of[motes_of[v][i]], 0.4) << "variant " << v << " mote " << motes_of[v][i];
    }
  }
}

// The mote error CDF pools every localised mote of every run: its axis says so instead of "fraction of runs".
TEST(PlotScript, MoteErrorCdfIsLabelledAsPooledMoteRunPairs) {
  std::vector<VariantData> data(1);
  data[0].variant = {"a", {}, 0};
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    data[0].runs.push_back(flatten_metrics(mote_metrics({{1, true}, {2, true}}), seed));
  const json log = draw(data, "cdf");
  if (log.is_null()) GTEST_SKIP() << "no Python to run the script";
  ASSERT_TRUE(log.contains("error_cdf.png")) << log.dump();
  const json& calls = log["error_cdf.png"];
  const auto steps = calls_named(calls, "step");
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0]["args"][0].size(), 6u);  // 2 motes x 3 runs
  EXPECT_EQ(calls_named(calls, "set_ylabel")[0]["args"][0], "fraction of localised (mote, run) pairs");
  EXPECT_NE(calls_named(calls, "set_title")[0]["args"][0].get<std::string>().find("every localised mote of every run"),
            std::string::npos);
}

// Without motes the CDF is of one value per run, and says so.
TEST(PlotScript, OdometryCdfIsOneValuePerRun) {
  std::vector<VariantData> data(1);
  data[0].variant = {"a", {}, 0};
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    data[0].runs.push_back(flatten_metrics({{"odometry_final_error_m", 0.1 * seed}}, seed));
  const json log = draw(data, "odometry");
  if (log.is_null()) GTEST_SKIP() << "no Python to run the script";
  const json& calls = log["error_cdf.png"];
  EXPECT_EQ(calls_named(calls, "step")[0]["args"][0].size(), 3u);
  EXPECT_EQ(calls_named(calls, "set_ylabel")[0]["args"][0], "fraction of runs");
}

}  // namespace
}  // namespace smartobj::sim::batch
