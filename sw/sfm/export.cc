#include "sw/sfm/export.h"

#include <iomanip>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis::sfm {

eval::Trajectory TrackedTrajectory(const VisualOdometry& vo) {
  eval::Trajectory t;
  for (const FrameResult& f : vo.frames()) {
    if (f.status != FrameStatus::kTracked) continue;
    eval::StampedPose p;
    p.stamp = f.stamp;
    const Pose wc = f.pose.Inverse();
    p.pose.linear() = wc.R;
    p.pose.translation() = wc.t;
    t.push_back(p);
  }
  return t;
}

void WritePly(const std::filesystem::path& path, const Map& map) {
  std::vector<const MapPoint*> points;
  for (const MapPoint& p : map.points) {
    if (!p.bad && p.observations.size() >= 2) points.push_back(&p);
  }
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\ncomment covis sfm map: points and keyframe centres (red)\nelement vertex "
        << points.size() + map.keyframes.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    out << std::setprecision(7);
    for (const MapPoint* p : points) out << p->X.x() << " " << p->X.y() << " " << p->X.z() << " 200 200 200\n";
    for (const Keyframe& k : map.keyframes) {
      const Eigen::Vector3d c = k.pose.Center();
      out << c.x() << " " << c.y() << " " << c.z() << " 255 0 0\n";
    }
  });
}

void WriteColmap(const std::filesystem::path& dir, const Map& map, const Camera& camera, const std::vector<FrameResult>& frames) {
  std::filesystem::create_directories(dir);
  WriteFileAtomically(dir / "cameras.txt", [&](std::ostream& out) {
      out << "# CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n1 PINHOLE " << camera.width << " " << camera.height << " "
          << std::setprecision(10) << camera.fx << " " << camera.fy << " " << camera.cx << " " << camera.cy << "\n";
  });
  std::vector<std::string> names(map.keyframes.size());
  for (size_t k = 0; k < map.keyframes.size(); ++k) {
    for (const FrameResult& f : frames) {
      if (f.index == map.keyframes[k].frame) names[k] = f.name;
    }
  }
  // COLMAP's POINT2D_IDX is the index into the image's point list, which we write as all keypoints.
  WriteFileAtomically(dir / "images.txt", [&](std::ostream& images) {
    images << "# IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n# POINTS2D[] as (X, Y, POINT3D_ID)\n" << std::setprecision(10);
    for (size_t k = 0; k < map.keyframes.size(); ++k) {
      const Keyframe& kf = map.keyframes[k];
      const Eigen::Quaterniond q(kf.pose.R);
      images << k + 1 << " " << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << " " << kf.pose.t.x() << " "
             << kf.pose.t.y() << " " << kf.pose.t.z() << " 1 " << names[k] << "\n";
      for (size_t i = 0; i < kf.features.pixels.size(); ++i) {
        const int p = kf.point_of[i];
        images << (i ? " " : "") << kf.features.pixels[i].x << " " << kf.features.pixels[i].y << " "
               << (p >= 0 && !map.points[p].bad ? p + 1 : -1);
      }
      images << "\n";
    }
  });
  WriteFileAtomically(dir / "points3D.txt", [&](std::ostream& pts) {
    pts << "# POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n" << std::setprecision(10);
    for (size_t p = 0; p < map.points.size(); ++p) {
      const MapPoint& mp = map.points[p];
      if (mp.bad || mp.observations.size() < 2) continue;
      pts << p + 1 << " " << mp.X.x() << " " << mp.X.y() << " " << mp.X.z() << " 200 200 200 0";
      for (const Observation& o : mp.observations) pts << " " << o.keyframe + 1 << " " << o.keypoint;
      pts << "\n";
    }
  });
}

void DrawTrajectories(const std::filesystem::path& path, const eval::Trajectory& estimate, const eval::Trajectory* reference,
                      const std::string& alignment) {
  const int size = 700, margin = 40;
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  double minx = 1e30, maxx = -1e30, minz = 1e30, maxz = -1e30;
  auto extend = [&](const eval::Trajectory& t) {
    for (const auto& p : t) {
      minx = std::min(minx, p.pose.translation().x());
      maxx = std::max(maxx, p.pose.translation().x());
      minz = std::min(minz, p.pose.translation().z());
      maxz = std::max(maxz, p.pose.translation().z());
    }
  };
  extend(estimate);
  if (reference) extend(*reference);
  const double span = std::max({maxx - minx, maxz - minz, 1e-9});
  auto to_px = [&](const Eigen::Vector3d& x) {
    return cv::Point(margin + static_cast<int>((x.x() - minx) / span * (size - 2 * margin)),
                     size - margin - static_cast<int>((x.z() - minz) / span * (size - 2 * margin)));
  };
  auto draw = [&](const eval::Trajectory& t, cv::Scalar colour) {
    for (size_t i = 1; i < t.size(); ++i) cv::line(img, to_px(t[i - 1].pose.translation()), to_px(t[i].pose.translation()), colour, 2, cv::LINE_AA);
  };
  if (reference) draw(*reference, {0, 160, 0});
  draw(estimate, {200, 60, 0});
  const std::string caption = reference ? "blue: estimate, green: ground truth (x-z, " + alignment + "-aligned)" : "estimate (x-z)";
  cv::putText(img, caption, {10, 20},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  WriteImageFile(path, img);
}

}  // namespace covis::sfm
