#include "sw/synth/scene.h"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

namespace covis::synth {
namespace {

// Sum of octaves of bicubically upsampled uniform noise: texture at all scales.
cv::Mat ValueNoise(int w, int h, std::mt19937_64& rng) {
  cv::Mat acc = cv::Mat::zeros(h, w, CV_32F);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  float amplitude = 1.f, total = 0.f;
  for (int cell = 64; cell >= 2; cell /= 2) {
    cv::Mat coarse(std::max(2, h / cell + 2), std::max(2, w / cell + 2), CV_32F);
    for (int r = 0; r < coarse.rows; ++r)
      for (int c = 0; c < coarse.cols; ++c) coarse.at<float>(r, c) = u(rng);
    cv::Mat fine;
    cv::resize(coarse, fine, cv::Size(coarse.cols * cell, coarse.rows * cell), 0, 0, cv::INTER_CUBIC);
    acc += amplitude * fine(cv::Rect(0, 0, w, h));
    total += amplitude;
    amplitude *= 0.7f;
  }
  acc /= total;
  cv::Mat out;
  cv::normalize(acc, acc, 0, 255, cv::NORM_MINMAX);
  acc.convertTo(out, CV_8U);
  return out;
}

cv::Mat MakeTexture(int w, int h, int kind, std::mt19937_64& rng) {
  cv::Mat tex = ValueNoise(w, h, rng);
  std::uniform_int_distribution<int> coord_x(0, w - 1), coord_y(0, h - 1), radius(4, 30), grey(0, 255);
  if (kind == 1) {
    // Checkerboard of 0.25 m squares blended with the noise.
    const int s = 40;
    for (int r = 0; r < h; ++r) {
      uchar* row = tex.ptr<uchar>(r);
      for (int c = 0; c < w; ++c) row[c] = static_cast<uchar>(((r / s + c / s) % 2 ? 190 : 50) * 0.6 + row[c] * 0.4);
    }
  } else if (kind == 2) {
    const int blobs = w * h / 900;
    for (int i = 0; i < blobs; ++i) cv::circle(tex, {coord_x(rng), coord_y(rng)}, radius(rng), cv::Scalar(grey(rng)), cv::FILLED, cv::LINE_AA);
  }
  cv::GaussianBlur(tex, tex, cv::Size(3, 3), 0.7);
  return tex;
}

}  // namespace

Scene MakeRoomScene(uint64_t seed) {
  std::mt19937_64 rng(seed);
  Scene scene;
  std::uniform_real_distribution<float> tint(0.6f, 1.0f);
  int kind = 0;
  auto add = [&](int axis, double offset, Eigen::Vector2d lo, Eigen::Vector2d hi) {
    Quad q;
    q.axis = axis;
    q.offset = offset;
    q.lo = lo;
    q.hi = hi;
    const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) * scene.texels_per_metre)) + 2;
    const int h = static_cast<int>(std::ceil((hi.y() - lo.y()) * scene.texels_per_metre)) + 2;
    q.texture = MakeTexture(w, h, kind++ % 3, rng);
    q.tint = cv::Vec3f(tint(rng), tint(rng), tint(rng));
    scene.quads.push_back(std::move(q));
  };
  // Room: left/right walls (x), floor/ceiling (y), back/front walls (z).
  add(0, -4.0, {-1.5, -6}, {1.5, 6});
  add(0, 4.0, {-1.5, -6}, {1.5, 6});
  add(1, 1.5, {-4, -6}, {4, 6});
  add(1, -1.5, {-4, -6}, {4, 6});
  add(2, 6.0, {-4, -1.5}, {4, 1.5});
  add(2, -6.0, {-4, -1.5}, {4, 1.5});
  // Boxes standing on the floor: (min, max) corners.
  const Eigen::Vector3d boxes[][2] = {{{-2.8, 0.3, 3.0}, {-1.6, 1.5, 4.2}},
                                      {{1.2, -0.2, 4.0}, {2.6, 1.5, 5.0}},
                                      {{-0.5, 0.8, 1.5}, {0.4, 1.5, 2.2}}};
  for (const auto& b : boxes) {
    const Eigen::Vector3d lo = b[0], hi = b[1];
    add(0, lo.x(), {lo.y(), lo.z()}, {hi.y(), hi.z()});
    add(0, hi.x(), {lo.y(), lo.z()}, {hi.y(), hi.z()});
    add(1, lo.y(), {lo.x(), lo.z()}, {hi.x(), hi.z()});
    add(2, lo.z(), {lo.x(), lo.y()}, {hi.x(), hi.y()});
    add(2, hi.z(), {lo.x(), lo.y()}, {hi.x(), hi.y()});
  }
  return scene;
}

}  // namespace covis::synth
