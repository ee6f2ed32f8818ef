#include "core/io/run_directory.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace smartobj::core::io {

namespace fs = std::filesystem;

namespace {
fs::path sibling(const fs::path& p, const std::string& tag) {
  return p.parent_path() / ("." + p.filename().string() + "." + tag + "-" + std::to_string(::getpid()));
}
}  // namespace

RunDirectory::RunDirectory(fs::path final_path) : final_(std::move(final_path)) {
  if (final_.filename().empty()) final_ = final_.parent_path();
  if (!final_.parent_path().empty()) fs::create_directories(final_.parent_path());
  temp_ = sibling(final_, "partial");
  fs::remove_all(temp_);
  fs::create_directory(temp_);
}

RunDirectory::~RunDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void RunDirectory::write_text(const std::string& name, const std::string& content) const {
  fs::create_directories(file(name).parent_path());
  std::ofstream out(file(name), std::ios::binary);
  out << content;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file(name).string());
}

void RunDirectory::move_in(const std::string& name, const fs::path& source) const {
  fs::create_directories(file(name).parent_path());
  std::error_code ec;
  fs::rename(source, file(name), ec);
  if (ec) {  // another file system: copy instead
    fs::copy_file(source, file(name), fs::copy_options::overwrite_existing);
    fs::remove(source, ec);
  }
}

void RunDirectory::commit() {
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    if (!fs::is_directory(final_, ec))
      throw std::runtime_error("output path " + final_.string() + " exists and is not a directory");
    const fs::path old = sibling(final_, "old");
    fs::rename(final_, old);
    fs::rename(temp_, final_);
    fs::remove_all(old, ec);
  } else {
    fs::rename(temp_, final_);
  }
  committed_ = true;
}

}  // namespace smartobj::core::io
