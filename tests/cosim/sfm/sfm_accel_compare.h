#pragma once
// Runs the SfM pipeline twice on the same frames -- front end in the PL twin (--accel sim) and in software
// (--accel off) -- and checks what the accelerated path guarantees: the kernels are bit-exact, so every pose,
// the map and the written outputs are identical, and the accelerated table gives detection and matching in fabric
// time from the twin.

#include <filesystem>
#include <string>

#include "sw/sfm/run.h"

namespace covis::sfm::test {

struct TwoPaths {
  RunReport accelerated;  // --accel sim, with its built-in software path (pose-by-pose comparison, software column)
  RunReport software;     // --accel off on its own
  std::filesystem::path accelerated_out, software_out;
};

// `out` is created (and emptied) for the two output folders.
TwoPaths RunBothPaths(const std::string& data, int max_frames, const std::filesystem::path& out);

// gtest expectations: identical poses, statuses, map, gate statistics, accuracy and output files.
void ExpectIdenticalPaths(const TwoPaths& runs);

// gtest expectations: the accelerated table's detection and matching rows are fabric time from the twin at
// `clock_hz`, every other stage host CPU time, and the software table is host CPU time throughout.
void ExpectFabricTable(const RunReport& accelerated, double clock_hz = 150e6);

}  // namespace covis::sfm::test
