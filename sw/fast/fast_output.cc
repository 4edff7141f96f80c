#include "sw/fast/fast_output.h"

#include <algorithm>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis {

void CheckOutputPath(const std::filesystem::path& path, bool overwrite) {
  std::error_code ec;
  if (path.empty()) throw InputError("empty output file name");
  if (std::filesystem::is_directory(path, ec)) throw InputError("output path is a directory: " + path.string());
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    throw InputError("output folder does not exist: " + parent.string());
  }
  if (std::filesystem::exists(path, ec) && !overwrite) {
    throw InputError("output file exists, not overwriting it (pass --force to replace it): " + path.string());
  }
}

void WriteCornersCsv(const std::vector<FastCorner>& corners, std::ostream& out) {
  out << "x,y,score\n";
  for (const FastCorner& c : corners) out << c.x << ',' << c.y << ',' << static_cast<int>(c.score) << '\n';
}

void WriteCornersCsv(const std::vector<FastCorner>& corners, const std::filesystem::path& path) {
  WriteFileAtomically(path, [&](std::ostream& out) { WriteCornersCsv(corners, out); });
}

cv::Mat DrawCornerOverlay(const cv::Mat& gray, const std::vector<FastCorner>& corners) {
  CheckGray8(gray, "overlay background");
  cv::Mat bgr;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  for (const FastCorner& c : corners) {
    const double a = std::min(1.0, std::max(0.0, (c.score - 1) / 99.0));
    const cv::Scalar colour(255 * (1 - a), 64, 255 * a);
    cv::circle(bgr, cv::Point(c.x, c.y), 3, colour, 1, cv::LINE_8);
  }
  return bgr;
}

void WriteImage(const cv::Mat& image, const std::filesystem::path& path) { WriteImageFile(path, image); }

}  // namespace covis
