#pragma once
// Writing FAST results for people and scripts: the corner CSV and an overlay image. Used by `covis fast`.

#include <filesystem>
#include <ostream>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/fast/fast9.h"

namespace covis {

// Throws InputError if `path` cannot be used as an output file: it is a directory, its folder does not exist,
// or it exists and `overwrite` is false (the message names the file and mentions --force).
void CheckOutputPath(const std::filesystem::path& path, bool overwrite);

// CSV with the header "x,y,score" and one corner per line, in the given order.
void WriteCornersCsv(const std::vector<FastCorner>& corners, std::ostream& out);
// Same, to a file (throws InputError when it cannot be written).
void WriteCornersCsv(const std::vector<FastCorner>& corners, const std::filesystem::path& path);

// The grey image as BGR with a circle of radius 3 around each corner; the colour runs from blue (score 1) to red
// (score >= 100) so that strong corners stand out.
cv::Mat DrawCornerOverlay(const cv::Mat& gray, const std::vector<FastCorner>& corners);

// Writes an image with OpenCV, choosing the format from the extension; throws InputError for an extension OpenCV
// cannot write or a failed write.
void WriteImage(const cv::Mat& image, const std::filesystem::path& path);

}  // namespace covis
