#include "sim/batch/runs_table.hpp"

#include <charconv>
#include <map>
#include <sstream>

#include "sim/batch/layout.hpp"
#include "sim/batch/summary.hpp"

namespace smartobj::sim::batch {

namespace {

// The shortest text that reads back to the same double: the table is for reanalysis, unlike the summary's six
// significant digits.
std::string exact_cell(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

}  // namespace

std::string runs_csv(const std::vector<VariantData>& data) {
  std::vector<std::string> columns;
  std::map<std::string, std::size_t> column_of;
  for (const VariantData& d : data)
    for (const RunData& r : d.runs)
      for (const auto& [key, value] : r.scalars)
        if (column_of.try_emplace(key, columns.size()).second) columns.push_back(key);
  std::ostringstream out;
  out << "variant,seed";
  for (const std::string& c : columns) out << "," << csv_cell(c);
  out << "\n";
  for (const VariantData& d : data)
    for (const RunData& r : d.runs) {
      std::vector<std::string> cells(columns.size());
      for (const auto& [key, value] : r.scalars)
        if (value) cells[column_of.at(key)] = exact_cell(*value);
      out << csv_cell(d.variant.name) << "," << r.seed;
      for (const std::string& c : cells) out << "," << c;
      out << "\n";
    }
  return out.str();
}

void write_runs_table(const std::filesystem::path& dir, const std::vector<VariantData>& data) {
  write_file_atomic(dir / "runs.csv", runs_csv(data));
}

}  // namespace smartobj::sim::batch
