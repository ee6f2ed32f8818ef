#pragma once
// Reads the finished runs of a batch folder back into numbers. Generic over metrics.json: every numeric
// (or boolean, as 0/1) leaf is a metric under its dotted key ("radio.sent"); null is a missing value;
// strings are ignored, and so is the top-level "seed" (it identifies the run, it is not a measurement).
// A list of objects ("motes", "objects") becomes per-item values keyed by the item's "id" (or "name", or
// its position): motes.3.error_m; and each of its numeric fields also gets a per-run mean over the items,
// "motes[*].error_m", which is summarised like any other metric (e.g. objects[*].recognised is a rate).
// An item's identifiers and positions (mote_id, true_xy, est_xy) are kept per item (the regression suite
// checks them) but get no per-run mean, and the summary does not average them (is_measurement).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/batch/variant.hpp"

namespace smartobj::sim::batch {

using Value = std::optional<double>;  // nullopt = missing (null in metrics.json)

struct ItemValue {
  std::string list, item, field;
  Value value;
};

// The position of one mote as the paper's Table 1 needs it; est is missing when it was never localised.
struct MotePosition {
  std::string id;
  double true_x = 0, true_y = 0;
  std::optional<double> est_x, est_y;
};

struct RunData {
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, Value>> scalars;  // in metrics.json order, list means after them
  std::vector<ItemValue> items;
  std::vector<MotePosition> motes;
};

struct VariantData {
  Variant variant;
  std::vector<RunData> runs;  // sorted by seed
};

RunData flatten_metrics(const nlohmann::json& metrics, std::uint64_t seed);
// False for a field that names an item ("mote_id") or places it ("true_xy.0", "est_xy"): its mean over the
// items of a run, or over runs, has no meaning (Table 1 reads the positions itself).
bool is_measurement(const std::string& field);
// All variants of DIR (sorted by index, name) with their finished runs (sorted by seed). Throws
// std::runtime_error naming the file when a metrics.json is not valid JSON.
std::vector<VariantData> collect(const std::filesystem::path& dir);

}  // namespace smartobj::sim::batch
