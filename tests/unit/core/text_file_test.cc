#include "sw/core/text_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("covis_text_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::vector<std::string> ReadAll(const fs::path& path, TextLimits limits = {}) {
  TextFileReader in(path, "test file", limits);
  std::vector<std::string> lines;
  for (std::string line; in.ReadLine(line);) lines.push_back(line);
  return lines;
}

TEST(TextFileReaderTest, ReadsLinesWithEitherEnding) {
  const fs::path p = Write("ends.txt", "a b\r\nc\n\nlast");
  EXPECT_EQ(ReadAll(p), (std::vector<std::string>{"a b", "c", "", "last"}));
  fs::remove(p);
}

TEST(TextFileReaderTest, LongLineIsRefusedWithItsNumber) {
  const fs::path p = Write("long.txt", "ok\n" + std::string(100, 'x') + "\n");
  try {
    ReadAll(p, {1 << 20, 64});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: line longer than 64 bytes"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

TEST(TextFileReaderTest, LargeFileIsRefused) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "0123456789\n";
  const fs::path p = Write("large.txt", text);
  EXPECT_THROW(ReadAll(p, {4096, 64}), InputError);
  EXPECT_EQ(ReadAll(p, {1 << 20, 64}).size(), 1000u);
  fs::remove(p);
}

TEST(TextFileReaderTest, EndlessFileWithoutNewlinesStops) {
  // /dev/zero never ends and has no newline: the line limit must stop it.
  EXPECT_THROW(ReadAll("/dev/zero"), InputError);
}

TEST(TextFileReaderTest, MissingFileAndDirectoryAreInputErrors) {
  EXPECT_THROW(TextFileReader("/nonexistent/covis.txt"), InputError);
  EXPECT_THROW(TextFileReader(fs::temp_directory_path()), InputError);
}

}  // namespace
}  // namespace covis
