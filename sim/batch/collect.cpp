#include "sim/batch/collect.hpp"

#include <map>

#include "sim/batch/layout.hpp"

namespace smartobj::sim::batch {

namespace {

using json = nlohmann::json;

std::string join(const std::string& prefix, const std::string& key) { return prefix.empty() ? key : prefix + "." + key; }

// Numeric leaves of `j` under `prefix`; lists of objects are not expected below a list item.
void leaves(const json& j, const std::string& prefix, std::vector<std::pair<std::string, Value>>& out) {
  if (j.is_null()) out.emplace_back(prefix, std::nullopt);
  else if (j.is_boolean()) out.emplace_back(prefix, j.get<bool>() ? 1.0 : 0.0);
  else if (j.is_number()) out.emplace_back(prefix, j.get<double>());
  else if (j.is_object())
    for (const auto& [k, v] : j.items()) leaves(v, join(prefix, k), out);
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) leaves(j[i], join(prefix, std::to_string(i)), out);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool is_item_list(const json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const auto& e : j)
    if (!e.is_object()) return false;
  return true;
}

std::string item_key(const json& item, std::size_t index) {
  for (const char* k : {"id", "name"}) {
    if (!item.contains(k)) continue;
    const json& v = item[k];
    if (v.is_number_integer()) return std::to_string(v.get<long long>());
    if (v.is_string()) return v.get<std::string>();
  }
  return std::to_string(index);
}

std::optional<std::pair<double, double>> xy(const json& item, const char* key) {
  if (!item.contains(key)) return std::nullopt;
  const json& v = item[key];
  if (!v.is_array() || v.size() < 2 || !v[0].is_number() || !v[1].is_number()) return std::nullopt;
  return std::pair{v[0].get<double>(), v[1].get<double>()};
}

void walk(const json& j, const std::string& prefix, RunData& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = join(prefix, k);
    if (prefix.empty() && k == "seed") continue;
    if (is_item_list(v)) {
      // Per-item values, and the mean of each field over the items of this run.
      std::vector<std::string> fields;
      std::map<std::string, std::pair<double, int>> sums;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string id = item_key(v[i], i);
        std::vector<std::pair<std::string, Value>> fl;
        for (const auto& [fk, fv] : v[i].items())
          if (fk != "id") leaves(fv, fk, fl);
        for (const auto& [field, value] : fl) {
          out.items.push_back({key, id, field, value});
          if (!is_measurement(field)) continue;
          auto [it, fresh] = sums.try_emplace(field, 0.0, 0);
          if (fresh) fields.push_back(field);
          if (value) {
            it->second.first += *value;
            it->second.second += 1;
          }
        }
        if (k == "motes") {
          const auto t = xy(v[i], "true_xy");
          if (t) {
            MotePosition m{id, t->first, t->second, std::nullopt, std::nullopt};
            if (const auto e = xy(v[i], "est_xy")) {
              m.est_x = e->first;
              m.est_y = e->second;
            }
            out.motes.push_back(m);
          }
        }
      }
      for (const std::string& f : fields) {
        const auto& [sum, n] = sums[f];
        out.scalars.emplace_back(key + "[*]." + f, n > 0 ? Value(sum / n) : std::nullopt);
      }
    } else if (v.is_object()) {
      walk(v, key, out);
    } else {
      leaves(v, key, out.scalars);
    }
  }
}

}  // namespace

bool is_measurement(const std::string& field) {
  const std::string head = field.substr(0, field.find('.'));
  return head != "id" && !ends_with(head, "_id") && !ends_with(head, "_xy");
}

RunData flatten_metrics(const nlohmann::json& metrics, std::uint64_t seed) {
  RunData r;
  r.seed = seed;
  if (metrics.is_object()) walk(metrics, "", r);
  return r;
}

std::vector<VariantData> collect(const std::filesystem::path& dir) {
  std::vector<VariantData> out;
  for (Variant& v : read_variants(dir)) {
    VariantData d;
    for (const FinishedRun& run : finished_runs(dir, v.name)) {
      const std::filesystem::path file = run.path / "metrics.json";
      json j;
      try {
        j = json::parse(read_file(file));
      } catch (const json::exception& e) {
        throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
      }
      d.runs.push_back(flatten_metrics(j, run.seed));
    }
    d.variant = std::move(v);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace smartobj::sim::batch
