#include "sim/output/file_writer.hpp"

#include <zlib.h>

#include <array>
#include <stdexcept>

namespace smartobj::sim::output {

struct FileWriter::Deflater {
  z_stream stream{};
  std::array<char, 1 << 16> chunk{};
};

namespace {
// windowBits 15 + 16: a gzip header and trailer around the deflate stream, with zero mtime and no name.
constexpr int kGzipWindowBits = 15 + 16;
constexpr int kMemLevel = 8;
}  // namespace

FileWriter::FileWriter(std::filesystem::path path, scenario::EventCompression compression) : path_(std::move(path)) {
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create " + path_.string());
  if (compression == scenario::EventCompression::kGzip) {
    deflater_ = std::make_unique<Deflater>();
    if (deflateInit2(&deflater_->stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, kGzipWindowBits, kMemLevel,
                     Z_DEFAULT_STRATEGY) != Z_OK)
      throw std::runtime_error("cannot start gzip compression of " + path_.string());
  }
}

FileWriter::~FileWriter() {
  if (deflater_) deflateEnd(&deflater_->stream);
}

void FileWriter::put(const char* data, std::size_t size) {
  out_.write(data, static_cast<std::streamsize>(size));
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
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
  if (closed_) return;
  closed_ = true;
  if (deflater_) {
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
    if (status != Z_STREAM_END) throw std::runtime_error("cannot finish gzip compression of " + path_.string());
  }
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
}

}  // namespace smartobj::sim::output
