#pragma once
// A run's output folder, written atomically: files go into a hidden temporary sibling, and commit()
// renames it into place. A run that fails or is killed leaves no half-written run directory behind.
#include <filesystem>
#include <string>

namespace smartobj::core::io {

class RunDirectory {
 public:
  explicit RunDirectory(std::filesystem::path final_path);
  ~RunDirectory();  // removes the temporary folder unless committed
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  // Path of a file inside the (temporary) folder.
  std::filesystem::path file(const std::string& name) const { return temp_ / name; }
  // `name` may hold sub-folders ("recognitions/mote1.png"); they are created.
  void write_text(const std::string& name, const std::string& content) const;
  // Moves a file written elsewhere (a video recorded during the run) into the folder as `name`.
  void move_in(const std::string& name, const std::filesystem::path& source) const;
  // Moves the folder into place, replacing an earlier run directory of the same name.
  void commit();
  const std::filesystem::path& final_path() const { return final_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace smartobj::core::io
