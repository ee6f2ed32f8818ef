// A file written in pieces reads back as the bytes given, plain or through gzip, and the gzip bytes depend on
// the content only (no name or time in the header), as a run's outputs must.
#include "sim/output/file_writer.hpp"

#include <gtest/gtest.h>

#include "tests/support/gunzip.hpp"
#include "tests/support/slurp.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::output {
namespace {

namespace fs = std::filesystem;
using scenario::EventCompression;

// Lines of varied length and more than one zlib chunk in all, written in uneven pieces.
std::string sample_text() {
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "{\"t\":" + std::to_string(i * 0.01) + ",\"n\":" + std::to_string(i * i % 9973) + "}\n";
  return text;
}

// Written into an unnamed file in the temporary folder, then copied to `path`.
void write_in_pieces(const fs::path& path, EventCompression compression, const std::string& text) {
  FileWriter w(fs::temp_directory_path(), "the test's file", compression);
  for (std::size_t at = 0, piece = 1; at < text.size(); at += piece, piece = piece * 7 % 100003 + 1)
    w.write(std::string_view(text).substr(at, piece));
  w.close();
  w.copy_to(path);
  EXPECT_EQ(fs::file_size(path), w.size());
}

TEST(FileWriter, PlainAndGzipReadBackAsTheBytesWritten) {
  const std::string text = sample_text();
  const fs::path plain = smartobj::test::temp_path("smartobj-file-writer-plain");
  const fs::path gz = smartobj::test::temp_path("smartobj-file-writer.gz");
  write_in_pieces(plain, EventCompression::kNone, text);
  write_in_pieces(gz, EventCompression::kGzip, text);
  EXPECT_EQ(test::slurp(plain), text);
  EXPECT_EQ(test::gunzip(gz), text);
  EXPECT_LT(fs::file_size(gz), text.size() / 3);
  const std::string first = test::slurp(gz);
  write_in_pieces(gz, EventCompression::kGzip, text);
  EXPECT_EQ(test::slurp(gz), first) << "the same content gives the same gzip bytes";
  fs::remove(plain);
  fs::remove(gz);
}

TEST(FileWriter, AnEmptyGzipFileIsAValidStream) {
  const fs::path gz = smartobj::test::temp_path("smartobj-file-writer-empty.gz");
  write_in_pieces(gz, EventCompression::kGzip, "");
  EXPECT_GT(fs::file_size(gz), 0u);
  EXPECT_EQ(test::gunzip(gz), "");
  fs::remove(gz);
}

TEST(FileWriter, AFolderOrCopyThatCannotBeWrittenIsNamed) {
  const auto error_of = [](auto&& f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string folder = error_of([] { FileWriter w("/nonexistent-folder", "the log", EventCompression::kNone); });
  EXPECT_NE(folder.find("the log (an unnamed file in /nonexistent-folder)"), std::string::npos) << folder;
  FileWriter w(fs::temp_directory_path(), "the log", EventCompression::kNone);
  w.write("a line\n");
  const std::string early = error_of([&] { w.copy_to(smartobj::test::temp_path("smartobj-file-writer-early")); });
  EXPECT_NE(early.find("still being written"), std::string::npos) << early;
  w.close();
  const std::string copy = error_of([&] { w.copy_to("/nonexistent-folder/events.jsonl"); });
  EXPECT_NE(copy.find("cannot write /nonexistent-folder/events.jsonl"), std::string::npos) << copy;
}

}  // namespace
}  // namespace smartobj::sim::output
