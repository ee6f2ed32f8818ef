#include "sim/batch/variant.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <set>

namespace smartobj::sim::batch {

namespace {

std::vector<std::string> split_key(const std::string& key, const std::string& flag) {
  std::vector<std::string> segs;
  std::string cur;
  for (char c : key) {
    if (c == '.') {
      segs.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  segs.push_back(cur);
  for (const std::string& s : segs)
    if (s.empty()) throw UsageError(flag + " " + key + ": empty segment in the key (expected a dotted path like robot.mass_kg)");
  return segs;
}

bool is_index(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Byte offset of a yaml-cpp mark, from its line and column (robust to how the scanner counts characters).
std::size_t offset_of(const std::string& text, const YAML::Mark& mark) {
  std::size_t pos = 0;
  for (int line = 0; line < mark.line && pos != std::string::npos; ++line) {
    pos = text.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  return pos == std::string::npos ? std::string::npos : pos + static_cast<std::size_t>(mark.column);
}

// The node at `segs`, or an undefined node; throws when the path runs through a scalar or past a list.
YAML::Node find_node(const YAML::Node& root, const std::vector<std::string>& segs, const std::string& key,
                     const std::string& flag) {
  YAML::Node cur = root;
  std::string walked;
  for (const std::string& seg : segs) {
    const std::string here = walked.empty() ? seg : walked + "." + seg;
    if (cur.IsSequence()) {
      if (!is_index(seg)) throw UsageError(flag + " " + key + ": '" + walked + "' is a list; '" + seg + "' is not an index");
      const std::size_t i = std::stoul(seg);
      if (i >= cur.size())
        throw UsageError(flag + " " + key + ": '" + walked + "' has " + std::to_string(cur.size()) + " items; index " + seg +
                         " is out of range");
      cur.reset(cur[i]);
    } else if (cur.IsMap()) {
      const YAML::Node& const_cur = cur;  // const lookup: never inserts
      const YAML::Node next = const_cur[seg];
      if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
      cur.reset(next);
    } else if (cur.IsScalar()) {
      throw UsageError(flag + " " + key + ": '" + walked + "' is a value, not a section; it has no key '" + seg + "'");
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    walked = here;
  }
  return cur;
}

// Extent [begin, end) of a scalar's source text, or npos when it cannot be found exactly (block scalars etc.).
std::pair<std::size_t, std::size_t> scalar_extent(const std::string& text, const YAML::Node& node) {
  const std::size_t begin = offset_of(text, node.Mark());
  constexpr auto kNone = std::pair{std::string::npos, std::string::npos};
  if (begin == std::string::npos || begin >= text.size()) return kNone;
  const std::string& value = node.Scalar();
  const char first = text[begin];
  if (first == '"' || first == '\'') {
    for (std::size_t i = begin + 1; i < text.size(); ++i) {
      if (text[i] == '\n') return kNone;
      if (first == '"' && text[i] == '\\') {
        ++i;
        continue;
      }
      if (text[i] == first) {
        if (first == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
          ++i;
          continue;
        }
        return {begin, i + 1};
      }
    }
    return kNone;
  }
  if (value.empty() || value.find('\n') != std::string::npos) return kNone;
  if (text.compare(begin, value.size(), value) != 0) return kNone;
  return {begin, begin + value.size()};
}

// Adds or replaces the key on the parsed document and re-emits it (line numbers change).
std::string set_by_emitting(const std::string& text, const std::vector<std::string>& segs, const Setting& s,
                            const std::string& flag) {
  YAML::Node root = YAML::Load(text);
  YAML::Node cur = root;
  for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
    const std::string& seg = segs[k];
    if (cur.IsSequence()) {
      cur.reset(cur[std::stoul(seg)]);  // find_node checked the index
      continue;
    }
    const YAML::Node& const_cur = cur;
    if (!cur.IsMap() || !const_cur[seg].IsDefined() || const_cur[seg].IsNull())
      cur[seg] = YAML::Node(YAML::NodeType::Map);
    cur.reset(cur[seg]);
  }
  YAML::Node value;
  try {
    value = YAML::Load(s.value);
  } catch (const YAML::Exception& e) {
    throw UsageError(flag + " " + s.key + "=" + s.value + ": the value is not valid YAML: " + e.msg);
  }
  if (cur.IsSequence()) cur[std::stoul(segs.back())] = value;
  else cur[segs.back()] = value;
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

// "A..B" (integers, A <= B) as its values A, A+1, ..., B; any other value as itself. Seeds and counts are swept
// this way (--vary generator.seed=1..30) without listing thirty values.
constexpr long long kMaxRangeValues = 10000;

bool parse_integer(const std::string& text, long long& out) {
  if (text.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stoll(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size();
}

void append_value(const std::string& flag_text, const std::string& v, std::vector<std::string>& values) {
  // A relative path (../x.csv) or a YAML list or map holding ".." is one value, not a range.
  const std::size_t dots = v.find("..");
  if (dots == std::string::npos || v.front() == '[' || v.front() == '{' || v.find('/') != std::string::npos) {
    values.push_back(v);
    return;
  }
  long long a = 0, b = 0;
  if (!parse_integer(v.substr(0, dots), a) || !parse_integer(v.substr(dots + 2), b))
    throw UsageError("--vary " + flag_text + ": '" + v + "': a range is two integers, A..B (e.g. 1..30)");
  if (b < a) throw UsageError("--vary " + flag_text + ": '" + v + "': the range ends before it starts");
  if (b - a + 1 > kMaxRangeValues)
    throw UsageError("--vary " + flag_text + ": '" + v + "': " + std::to_string(b - a + 1) + " values; at most " +
                     std::to_string(kMaxRangeValues));
  for (long long x = a; x <= b; ++x) values.push_back(std::to_string(x));
}

}  // namespace

VarySpec parse_vary(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError("--vary '" + text + "': expected KEY=V1,V2,... (e.g. robot.mass_kg=8,10)");
  VarySpec spec;
  spec.key = text.substr(0, eq);
  split_key(spec.key, "--vary");  // validates the segments
  const std::string list = text.substr(eq + 1);
  std::string cur;
  int depth = 0;
  for (char c : list) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      if (cur.empty()) throw UsageError("--vary " + text + ": empty value (expected KEY=V1,V2,...)");
      append_value(text, cur, spec.values);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (cur.empty()) throw UsageError("--vary " + text + ": empty value (expected KEY=V1,V2,...)");
  append_value(text, cur, spec.values);
  if (spec.values.size() > static_cast<std::size_t>(kMaxRangeValues))
    throw UsageError("--vary " + text + ": " + std::to_string(spec.values.size()) + " values; at most " +
                     std::to_string(kMaxRangeValues));
  std::set<std::string> seen;
  for (const std::string& v : spec.values) {
    if (!seen.insert(v).second) throw UsageError("--vary " + text + ": value '" + v + "' is listed twice");
  }
  return spec;
}

std::vector<Variant> expand_variants(const std::vector<VarySpec>& specs) {
  std::set<std::string> keys;
  for (const VarySpec& s : specs)
    if (!keys.insert(s.key).second) throw UsageError("--vary " + s.key + ": the key is varied twice");
  std::vector<std::vector<Setting>> combos{{}};
  for (const VarySpec& spec : specs) {
    std::vector<std::vector<Setting>> next;
    for (const auto& prefix : combos)
      for (const std::string& v : spec.values) {
        auto c = prefix;
        c.push_back({spec.key, v});
        next.push_back(std::move(c));
      }
    combos = std::move(next);
  }
  std::vector<Variant> variants;
  for (auto& c : combos) {
    Variant v;
    v.name = variant_name(c);
    v.settings = std::move(c);
    v.index = static_cast<int>(variants.size());
    variants.push_back(std::move(v));
  }
  return variants;
}

std::string variant_name(const std::vector<Setting>& settings) {
  if (settings.empty()) return "base";
  std::string raw, name;
  bool lossy = false;
  for (const Setting& s : settings) {
    if (!raw.empty()) {
      raw += '\n';
      name += '+';
    }
    raw += s.key + "=" + s.value;
    for (const std::string* part : {&s.key, &s.value}) {
      for (char c : *part) {
        const bool safe = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                          c == '_' || c == '-';
        name += safe ? c : '_';
        lossy = lossy || !safe;
      }
      if (part == &s.key) name += '=';
    }
  }
  if (name.size() > 120) {
    name.resize(120);
    lossy = true;
  }
  if (lossy) {
    char hash[24];
    std::snprintf(hash, sizeof hash, "-h%012llx", static_cast<unsigned long long>(fnv1a(raw) & 0xffffffffffffull));
    name += hash;
  }
  return name;
}

EditedScenario apply_settings(const std::string& yaml, const std::vector<Setting>& settings, const std::string& file,
                              const std::string& flag) {
  EditedScenario out;
  out.yaml = yaml;
  for (const Setting& s : settings) {
    const std::vector<std::string> segs = split_key(s.key, flag);
    if (s.value.find('\n') != std::string::npos) throw UsageError(flag + " " + s.key + ": a value must be on one line");
    YAML::Node root;
    try {
      root = YAML::Load(out.yaml);
    } catch (const YAML::Exception& e) {
      // Let the loader report the file's own syntax error with its location.
      return out;
    }
    if (!root.IsMap()) throw UsageError(flag + " " + s.key + ": " + file + " is not a YAML mapping");
    const YAML::Node node = find_node(root, segs, s.key, flag);
    if (node.IsDefined() && node.IsScalar()) {
      const auto [begin, end] = scalar_extent(out.yaml, node);
      if (begin != std::string::npos) {
        out.yaml.replace(begin, end - begin, s.value);
        continue;
      }
    }
    if (!node.IsDefined()) out.added_keys.push_back(s.key);
    out.yaml = set_by_emitting(out.yaml, segs, s, flag);
    out.lines_preserved = false;
  }
  return out;
}

}  // namespace smartobj::sim::batch
