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

// Throws InputError naming `what` when a FileStorage text file (any but .gz) holds a NUL byte, a control character
// or a byte past ASCII, a line that starts with "--" and is not the YAML document marker, or (XML) an attribute
// whose value is not quoted: no YAML, XML or JSON file covis reads has these, and OpenCV 4.6's parsers never
// return on some of them (YAML) or crash (XML, an '=' with nothing after it).
void CheckFileStorageText(const std::filesystem::path& path, const std::string& what);

}  // namespace covis
