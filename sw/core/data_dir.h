#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace covis {

// The real-data folder: $COVIS_DATA_DIR if set, otherwise the path configured at build time
// (CMake cache variable COVIS_DATA_DIR, default ../shared/data beside the source tree).
std::filesystem::path DataDir();

// DataDir()/relative if it exists, otherwise nullopt (tests turn that into a skip, never a pass).
std::optional<std::filesystem::path> FindDataFile(const std::string& relative);

}  // namespace covis
