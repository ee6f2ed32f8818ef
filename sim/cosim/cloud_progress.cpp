#include "sim/cosim/cloud_progress.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>

namespace smartobj::sim::cosim {

void CloudProgress::report_built(const std::string& object, const StoredBlocks& got, double seconds,
                                 std::chrono::steady_clock::time_point start) {
  if (built_ == 0 || start < first_start_) first_start_ = start;
  last_end_ = std::max(last_end_, std::chrono::steady_clock::now());
  ++built_;
  if (!got.cache_file.empty()) cache_file_ = got.cache_file;
  if (!out_) return;
  *out_ << "descriptor cloud " << done_ << "/" << clouds_ << " (" << object << "): " << got.views << " views, "
        << got.blocks.size() << " blocks, built in " << std::fixed << std::setprecision(1) << seconds << " s\n"
        << std::defaultfloat << std::flush;
}

void CloudProgress::finish() const {
  if (!out_ || built_ == 0) return;
  *out_ << "descriptor clouds: " << built_ << " of " << clouds_ << " built in " << std::fixed
        << std::setprecision(1) << std::chrono::duration<double>(last_end_ - first_start_).count() << " s"
        << std::defaultfloat;
  if (!cache_file_.empty())
    *out_ << ", cached in " << std::filesystem::path(cache_file_).parent_path().string() << " for later runs";
  else
    *out_ << " (no cache folder: set SMARTOBJ_CACHE_DIR or HOME to keep them)";
  *out_ << "\n" << std::flush;
}

}  // namespace smartobj::sim::cosim
