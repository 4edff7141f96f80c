#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

namespace covis {

// Bounds on a text file covis parses, so that a wrong file (a binary, /dev/zero, a file with no newline) is
// refused with a message instead of growing memory without end.
struct TextLimits {
  std::size_t max_bytes = std::size_t{256} << 20;  // the largest trajectory or list of the data sets is ~20 MB
  std::size_t max_line = std::size_t{64} << 10;    // the longest real line is a path or a 3x4 pose, < 4 KiB
};

// Reads a text file line by line within `limits`. Throws InputError naming the file when it cannot be opened,
// is a directory, holds a line longer than max_line (with its line number) or more than max_bytes. "\r\n"
// line ends are read as "\n".
class TextFileReader {
 public:
  // `what` names the file's role in messages ("trajectory file").
  explicit TextFileReader(const std::filesystem::path& path, const std::string& what = "text file",
                          TextLimits limits = {});

  // The next line without its end; false at the end of the file.
  bool ReadLine(std::string& line);
  // 1-based number of the line ReadLine returned last.
  int line_number() const { return line_number_; }
  // The next `n` bytes as they are (binary data behind a text header); false when the file ends first.
  bool ReadBytes(char* out, std::size_t n);
  // Bytes consumed so far, line ends included.
  std::size_t bytes_read() const { return bytes_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::string what_;
  TextLimits limits_;
  std::ifstream in_;
  std::size_t bytes_ = 0;
  int line_number_ = 0;
};

}  // namespace covis
