#include "sim/output/file_writer.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace smartobj::sim::output {

struct FileWriter::Deflater {
  z_stream stream{};
  std::array<char, 1 << 16> chunk{};
};

namespace {
// windowBits 15 + 16: a gzip header and trailer around the deflate stream, with zero mtime and no name.
constexpr int kGzipWindowBits = 15 + 16;
constexpr int kMemLevel = 8;

std::string error_text() { return std::strerror(errno); }

// Writes all of [data, data + size) to fd; false on an error (errno tells).
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) errno = EIO;  // no error reported, and no progress
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// An unnamed file in `folder`: O_TMPFILE where the file system has it, else a unique name removed at once.
int open_unnamed(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0 || (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)) return fd;
  std::string name = (folder / "smartobj-unnamed-XXXXXX").string();
  const int named = ::mkostemp(name.data(), O_CLOEXEC);
  if (named >= 0) ::unlink(name.c_str());
  return named;
}
}  // namespace

FileWriter::FileWriter(const std::filesystem::path& folder, std::string what, scenario::EventCompression compression)
    : what_(std::move(what) + " (an unnamed file in " + folder.string() + ")") {
  if (compression == scenario::EventCompression::kGzip) {
    auto deflater = std::make_unique<Deflater>();
    if (deflateInit2(&deflater->stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, kGzipWindowBits, kMemLevel,
                     Z_DEFAULT_STRATEGY) != Z_OK)
      throw std::runtime_error("cannot start gzip compression of " + what_);
    deflater_ = std::move(deflater);
  }
  // Last, so nothing can throw after it: a constructor that throws runs no destructor to close the file.
  fd_ = open_unnamed(folder);
  if (fd_ < 0) {
    if (deflater_) deflateEnd(&deflater_->stream);
    throw std::runtime_error("cannot create " + what_ + ": " + error_text());
  }
}

FileWriter::~FileWriter() {
  if (deflater_) deflateEnd(&deflater_->stream);
  if (fd_ >= 0) ::close(fd_);
}

void FileWriter::put(const char* data, std::size_t size) {
  if (!write_all(fd_, data, size)) {
    failed_ = true;
    throw std::runtime_error("cannot write " + what_ + ": " + error_text());
  }
  size_ += size;
}

void FileWriter::write(std::string_view bytes) {
  if (!deflater_) return put(bytes.data(), bytes.size());
  z_stream& z = deflater_->stream;
  // zlib's next_in is not const-qualified; deflate() only reads it.
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  // Until zlib leaves room in the chunk: then it has taken all the input and holds no output back.
  do {
    z.next_out = reinterpret_cast<Bytef*>(deflater_->chunk.data());
    z.avail_out = static_cast<uInt>(deflater_->chunk.size());
    deflate(&z, Z_NO_FLUSH);
    put(deflater_->chunk.data(), deflater_->chunk.size() - z.avail_out);
  } while (z.avail_out == 0);
}

void FileWriter::close() {
  if (closed_ || failed_) return;
  if (!deflater_) {
    closed_ = true;
    return;
  }
  z_stream& z = deflater_->stream;
  z.next_in = nullptr;
  z.avail_in = 0;
  int status = Z_OK;
  do {
    z.next_out = reinterpret_cast<Bytef*>(deflater_->chunk.data());
    z.avail_out = static_cast<uInt>(deflater_->chunk.size());
    status = deflate(&z, Z_FINISH);
    put(deflater_->chunk.data(), deflater_->chunk.size() - z.avail_out);
  } while (status == Z_OK);
  if (status != Z_STREAM_END) {
    failed_ = true;
    throw std::runtime_error("cannot finish gzip compression of " + what_);
  }
  closed_ = true;
}

void FileWriter::copy_to(const std::filesystem::path& path) const {
  const auto fail = [&](const std::string& why) { return std::runtime_error("cannot write " + path.string() + ": " + why); };
  if (failed_) throw fail("an earlier write of " + what_ + " failed");
  if (!closed_) throw fail(what_ + " is still being written");
  const int out = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (out < 0) throw fail(error_text());
  std::vector<char> chunk(1 << 20);
  for (std::uintmax_t at = 0; at < size_;) {
    const ssize_t n = ::pread(fd_, chunk.data(), chunk.size(), static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || !write_all(out, chunk.data(), static_cast<std::size_t>(n))) {
      const std::string why = n == 0 ? what_ + " ended early" : error_text();
      ::close(out);
      throw fail(why);
    }
    at += static_cast<std::uintmax_t>(n);
  }
  if (::close(out) != 0) throw fail(error_text());
}

}  // namespace smartobj::sim::output
