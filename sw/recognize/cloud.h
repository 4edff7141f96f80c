#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace covis {

// A point cloud as the recognition pipeline sees it: finite points only (a file's NaN / Inf points are dropped on
// load), with optional per-point colour. Kept free of PCL types so that users of the pipeline do not pay for PCL's
// headers; the pipeline converts to PCL's clouds internally.
struct Cloud {
  std::vector<Eigen::Vector3f> points;
  // Empty, or one RGB triple per point.
  std::vector<std::array<std::uint8_t, 3>> colors;

  // What the file held before the non-finite points were dropped: its width x height (height > 1 for an organised
  // cloud, e.g. a 640 x 480 depth frame) and total point count.
  int source_width = 0;
  int source_height = 0;
  std::size_t source_points = 0;
  // For an organised source (source_height > 1): the pixel (row * source_width + column) each point came from, so
  // neighbourhoods can be searched in the image grid; empty otherwise.
  std::vector<std::int32_t> pixels;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_colors() const { return !colors.empty(); }
};

// Loads a .pcd (ascii / binary / binary_compressed) or .ply file (chosen by extension, case-insensitive) with x, y, z
// fields and optional rgb / rgba (PCD) or red, green, blue (PLY) colour, keeping the finite points.
// Throws InputError naming the file when it is missing, unreadable or corrupt, has no x/y/z fields, has no points,
// or has no finite point.
Cloud LoadCloud(const std::filesystem::path& path);

// Builds a Cloud from points in memory, dropping non-finite ones; throws InputError (naming `what`) when none is left.
Cloud MakeCloud(const std::vector<Eigen::Vector3f>& points, const std::string& what);

// `cloud` without the points closer than `radius` to any point of `region` (e.g. a scene with an object cut out).
// Keeps colours; throws InputError if nothing is left.
Cloud RemovePointsNear(const Cloud& cloud, const Cloud& region, double radius);

// Writes points with colours as a binary little-endian PLY (x y z float, red green blue uchar). `colors` must be empty
// (then every point is written grey) or the same size as `points`. Throws InputError if the file cannot be written.
void SaveColoredPly(const std::filesystem::path& path, const std::vector<Eigen::Vector3f>& points,
                    const std::vector<std::array<std::uint8_t, 3>>& colors);

}  // namespace covis
