#include "sim/cosim/block_file.hpp"

#include <cctype>
#include <cstdint>
#include <sstream>

#include "core/vision/cloud_block.hpp"

namespace smartobj::sim::cosim {

namespace {

std::string hex_bytes(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  s.reserve(bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// A decimal count of at most `max_digits` digits, or -1.
long decimal(const std::string& s, std::size_t max_digits) {
  if (s.empty() || s.size() > max_digits) return -1;
  long v = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
    v = v * 10 + (c - '0');
  }
  return v;
}

BlockFile failed(std::size_t line, const std::string& why) {
  BlockFile f;
  f.error = "line " + std::to_string(line) + ": " + why;
  return f;
}

}  // namespace

std::string format_block_file(const std::vector<core::mote::DescriptorBlock>& blocks, const std::string& comment) {
  std::ostringstream out;
  out << "# smartobj descriptor blocks: sid,hex bytes (core/vision/cloud_block.hpp, format v"
      << static_cast<int>(core::vision::kBlockVersion) << "), closed by end,<block count>\n";
  if (!comment.empty()) out << "# " << comment << "\n";
  out << "sid,data\n";
  for (const auto& b : blocks) out << b.sid << "," << hex_bytes(b.bytes) << "\n";
  out << "end," << blocks.size() << "\n";
  return out.str();
}

BlockFile parse_block_file(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool header = false, closed = false;
  std::size_t n = 0;
  BlockFile file;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (closed) return failed(n, "text after the closing end line");
    if (!header) {
      if (line != "sid,data") return failed(n, "expected the header 'sid,data'");
      header = true;
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string::npos) return failed(n, "expected 'sid,hex bytes' or 'end,count'");
    const std::string head = line.substr(0, comma), rest = line.substr(comma + 1);
    if (head == "end") {
      const long count = decimal(rest, 6);
      if (count < 0) return failed(n, "expected a block count after 'end,'");
      if (static_cast<std::size_t>(count) != file.blocks.size())
        return failed(n, "the file says " + std::to_string(count) + " blocks and holds " +
                             std::to_string(file.blocks.size()));
      closed = true;
      continue;
    }
    const long sid = decimal(head, 5);
    if (sid < 0 || sid > 65535) return failed(n, "expected a SID from 0 to 65535");
    if (rest.empty() || rest.size() % 2 != 0) return failed(n, "expected an even, non-zero number of hex digits");
    core::mote::DescriptorBlock b;
    b.sid = static_cast<std::uint16_t>(sid);
    b.bytes.reserve(rest.size() / 2);
    for (std::size_t i = 0; i < rest.size(); i += 2) {
      const int hi = hex_digit(rest[i]), lo = hex_digit(rest[i + 1]);
      if (hi < 0 || lo < 0) return failed(n, "expected lower-case hex digits");
      b.bytes.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    }
    file.blocks.push_back(std::move(b));
  }
  if (!header) return failed(n, "no 'sid,data' header (an empty or cut file)");
  if (!closed) return failed(n, "no closing 'end,count' line (the file was cut short)");
  return file;
}

std::string check_cloud_blocks(const std::vector<core::mote::DescriptorBlock>& blocks) {
  core::vision::Method first = core::vision::Method::kMobif;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const auto& b = blocks[i];
    if (b.sid != i)
      return "block " + std::to_string(i) + " has SID " + std::to_string(b.sid) + " (blocks out of order)";
    const core::vision::BlockDecode d = core::vision::decode_block(b.bytes);
    if (!d.ok) return "block SID " + std::to_string(b.sid) + ": " + d.error;
    if (i == 0) first = d.method;
    if (d.method != first)
      return "block SID " + std::to_string(b.sid) + " is of another method than block 0";
  }
  return "";
}

}  // namespace smartobj::sim::cosim
