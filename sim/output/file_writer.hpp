#pragma once
// A file written in pieces as a run goes, plain or gzip-compressed (zlib, default level): the bytes of a
// gzip file are a pure function of what was written (no name or time in its header), as a run's outputs must be.
// The file has no name: it is made with O_TMPFILE in a folder (or, where that folder's file system cannot,
// named and unlinked at once), so however the process ends the kernel frees it, and nothing outside the
// process can delete it under the run. copy_to() writes its bytes into a named file once it is closed.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "sim/scenario/event_selection.hpp"

namespace smartobj::sim::output {

class FileWriter {
 public:
  // An empty unnamed file in `folder`; `what` names it in errors ("the event log"). Throws std::runtime_error
  // naming both when it cannot be made.
  FileWriter(const std::filesystem::path& folder, std::string what, scenario::EventCompression compression);
  ~FileWriter();  // frees the file
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  void write(std::string_view bytes);
  // Ends the compressed stream; throws if anything could not be written (the file is then not copied). No write()
  // after it.
  void close();
  bool closed() const { return closed_; }
  // After close(): creates (or truncates) `path` and writes the file's bytes there; throws naming `path`.
  void copy_to(const std::filesystem::path& path) const;
  std::uintmax_t size() const { return size_; }  // bytes in the file

 private:
  struct Deflater;
  void put(const char* data, std::size_t size);

  std::string what_;
  int fd_ = -1;
  std::uintmax_t size_ = 0;
  std::unique_ptr<Deflater> deflater_;  // null: plain
  bool closed_ = false;
  bool failed_ = false;  // a write threw: the file is incomplete, and copy_to() refuses it
};

}  // namespace smartobj::sim::output
