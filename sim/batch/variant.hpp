#pragma once
// Variants of a scenario for a Monte Carlo batch: `--vary KEY=V1,V2` flags, their cartesian product,
// a stable file-system-safe name per variant, and the edit of the scenario's YAML text that applies it.
#include <stdexcept>
#include <string>
#include <vector>

namespace smartobj::sim::batch {

// A bad flag or argument of the batch commands (the CLI maps it to the usage exit code).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Setting {
  std::string key;    // dotted path into the scenario document: robot.odometry_error.wheel_sigma_per_sqrt_m
  std::string value;  // YAML text, as given on the command line
};

struct VarySpec {
  std::string key;
  std::vector<std::string> values;
};

struct Variant {
  std::string name;               // directory name under runs/
  std::vector<Setting> settings;  // empty for the base scenario
  int index = 0;                  // position in the cartesian product (the first is the paired-difference baseline)
};

// "KEY=V1,V2,...": commas inside [] or {} do not split, so list values work ("robot.start=[1,2]" is one value).
// A value A..B (integers, A <= B, at most 10000 of them) stands for A, A+1, ..., B: "generator.seed=1..30".
VarySpec parse_vary(const std::string& text);
// Cartesian product, the first --vary outermost; no specs gives the single variant "base".
std::vector<Variant> expand_variants(const std::vector<VarySpec>& specs);
// "key=value+key=value" with the full keys, characters outside [A-Za-z0-9._=+-] replaced by '_'; when that
// replacement or truncation to 120 characters could make two names collide, an FNV-1a hash of the exact text
// is appended. Depends only on the settings, never on the position of the variant: stable across runs.
std::string variant_name(const std::vector<Setting>& settings);

struct EditedScenario {
  std::string yaml;
  // True when every setting replaced a value in place, so line:column in loader errors are those of the
  // original file. False when a key had to be added and the document was re-emitted.
  bool lines_preserved = true;
  std::vector<std::string> added_keys;  // keys not present in the file (defaults overridden)
};
// Applies the settings to the YAML text; `file` names the document in errors and `flag` the option the settings
// came from (mc --vary, run --set). Throws UsageError naming the key when the path cannot exist (it runs through
// a scalar, a bad list index, an empty segment).
EditedScenario apply_settings(const std::string& yaml, const std::vector<Setting>& settings, const std::string& file,
                              const std::string& flag = "--vary");

}  // namespace smartobj::sim::batch
