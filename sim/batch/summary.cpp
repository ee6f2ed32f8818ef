#include "sim/batch/summary.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "sim/batch/layout.hpp"

namespace smartobj::sim::batch {

namespace {

// Keys in order of first appearance over the runs (runs are sorted by seed): deterministic.
template <typename KeyOf, typename Range>
std::vector<std::string> ordered_keys(const std::vector<RunData>& runs, Range range, KeyOf key_of) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const RunData& r : runs)
    for (const auto& e : range(r))
      if (seen.insert(key_of(e)).second) keys.push_back(key_of(e));
  return keys;
}

std::map<std::string, Value> scalar_map(const RunData& r) {
  std::map<std::string, Value> m;
  for (const auto& [k, v] : r.scalars) m.emplace(k, v);
  return m;
}

std::string item_id(const ItemValue& v) { return v.list + "\x1f" + v.item + "\x1f" + v.field; }

void add_mote_rows(const VariantData& d, Summary& s) {
  std::vector<std::string> ids;
  std::map<std::string, std::vector<const MotePosition*>> by_id;
  for (const RunData& r : d.runs)
    for (const MotePosition& m : r.motes) {
      if (!by_id.count(m.id)) ids.push_back(m.id);
      by_id[m.id].push_back(&m);
    }
  if (ids.empty()) return;
  std::vector<double> all_x, all_y, all_e;
  std::size_t all_runs = 0, all_loc = 0;
  for (const std::string& id : ids) {
    std::vector<double> ax, ay, e;
    for (const MotePosition* m : by_id[id]) {
      if (!m->est_x) continue;
      const double dx = *m->est_x - m->true_x, dy = *m->est_y - m->true_y;
      ax.push_back(std::fabs(dx));
      ay.push_back(std::fabs(dy));
      e.push_back(std::hypot(dx, dy));
    }
    all_x.insert(all_x.end(), ax.begin(), ax.end());
    all_y.insert(all_y.end(), ay.begin(), ay.end());
    all_e.insert(all_e.end(), e.begin(), e.end());
    all_runs += by_id[id].size();
    all_loc += e.size();
    s.motes.push_back({d.variant.name, id, by_id[id].size(), e.size(), describe(ax), describe(ay), describe(e)});
  }
  s.motes.push_back({d.variant.name, "all", all_runs, all_loc, describe(all_x), describe(all_y), describe(all_e)});
}

std::string settings_text(const Variant& v) {
  if (v.settings.empty()) return "(scenario as is)";
  std::string t;
  for (const Setting& st : v.settings) t += (t.empty() ? "" : ", ") + st.key + " = " + st.value;
  return t;
}

std::string md_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

std::string ci_text(const Stats& st) {
  if (std::isnan(st.ci_low)) return "-";
  return "[" + format_number(st.ci_low, false) + ", " + format_number(st.ci_high, false) + "]";
}

std::string csv_stats(const Stats& st) {
  return std::to_string(st.n) + "," + format_number(st.mean, true) + "," + format_number(st.sd, true) + "," +
         format_number(st.median, true) + "," + format_number(st.ci_low, true) + "," + format_number(st.ci_high, true) + "," + interval_name(st.ci_kind);
}

void mote_table(std::ostringstream& out, const Summary& s, const std::string& variant) {
  out << "| mote | localised / runs | mean abs x error (m) | mean abs y error (m) | mean error (m) | 95 % CI (m) |\n"
      << "|---|---|---|---|---|---|\n";
  for (const MoteRow& m : s.motes) {
    if (m.variant != variant) continue;
    out << "| " << md_cell(m.id) << " | " << m.localised << " / " << m.runs << " | " << format_number(m.abs_x.mean, false)
        << " | " << format_number(m.abs_y.mean, false) << " | " << format_number(m.error.mean, false) << " | "
        << ci_text(m.error) << " |\n";
  }
}

void metric_table(std::ostringstream& out, const Summary& s, const std::string& variant) {
  out << "| metric | N | missing | mean | sd | median | 95 % CI |\n|---|---|---|---|---|---|---|\n";
  for (const MetricRow& m : s.metrics) {
    if (m.variant != variant) continue;
    out << "| " << md_cell(m.metric) << " | " << m.stats.n << " | " << m.missing << " | "
        << format_number(m.stats.mean, false) << " | " << format_number(m.stats.sd, false) << " | "
        << format_number(m.stats.median, false) << " | " << ci_text(m.stats) << " |\n";
  }
}

}  // namespace

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string format_number(double v, bool csv) {
  if (std::isnan(v)) return csv ? "" : "-";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buf;
}

Summary summarise(const std::vector<VariantData>& data) {
  Summary s;
  for (const VariantData& d : data) {
    s.variants.push_back({d.variant, d.runs.size()});
    const auto scalars = ordered_keys(d.runs, [](const RunData& r) { return r.scalars; },
                                      [](const auto& e) { return e.first; });
    std::vector<std::map<std::string, Value>> maps;
    for (const RunData& r : d.runs) maps.push_back(scalar_map(r));
    for (const std::string& key : scalars) {
      std::vector<double> x;
      for (const auto& m : maps)
        if (const auto it = m.find(key); it != m.end() && it->second) x.push_back(*it->second);
      s.metrics.push_back({d.variant.name, key, d.runs.size() - x.size(), describe(x)});
    }
    const auto items = ordered_keys(d.runs, [](const RunData& r) { return r.items; }, item_id);
    std::map<std::string, std::vector<double>> item_values;
    for (const RunData& r : d.runs)
      for (const ItemValue& iv : r.items)
        if (iv.value) item_values[item_id(iv)].push_back(*iv.value);
    std::map<std::string, const ItemValue*> first;
    for (const RunData& r : d.runs)
      for (const ItemValue& iv : r.items) first.emplace(item_id(iv), &iv);
    for (const std::string& id : items) {
      const ItemValue& iv = *first[id];
      if (!is_measurement(iv.field)) continue;
      const std::vector<double>& x = item_values[id];
      s.items.push_back({d.variant.name, iv.list, iv.item, iv.field, d.runs.size() - x.size(), describe(x)});
    }
    add_mote_rows(d, s);
  }
  // Paired differences against the first variant, seed by seed.
  if (data.size() > 1) {
    const VariantData& base = data.front();
    std::map<std::uint64_t, std::map<std::string, Value>> base_by_seed;
    for (const RunData& r : base.runs) base_by_seed[r.seed] = scalar_map(r);
    const auto keys = ordered_keys(base.runs, [](const RunData& r) { return r.scalars; },
                                   [](const auto& e) { return e.first; });
    for (std::size_t k = 1; k < data.size(); ++k) {
      std::map<std::uint64_t, std::map<std::string, Value>> other;
      for (const RunData& r : data[k].runs) other[r.seed] = scalar_map(r);
      for (const std::string& key : keys) {
        std::vector<double> diffs;
        for (const auto& [seed, bm] : base_by_seed) {
          const auto o = other.find(seed);
          if (o == other.end()) continue;
          const auto bv = bm.find(key);
          const auto ov = o->second.find(key);
          if (bv == bm.end() || ov == o->second.end() || !bv->second || !ov->second) continue;
          diffs.push_back(*ov->second - *bv->second);
        }
        if (!diffs.empty())
          s.diffs.push_back({data[k].variant.name, base.variant.name, key, describe(diffs, Support::real)});
      }
    }
  }
  return s;
}

std::string to_markdown(const Summary& s) {
  std::ostringstream out;
  out << "# Monte Carlo summary\n\n"
      << "Computed from the run directories under runs/ (variants in order, runs by seed). "
         "Missing: runs where the metric is null or absent.\n\n"
         "95 % CI: the Student t interval of the mean, cut at 0 where no value is negative (errors, times, "
         "counts: their mean cannot be negative, so the cut drops only impossible values and keeps the "
         "coverage); whole for paired differences and metrics with a negative value; \"-\" below 2 values. "
         "summary.csv names each row's interval (ci95_kind: t_cut_at_0 or t).\n\n"
      << "## Variants\n\n| variant | settings | runs |\n|---|---|---|\n";
  for (const VariantInfo& v : s.variants)
    out << "| " << md_cell(v.variant.name) << " | " << md_cell(settings_text(v.variant)) << " | " << v.runs << " |\n";
  for (const VariantInfo& v : s.variants) {
    const std::string& name = v.variant.name;
    out << "\n## Variant " << md_cell(name) << "\n\n### Metrics\n\n";
    metric_table(out, s, name);
    bool any_mote = false;
    for (const MoteRow& m : s.motes) any_mote = any_mote || m.variant == name;
    if (any_mote) {
      out << "\n### Mote localisation (Table 1)\n\n";
      mote_table(out, s, name);
    }
    std::string list;
    for (const ItemRow& r : s.items) {
      if (r.variant != name) continue;
      if (r.list != list) {
        list = r.list;
        out << "\n### Per item: " << md_cell(list) << "\n\n| item | field | N | missing | mean | sd | median | 95 % CI |\n"
            << "|---|---|---|---|---|---|---|---|\n";
      }
      out << "| " << md_cell(r.item) << " | " << md_cell(r.field) << " | " << r.stats.n << " | " << r.missing << " | "
          << format_number(r.stats.mean, false) << " | " << format_number(r.stats.sd, false) << " | "
          << format_number(r.stats.median, false) << " | " << ci_text(r.stats) << " |\n";
    }
  }
  if (!s.diffs.empty()) {
    out << "\n## Paired differences (variant - " << md_cell(s.diffs.front().baseline)
        << ", same seeds)\n\n| variant | metric | pairs | mean difference | sd | 95 % CI |\n|---|---|---|---|---|---|\n";
    for (const DiffRow& d : s.diffs)
      out << "| " << md_cell(d.variant) << " | " << md_cell(d.metric) << " | " << d.diff.n << " | "
          << format_number(d.diff.mean, false) << " | " << format_number(d.diff.sd, false) << " | " << ci_text(d.diff)
          << " |\n";
  }
  return out.str();
}

std::string to_csv(const Summary& s) {
  std::ostringstream out;
  out << "kind,variant,list,item,metric,missing,n,mean,sd,median,ci95_low,ci95_high,ci95_kind\n";
  for (const MetricRow& m : s.metrics)
    out << "metric," << csv_cell(m.variant) << ",,," << csv_cell(m.metric) << "," << m.missing << "," << csv_stats(m.stats)
        << "\n";
  for (const ItemRow& r : s.items)
    out << "item," << csv_cell(r.variant) << "," << csv_cell(r.list) << "," << csv_cell(r.item) << ","
        << csv_cell(r.field) << "," << r.missing << "," << csv_stats(r.stats) << "\n";
  for (const MoteRow& m : s.motes) {
    const std::string head = "mote_table," + csv_cell(m.variant) + ",motes," + csv_cell(m.id) + ",";
    const std::string missing = std::to_string(m.runs - m.localised);
    out << head << "abs_x_error_m," << missing << "," << csv_stats(m.abs_x) << "\n"
        << head << "abs_y_error_m," << missing << "," << csv_stats(m.abs_y) << "\n"
        << head << "error_m," << missing << "," << csv_stats(m.error) << "\n";
  }
  for (const DiffRow& d : s.diffs)
    out << "paired_difference," << csv_cell(d.variant + " - " + d.baseline) << ",,," << csv_cell(d.metric) << ",0,"
        << csv_stats(d.diff) << "\n";
  return out.str();
}

std::string console_text(const Summary& s) {
  std::ostringstream out;
  for (const VariantInfo& v : s.variants) {
    out << "\nVariant " << v.variant.name << " (" << v.runs << " runs; " << settings_text(v.variant) << ")\n";
    bool any_mote = false;
    for (const MoteRow& m : s.motes) any_mote = any_mote || m.variant == v.variant.name;
    if (any_mote) mote_table(out, s, v.variant.name);
    else metric_table(out, s, v.variant.name);
  }
  return out.str();
}

void write_summary(const std::filesystem::path& dir, const Summary& s) {
  write_file_atomic(dir / "summary.md", to_markdown(s));
  write_file_atomic(dir / "summary.csv", to_csv(s));
}

}  // namespace smartobj::sim::batch
