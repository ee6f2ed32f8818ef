#include "sim/batch/layout.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace smartobj::sim::batch {

namespace {
constexpr const char* kSeedPrefix = "seed-";

std::optional<std::uint64_t> seed_of(const std::string& name) {
  if (name.rfind(kSeedPrefix, 0) != 0 || name.size() == 5 || name.size() > 25) return std::nullopt;
  std::uint64_t v = 0;
  for (std::size_t i = 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return std::nullopt;
    v = v * 10 + static_cast<std::uint64_t>(name[i] - '0');
  }
  return v;
}
}  // namespace

std::string hidden_name(const std::string& name, const std::string& tag) {
  // Built by appending: gcc 12 at -O3 warns falsely (-Wrestrict) on chained operator+ of strings.
  std::string out(".");
  out.append(name).append(".").append(tag).append("-").append(std::to_string(::getpid()));
  return out;
}

fs::path runs_root(const fs::path& dir) { return dir / "runs"; }

fs::path run_path(const fs::path& dir, const std::string& variant, std::uint64_t seed) {
  return runs_root(dir) / variant / (kSeedPrefix + std::to_string(seed));
}

bool run_done(const fs::path& run_dir) {
  std::error_code ec;
  return fs::is_regular_file(run_dir / "metrics.json", ec);
}

std::size_t clean_stale(const fs::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  if (!fs::is_directory(runs_root(dir), ec)) return 0;
  for (const auto& variant : fs::directory_iterator(runs_root(dir))) {
    if (!variant.is_directory()) continue;
    std::vector<fs::path> stale;
    for (const auto& entry : fs::directory_iterator(variant.path()))
      if (entry.path().filename().string().rfind('.', 0) == 0) stale.push_back(entry.path());
    for (const fs::path& p : stale) {
      fs::remove_all(p, ec);
      ++removed;
    }
  }
  return removed;
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  const fs::path temp = path.parent_path() / hidden_name(path.filename().string(), "tmp");
  {
    std::ofstream out(temp, std::ios::binary);
    out << content;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temp.string());
  }
  fs::rename(temp, path);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_variant_info(const fs::path& dir, const Variant& v) {
  nlohmann::ordered_json j;
  j["name"] = v.name;
  j["index"] = v.index;
  j["settings"] = nlohmann::ordered_json::array();
  for (const Setting& s : v.settings) j["settings"].push_back({{"key", s.key}, {"value", s.value}});
  write_file_atomic(runs_root(dir) / v.name / "variant.json", j.dump(2) + "\n");
}

std::vector<Variant> read_variants(const fs::path& dir) {
  std::vector<Variant> out;
  std::error_code ec;
  if (!fs::is_directory(runs_root(dir), ec)) return out;
  for (const auto& entry : fs::directory_iterator(runs_root(dir))) {
    const fs::path info = entry.path() / "variant.json";
    if (entry.path().filename().string().rfind('.', 0) == 0 || !fs::is_regular_file(info, ec)) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_file(info));
      Variant v;
      v.name = j.at("name").get<std::string>();
      v.index = j.at("index").get<int>();
      for (const auto& s : j.at("settings")) v.settings.push_back({s.at("key").get<std::string>(), s.at("value").get<std::string>()});
      if (v.name != entry.path().filename().string()) throw std::runtime_error("name does not match the folder");
      out.push_back(std::move(v));
    } catch (const std::exception& e) {
      throw std::runtime_error(info.string() + ": invalid variant description: " + e.what());
    }
  }
  std::sort(out.begin(), out.end(), [](const Variant& a, const Variant& b) {
    return a.index != b.index ? a.index < b.index : a.name < b.name;
  });
  return out;
}

std::vector<FinishedRun> finished_runs(const fs::path& dir, const std::string& variant) {
  std::vector<FinishedRun> out;
  std::error_code ec;
  const fs::path root = runs_root(dir) / variant;
  if (!fs::is_directory(root, ec)) return out;
  for (const auto& entry : fs::directory_iterator(root)) {
    const auto seed = seed_of(entry.path().filename().string());
    if (seed && run_done(entry.path())) out.push_back({variant, *seed, entry.path()});
  }
  std::sort(out.begin(), out.end(), [](const FinishedRun& a, const FinishedRun& b) { return a.seed < b.seed; });
  return out;
}

DirLock::DirLock(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path p = dir / ".lock";
  fd_ = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + p.string());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw UsageError(dir.string() + " is in use by another smartobj mc or merge (lock " + p.string() + ")");
  }
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace smartobj::sim::batch
