#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace covis::synth {

// An axis-aligned textured rectangle: the plane `axis` = `offset`, spanning [lo, hi] on the two other axes
// (in increasing axis order: for axis 0 the extents are (y, z), for 1 (x, z), for 2 (x, y)).
struct Quad {
  int axis = 0;
  double offset = 0;
  Eigen::Vector2d lo, hi;
  cv::Mat texture;           // CV_8UC1, `texels_per_metre` texels per metre along both extents
  cv::Vec3f tint{1, 1, 1};   // BGR multiplier for the colour image
};

struct Scene {
  std::vector<Quad> quads;
  double texels_per_metre = 160;
};

// A room 8 m wide, 3 m high, 12 m deep (x in [-4, 4], y in [-1.5, 1.5] pointing down, z in [-6, 6]) with three
// boxes; every face carries a texture drawn from the seed: multi-octave value noise, checkerboards or random
// blobs, so FAST/ORB finds corners at every scale. Same seed, same scene, bit for bit.
Scene MakeRoomScene(uint64_t seed);

}  // namespace covis::synth
