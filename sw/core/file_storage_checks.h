#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace covis {

// Checks an OpenCV FileStorage matrix node ("!!opencv-matrix": rows, cols, dt, data) before cv::read allocates it.
// OpenCV allocates rows x cols x channels first and compares with the data afterwards, so a file of a few bytes can
// ask for gigabytes; here the declared size must equal the number of values the node holds (OpenCV's own
// requirement), which bounds the allocation by the file. Throws InputError naming `what` otherwise. An absent node
// passes (the caller decides whether it is needed).
void CheckMatrixNode(const cv::FileNode& node, const std::string& what);

// Throws InputError naming `what` when a FileStorage text file (any but .gz) holds a NUL byte or a line that starts
// with the YAML document marker "---" and goes on with text: no YAML, XML or JSON file covis reads has either, and
// OpenCV 4.6's YAML parser never returns on some files with them.
void CheckFileStorageText(const std::filesystem::path& path, const std::string& what);

}  // namespace covis
