#include "sw/core/file_storage_checks.h"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "sw/core/error.h"

namespace covis {
namespace {

// Channels of an OpenCV "dt" spelling ("d", "3f", "2u"): the leading count, 1 without one; 0 when malformed.
int64_t DtChannels(const std::string& dt) {
  size_t digits = 0;
  while (digits < dt.size() && std::isdigit(static_cast<unsigned char>(dt[digits]))) ++digits;
  if (digits == 0) return 1;
  if (digits > 3) return 0;
  return std::stoll(dt.substr(0, digits));
}

int64_t Count(const cv::FileNode& node, const std::string& what, const char* key) {
  const cv::FileNode n = node[key];
  if (!n.isInt()) throw InputError(what + ": '" + key + "' must be a whole number");
  const int64_t v = static_cast<int>(n);
  if (v < 0) throw InputError(what + ": '" + key + "' must not be negative, got " + std::to_string(v));
  return v;
}

}  // namespace

void CheckMatrixNode(const cv::FileNode& node, const std::string& what) {
  if (node.empty() || node.isNone()) return;
  if (!node.isMap()) throw InputError(what + " is not a matrix (rows, cols, dt, data)");
  const int64_t rows = Count(node, what, "rows"), cols = Count(node, what, "cols");
  const cv::FileNode dt = node["dt"], data = node["data"];
  if (!dt.isString()) throw InputError(what + ": 'dt' (element type) missing");
  const int64_t channels = DtChannels(static_cast<std::string>(dt));
  if (!data.isSeq() && rows * cols > 0) throw InputError(what + ": 'data' must be a list of numbers");
  const int64_t values = data.isSeq() ? static_cast<int64_t>(data.size()) : 0;
  if (channels < 1 || rows * cols * channels != values) {
    throw InputError(what + " declares " + std::to_string(rows) + " x " + std::to_string(cols) + " elements of " +
                     std::to_string(channels) + " channel(s) but holds " + std::to_string(values) + " values");
  }
}

void CheckFileStorageText(const std::filesystem::path& path, const std::string& what) {
  if (path.extension() == ".gz") return;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::uintmax_t offset = 0;
  // XML state: the text is XML when it starts with '<' (OpenCV's test, after white space); inside a tag, after an
  // attribute's '=', inside a quoted value.
  bool xml = false, decided = false, in_tag = false, awaiting_value = false;
  char quote = 0;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!decided) {
      const size_t first = line.find_first_not_of(" \t\r");
      if (first != std::string::npos) {
        decided = true;
        xml = line[first] == '<';
      }
    }
    if (const size_t nul = line.find('\0'); nul != std::string::npos) {
      throw InputError(what + " holds a NUL byte at offset " + std::to_string(offset + nul) +
                       "; it is not YAML, XML or JSON text");
    }
    // OpenCV's YAML parser never returns on some lines holding control characters or bytes past ASCII (found by
    // fuzzing); the files it writes, and those written by hand, are ASCII text.
    for (size_t i = 0; i < line.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if ((c < 0x20 && c != '\t' && c != '\r') || c >= 0x7F) {
        char byte[8];
        std::snprintf(byte, sizeof(byte), "0x%02x", c);
        throw InputError(what + ":" + std::to_string(number) + ": byte " + byte + " at offset " +
                         std::to_string(offset + i) + "; YAML, XML and JSON files are read as ASCII text");
      }
    }
    // Nor on a line that starts with "--" and is not the bare document marker.
    if (line.rfind("--", 0) == 0 &&
        (line.rfind("---", 0) != 0 || line.find_first_not_of(" \t\r", 3) != std::string::npos)) {
      throw InputError(what + ":" + std::to_string(number) + ": a line starting with '--' that is not the document marker '---'");
    }
    // OpenCV's XML parser dereferences a null pointer when an attribute's '=' is followed by nothing but white
    // space up to the end of the file (found by fuzzing). XML requires a quoted value after it: checked inside
    // tags, where attributes are, across lines.
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (awaiting_value) {
        if (c == ' ' || c == '\t' || c == '\r') continue;
        if (c != '"' && c != '\'') {
          throw InputError(what + ":" + std::to_string(number) + ": an XML attribute whose value is not quoted");
        }
        awaiting_value = false;
        quote = c;
      } else if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (in_tag) {
        if (c == '>') in_tag = false;
        if (c == '=') awaiting_value = true;
      } else if (c == '<' && xml) {
        in_tag = true;
      }
    }
    offset += line.size() + 1;
  }
  if (awaiting_value) throw InputError(what + ": an XML attribute without a value at the end of the file");
}

}  // namespace covis
