#pragma once
// A gzip file's content (zlib's own reader, independent of the writer under test); empty if it cannot be read.
#include <zlib.h>

#include <array>
#include <filesystem>
#include <string>

namespace smartobj::test {

inline std::string gunzip(const std::filesystem::path& p) {
  gzFile in = gzopen(p.c_str(), "rb");
  if (!in) return {};
  std::string out;
  std::array<char, 1 << 16> buf{};
  int n = 0;
  while ((n = gzread(in, buf.data(), static_cast<unsigned>(buf.size()))) > 0) out.append(buf.data(), static_cast<std::size_t>(n));
  gzclose(in);
  return out;
}

}  // namespace smartobj::test
