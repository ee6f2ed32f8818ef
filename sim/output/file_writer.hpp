#pragma once
// A file written in pieces as a run goes, plain or gzip-compressed (zlib, default level): the bytes of a
// gzip file are a pure function of what was written (no name or time in its header), as a run's outputs must be.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string_view>

#include "sim/scenario/event_selection.hpp"

namespace smartobj::sim::output {

class FileWriter {
 public:
  // Creates (or truncates) `path`; throws std::runtime_error naming it when it cannot.
  FileWriter(std::filesystem::path path, scenario::EventCompression compression);
  ~FileWriter();  // closes without the checks of close(): after an error, whatever was written stays behind
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  void write(std::string_view bytes);
  // Ends the compressed stream and closes the file; throws if anything could not be written.
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Deflater;
  void put(const char* data, std::size_t size);

  std::filesystem::path path_;
  std::ofstream out_;
  std::unique_ptr<Deflater> deflater_;  // null: plain
  bool closed_ = false;
};

}  // namespace smartobj::sim::output
