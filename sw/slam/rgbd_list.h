#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace covis::slam {

// One RGB-D frame of a TUM-layout folder: a colour image and the depth image taken with it.
struct RgbdEntry {
  double stamp = 0;        // colour stamp, seconds
  double depth_stamp = 0;  // depth stamp, seconds
  std::filesystem::path color, depth;
  std::string origin;      // "associations.txt:12" or "rgb.txt:12 + depth.txt:14", for messages
};

struct RgbdListOptions {
  // rgb.txt / depth.txt pairs further apart than this are not one frame (the TUM tools' associate.py default).
  double max_time_difference = 0.02;
  int first_frame = 0;  // skip this many frames of the list
  int max_frames = 0;   // 0 = all
  // A step between consecutive frames longer than this many times the median step is reported as a gap.
  double gap_factor = 3.0;
  void Check() const;
};

struct RgbdList {
  std::filesystem::path root;
  std::string source;  // "associations.txt" or "rgb.txt + depth.txt"
  std::vector<RgbdEntry> entries;
  std::filesystem::path ground_truth;  // groundtruth.txt beside the lists, empty if none
  int unmatched_color = 0;             // colour images without a depth image within max_time_difference
  int unmatched_depth = 0;
  std::vector<std::string> gaps;       // "frames 120 -> 121: 0.367 s (median step 0.033 s)"
};

// Reads the frame list of a TUM-style RGB-D folder: associations.txt ("t_rgb rgb_file t_depth depth_file" per line,
// as the TUM tools write it; a list whose first file is the depth image is accepted too), otherwise rgb.txt and
// depth.txt associated by stamp (greedy, closest first, each stamp once: eval::Associate). Paths are relative to
// the folder. Checks, before any image is read, that every listed file exists (InputError naming file and line),
// that stamps increase, and that the list is not empty. Time gaps and unmatched images are reported, not fatal.
RgbdList ReadRgbdList(const std::filesystem::path& root, const RgbdListOptions& options = {});

}  // namespace covis::slam
