#include "sw/core/file_storage_checks.h"

#include <cctype>
#include <cstdint>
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

void CheckNoNulByte(const std::filesystem::path& path, const std::string& what) {
  if (path.extension() == ".gz") return;
  std::ifstream in(path, std::ios::binary);
  char buffer[1 << 16];
  std::uintmax_t offset = 0;
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    const auto got = static_cast<std::size_t>(in.gcount());
    if (const void* nul = std::memchr(buffer, '\0', got)) {
      throw InputError(what + " holds a NUL byte at offset " +
                       std::to_string(offset + static_cast<std::size_t>(static_cast<const char*>(nul) - buffer)) +
                       "; it is not YAML, XML or JSON text");
    }
    offset += got;
  }
}

}  // namespace covis
