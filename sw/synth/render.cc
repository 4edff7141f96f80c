#include "sw/synth/render.h"

#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace covis::synth {
namespace {

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int quad = -1;
  double a = 0, b = 0;  // texel coordinates
};

Hit Cast(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  Hit best;
  for (size_t q = 0; q < scene.quads.size(); ++q) {
    const Quad& quad = scene.quads[q];
    const double dn = d(quad.axis);
    if (std::abs(dn) < 1e-12) continue;
    const double t = (quad.offset - o(quad.axis)) / dn;
    if (t <= 1e-6 || t >= best.t) continue;
    const int i0 = quad.axis == 0 ? 1 : 0, i1 = quad.axis == 2 ? 1 : 2;
    const double p0 = o(i0) + t * d(i0), p1 = o(i1) + t * d(i1);
    if (p0 < quad.lo.x() || p0 > quad.hi.x() || p1 < quad.lo.y() || p1 > quad.hi.y()) continue;
    best.t = t;
    best.quad = static_cast<int>(q);
    best.a = (p0 - quad.lo.x()) * scene.texels_per_metre;
    best.b = (p1 - quad.lo.y()) * scene.texels_per_metre;
  }
  return best;
}

float Bilinear(const cv::Mat& tex, double x, double y) {
  const int x0 = std::clamp(static_cast<int>(x), 0, tex.cols - 2), y0 = std::clamp(static_cast<int>(y), 0, tex.rows - 2);
  const double fx = std::clamp(x - x0, 0.0, 1.0), fy = std::clamp(y - y0, 0.0, 1.0);
  const uchar* r0 = tex.ptr<uchar>(y0);
  const uchar* r1 = tex.ptr<uchar>(y0 + 1);
  return static_cast<float>((r0[x0] * (1 - fx) + r0[x0 + 1] * fx) * (1 - fy) + (r1[x0] * (1 - fx) + r1[x0 + 1] * fx) * fy);
}

}  // namespace

View Render(const Scene& scene, const Intrinsics& in, const Eigen::Isometry3d& camera_to_world) {
  View v;
  v.color.create(in.height, in.width, CV_8UC3);
  v.depth.create(in.height, in.width, CV_32F);
  const Eigen::Matrix3d R = camera_to_world.linear();
  const Eigen::Vector3d o = camera_to_world.translation();
  const double offsets[2] = {-0.25, 0.25};
  cv::parallel_for_(cv::Range(0, in.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      cv::Vec3b* crow = v.color.ptr<cv::Vec3b>(y);
      float* drow = v.depth.ptr<float>(y);
      for (int x = 0; x < in.width; ++x) {
        cv::Vec3f sum(0, 0, 0);
        for (double sy : offsets) {
          for (double sx : offsets) {
            // Camera ray with z = 1, so the hit parameter t is the z-depth.
            const Eigen::Vector3d dc((x + sx - in.cx) / in.fx, (y + sy - in.cy) / in.fy, 1.0);
            const Hit h = Cast(scene, o, R * dc);
            if (h.quad < 0) continue;
            const Quad& q = scene.quads[h.quad];
            const float g = Bilinear(q.texture, h.a, h.b);
            sum += cv::Vec3f(g * q.tint[0], g * q.tint[1], g * q.tint[2]);
          }
        }
        crow[x] = cv::Vec3b(cv::saturate_cast<uchar>(sum[0] / 4), cv::saturate_cast<uchar>(sum[1] / 4), cv::saturate_cast<uchar>(sum[2] / 4));
        const Hit centre = Cast(scene, o, R * Eigen::Vector3d((x - in.cx) / in.fx, (y - in.cy) / in.fy, 1.0));
        drow[x] = centre.quad < 0 ? 0.f : static_cast<float>(centre.t);
      }
    }
  });
  cv::cvtColor(v.color, v.gray, cv::COLOR_BGR2GRAY);
  return v;
}

}  // namespace covis::synth
