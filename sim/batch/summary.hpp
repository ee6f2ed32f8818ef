#pragma once
// The statistics of a batch, computed only from the run directories (variants by index then name, runs by
// seed), so they do not depend on the number of workers or on completion order; and their text forms,
// with fixed number formatting so identical inputs give byte-identical summary.md and summary.csv.
#include <filesystem>
#include <string>
#include <vector>

#include "sim/batch/collect.hpp"
#include "sim/batch/stats.hpp"

namespace smartobj::sim::batch {

struct MetricRow {
  std::string variant, metric;
  std::size_t missing = 0;  // runs where the metric is null or absent
  Stats stats;
};

struct ItemRow {
  std::string variant, list, item, field;
  std::size_t missing = 0;
  Stats stats;
};

// One line of the paper's Table 1: mean absolute x and y error and mean Euclidean error of a mote's estimate.
struct MoteRow {
  std::string variant, id;
  std::size_t runs = 0, localised = 0;
  Stats abs_x, abs_y, error;
};

// Paired difference variant - baseline over the seeds both have (common random numbers).
struct DiffRow {
  std::string variant, baseline, metric;
  Stats diff;
};

struct VariantInfo {
  Variant variant;
  std::size_t runs = 0;
};

struct Summary {
  std::vector<VariantInfo> variants;
  std::vector<MetricRow> metrics;
  std::vector<ItemRow> items;
  std::vector<MoteRow> motes;  // "all" rows pool every mote of a variant
  std::vector<DiffRow> diffs;
};

Summary summarise(const std::vector<VariantData>& data);
std::string to_markdown(const Summary& s);
std::string to_csv(const Summary& s);
// What the mc and merge commands print at the end: Table 1 when there are motes, else the metric tables.
std::string console_text(const Summary& s);
// Writes DIR/summary.md and DIR/summary.csv atomically.
void write_summary(const std::filesystem::path& dir, const Summary& s);

// Fixed formatting: "%.6g" (or "-" / "" for NaN in Markdown / CSV).
std::string format_number(double v, bool csv);
// A CSV field, quoted when it holds a comma, a quote or a newline.
std::string csv_cell(const std::string& text);

}  // namespace smartobj::sim::batch
