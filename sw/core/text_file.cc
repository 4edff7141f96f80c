#include "sw/core/text_file.h"

#include "sw/core/error.h"

namespace covis {

TextFileReader::TextFileReader(const std::filesystem::path& path, const std::string& what, TextLimits limits)
    : path_(path), what_(what), limits_(limits) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(what + " " + path.string() + " is a directory");
  in_.open(path, std::ios::binary);
  if (!in_) throw InputError("cannot open " + what + " " + path.string());
}

bool TextFileReader::ReadLine(std::string& line) {
  line.clear();
  std::streambuf* buffer = in_.rdbuf();
  bool any = false;
  for (;;) {
    const int c = buffer->sbumpc();
    if (c == std::char_traits<char>::eof()) break;
    any = true;
    if (++bytes_ > limits_.max_bytes) {
      throw InputError(what_ + " " + path_.string() + " is larger than " + std::to_string(limits_.max_bytes >> 20) +
                       " MiB; is it the right file?");
    }
    if (c == '\n') break;
    if (line.size() >= limits_.max_line) {
      throw InputError(path_.string() + ":" + std::to_string(line_number_ + 1) + ": line longer than " +
                       std::to_string(limits_.max_line) + " bytes; is this " + what_ + " text?");
    }
    line.push_back(static_cast<char>(c));
  }
  if (!any) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ++line_number_;
  return true;
}

bool TextFileReader::ReadBytes(char* out, std::size_t n) {
  const std::streamsize got = in_.rdbuf()->sgetn(out, static_cast<std::streamsize>(n));
  bytes_ += static_cast<std::size_t>(got);
  return static_cast<std::size_t>(got) == n;
}

}  // namespace covis
