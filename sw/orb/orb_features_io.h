#pragma once

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace covis {

// Writes keypoints and descriptors with cv::FileStorage under the names "keypoints" and "descriptors" (the format
// follows the extension: .yml, .yml.gz, .xml, .xml.gz, .json), so OpenCV's own cv::read restores them. Refuses to
// replace an existing file unless `overwrite`. Throws InputError naming the file on any failure.
void WriteOrbFeatures(const std::filesystem::path& path, const std::vector<cv::KeyPoint>& keypoints,
                      const cv::Mat& descriptors, bool overwrite);

// Reads them back (InputError naming the file if it is missing or lacks either node).
void ReadOrbFeatures(const std::filesystem::path& path, std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors);

}  // namespace covis
