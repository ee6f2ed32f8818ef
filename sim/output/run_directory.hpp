#pragma once
// A run's output folder, written atomically: files go into a hidden temporary sibling, and commit()
// renames it into place. A run that fails or is killed leaves no half-written run directory behind.
#include <filesystem>
#include <string>

namespace smartobj::sim::output {

class RunDirectory {
 public:
  explicit RunDirectory(std::filesystem::path final_path);
  ~RunDirectory();  // removes the temporary folder unless committed
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  // Path of a file inside the (temporary) folder.
  std::filesystem::path file(const std::string& name) const { return temp_ / name; }
  void write_text(const std::string& name, const std::string& content) const;
  // Moves the folder into place, replacing an earlier run directory of the same name.
  void commit();
  const std::filesystem::path& final_path() const { return final_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace smartobj::sim::output
