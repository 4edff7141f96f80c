#pragma once
// `covis cosim match`: golden == HLS C-sim == RTL twin on the real descriptors of a data folder, as a table with
// the twin's cycle counts. The searches: cv::ORB of graf1 against graf2..6 and of 19 consecutive pairs of 20 evenly
// spaced KITTI frames (Hamming); SHOT352 of the PCL tutorial (clorox scene against the milk model, quantised at the
// default scale, squared L2, k = 1).

#include <cstdint>
#include <filesystem>
#include <optional>

namespace covis::cosim {

struct MatchCosimOptions {
  std::filesystem::path data;            // the data folder (oxford-graf, kitti07-mini, pcl)
  int k = 2;                             // neighbours for ORB, 1..4
  int features = 1000;                   // ORB features per image
  std::optional<uint64_t> backpressure;  // stream with seeded TVALID gaps (25 %) and TREADY back-pressure (30 %)
  bool shot = true;                      // the SHOT352 search (its twin run takes minutes)

  void Check() const;  // InputError naming the field
};

// Runs every search whose data is there and prints one row per search on stdout; returns the number of searches
// that differ. InputError when the folder holds none of the data.
int RunMatchCosim(const MatchCosimOptions& options);

}  // namespace covis::cosim
