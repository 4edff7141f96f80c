#pragma once
// What every pipeline that writes a report folder does first.
#include <filesystem>
#include <string>

#include "sw/core/error.h"

namespace covis {

// Makes `out` (and its parents) a folder to write into. A folder that already holds files is refused unless
// `force` is set (the user's files are not overwritten without asking); a file in its place is refused always.
inline void PrepareOutputFolder(const std::filesystem::path& out, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw InputError("--out " + out.string() + " exists and is not a folder");
    if (!fs::is_empty(out) && !force) {
      throw InputError("--out " + out.string() + " is not empty; pass --force to overwrite its files");
    }
  }
  fs::create_directories(out);
}

}  // namespace covis
