#include "sim/batch/plots.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "sim/batch/layout.hpp"
#include "sim/batch/plot_script.hpp"
#include "sim/batch/process_pool.hpp"

namespace smartobj::sim::batch {

namespace {

using plot_json = nlohmann::ordered_json;

plot_json number_or_null(double v) { return std::isnan(v) ? plot_json(nullptr) : plot_json(v); }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string last_segment(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

const MetricRow* find_metric(const Summary& s, const std::string& variant, const std::string& metric) {
  for (const MetricRow& m : s.metrics)
    if (m.variant == variant && m.metric == metric && m.stats.n > 0) return &m;
  return nullptr;
}

// The first metric of `candidates` that some variant has.
std::string pick_metric(const Summary& s, const std::vector<std::string>& candidates) {
  for (const std::string& c : candidates)
    for (const VariantInfo& v : s.variants)
      if (find_metric(s, v.variant.name, c)) return c;
  return "";
}

// Mean of `metric` against the numeric value of a varied key matched by `matches`; series by the other settings.
plot_json curve(const Summary& s, bool (*matches)(const std::string&), const std::string& metric) {
  if (metric.empty()) return nullptr;
  plot_json series = plot_json::object();
  std::string key;
  std::size_t points = 0;
  for (const VariantInfo& v : s.variants) {
    const MetricRow* m = find_metric(s, v.variant.name, metric);
    if (!m) continue;
    std::optional<double> x;
    std::string label;
    for (const Setting& st : v.variant.settings) {
      char* end = nullptr;
      const double value = std::strtod(st.value.c_str(), &end);
      if (!x && matches(lower(last_segment(st.key))) && end && *end == '\0' && end != st.value.c_str()) {
        x = value;
        key = st.key;
      } else {
        label += (label.empty() ? "" : ", ") + st.key + "=" + st.value;
      }
    }
    if (!x) continue;
    series[label].push_back(
        {{"x", *x}, {"mean", m->stats.mean}, {"ci_low", number_or_null(m->stats.ci_low)}, {"ci_high", number_or_null(m->stats.ci_high)}});
    ++points;
  }
  if (points < 2) return nullptr;
  return {{"key", key}, {"metric", metric}, {"series", series}};
}

bool plotted(const MoteRow& m) { return m.id != "all" && m.error.n > 0; }

bool is_count(const std::string& id) {
  return !id.empty() && id.size() < 10 && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The motes any variant localised: numerically when every id is a number (mote ids are), else as first met.
std::vector<std::string> plotted_mote_ids(const Summary& s) {
  std::vector<std::string> ids;
  for (const MoteRow& m : s.motes)
    if (plotted(m) && std::find(ids.begin(), ids.end(), m.id) == ids.end()) ids.push_back(m.id);
  if (std::all_of(ids.begin(), ids.end(), is_count))
    std::sort(ids.begin(), ids.end(), [](const std::string& a, const std::string& b) { return std::stol(a) < std::stol(b); });
  return ids;
}

bool is_sigma(const std::string& k) { return k.find("sigma") != std::string::npos; }
bool is_blur(const std::string& k) { return k.find("blur") != std::string::npos || k.find("exposure") != std::string::npos; }

}  // namespace

std::string plot_data_json(const std::vector<VariantData>& data, const Summary& summary) {
  plot_json j = plot_json::object();
  bool any_motes = false;
  for (const VariantData& d : data)
    for (const RunData& r : d.runs) any_motes = any_motes || !r.motes.empty();
  const std::string odo = pick_metric(summary, {"odometry_final_error_m"});
  if (any_motes || !odo.empty()) {
    plot_json series = plot_json::object();
    for (const VariantData& d : data) {
      plot_json values = plot_json::array();
      for (const RunData& r : d.runs) {
        if (any_motes) {
          for (const MotePosition& m : r.motes)
            if (m.est_x) values.push_back(std::hypot(*m.est_x - m.true_x, *m.est_y - m.true_y));
        } else {
          for (const auto& [k, v] : r.scalars)
            if (k == odo && v) values.push_back(*v);
        }
      }
      series[d.variant.name] = values;
    }
    // Mote errors pool every localised mote of every run: the curve's fractions are of (mote, run) pairs.
    if (any_motes)
      j["cdf"] = {{"metric", "mote localisation error (m)"},
                  {"fraction_of", "fraction of localised (mote, run) pairs"},
                  {"title", "Mote error CDF per variant: every localised mote of every run"},
                  {"series", series}};
    else
      j["cdf"] = {{"metric", odo + " (m)"},
                  {"fraction_of", "fraction of runs"},
                  {"title", "CDF per variant of " + odo + ", one value per run"},
                  {"series", series}};
  }
  // Variants need not have localised the same motes: each bar carries the slot of its mote among all of them,
  // so it stands above its own tick label whatever the variant's list holds.
  const std::vector<std::string> ids = plotted_mote_ids(summary);
  plot_json motes = plot_json::object();
  for (const MoteRow& m : summary.motes)
    if (plotted(m))
      motes[m.variant].push_back({{"id", m.id},
                                  {"slot", std::find(ids.begin(), ids.end(), m.id) - ids.begin()},
                                  {"mean", m.error.mean},
                                  {"ci_low", number_or_null(m.error.ci_low)},
                                  {"ci_high", number_or_null(m.error.ci_high)}});
  if (!motes.empty()) {
    j["mote_ids"] = ids;
    j["motes"] = motes;
  }
  const plot_json sigma = curve(summary, is_sigma, pick_metric(summary, {"motes[*].error_m", "odometry_final_error_m"}));
  if (!sigma.is_null()) j["sigma"] = sigma;
  const plot_json blur = curve(summary, is_blur, pick_metric(summary, {"objects[*].recognised", "recognition_rate"}));
  if (!blur.is_null()) j["blur"] = blur;
  return j.dump(1) + "\n";
}

int make_plots(const fs::path& dir, const std::vector<VariantData>& data, const Summary& summary, std::ostream& warn,
               const PythonChoice& python) {
  const fs::path plots = dir / "plots";
  try {
    if (python.path.empty()) {
      warn << "warning: no plots: " << python.problem << " (set SMARTOBJ_PYTHON to a Python with matplotlib)\n";
      return 0;
    }
    fs::create_directories(plots);
    for (const auto& e : fs::directory_iterator(plots))
      if (e.path().extension() == ".png") fs::remove(e.path());
    write_file_atomic(plots / "plot_data.json", plot_data_json(data, summary));
    write_file_atomic(plots / "make_plots.py", kPlotScript);
    const fs::path log = plots / "make_plots.log";
    int code = -1;
    run_tasks({{{python.path, (plots / "make_plots.py").string()}, log.string()}}, 1,
              [&](const TaskResult& r) { code = r.exit_code; });
    if (code != 0) {
      warn << "warning: no plots: " << python.path << " could not draw them (no matplotlib? set SMARTOBJ_PYTHON "
           << "to a Python that has it); see " << log.string() << "\n";
      return 0;
    }
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(plots)) pngs += e.path().extension() == ".png";
    return pngs;
  } catch (const std::exception& e) {
    warn << "warning: no plots: " << e.what() << "\n";
    return 0;
  }
}

}  // namespace smartobj::sim::batch
