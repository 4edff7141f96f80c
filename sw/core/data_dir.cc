#include "sw/core/data_dir.h"

#include <cstdlib>

namespace covis {

std::filesystem::path DataDir() {
  if (const char* env = std::getenv("COVIS_DATA_DIR"); env != nullptr && env[0] != '\0') {
    return std::filesystem::path(env);
  }
  return std::filesystem::path(COVIS_DEFAULT_DATA_DIR);
}

std::optional<std::filesystem::path> FindDataFile(const std::string& relative) {
  std::filesystem::path path = DataDir() / relative;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return path;
  return std::nullopt;
}

}  // namespace covis
