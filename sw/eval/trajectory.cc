#include "sw/eval/trajectory.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/text_file.h"

namespace covis::eval {
namespace {

struct DataLine {
  int number;
  std::vector<double> values;
};

// Numbers per non-comment line; strtod-strict so "1.0abc" is refused rather than read as 1.0.
std::vector<DataLine> ReadNumberLines(const std::filesystem::path& path) {
  TextFileReader in(path, "trajectory file");
  std::vector<DataLine> lines;
  std::string line;
  while (in.ReadLine(line)) {
    const int number = in.line_number();
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    const size_t first = line.find_first_not_of(" \r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream words(line);
    std::string word;
    DataLine data{number, {}};
    while (words >> word) {
      if (word == "\r") continue;
      char* end = nullptr;
      const double value = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || (*end != '\0' && *end != '\r') || !std::isfinite(value)) {
        throw InputError(path.string() + ":" + std::to_string(number) + ": '" + word + "' is not a finite number");
      }
      data.values.push_back(value);
    }
    lines.push_back(std::move(data));
  }
  if (lines.empty()) throw InputError("trajectory file " + path.string() + " has no poses");
  return lines;
}

void SortAndCheck(Trajectory* trajectory, const std::filesystem::path& path) {
  std::stable_sort(trajectory->begin(), trajectory->end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.stamp < b.stamp; });
  for (size_t i = 1; i < trajectory->size(); ++i) {
    if ((*trajectory)[i].stamp == (*trajectory)[i - 1].stamp) {
      std::ostringstream msg;
      msg << std::setprecision(17) << "trajectory file " << path.string() << " has the stamp " << (*trajectory)[i].stamp
          << " twice";
      throw InputError(msg.str());
    }
  }
}

}  // namespace

Trajectory ReadTum(const std::filesystem::path& path) {
  Trajectory trajectory;
  for (const DataLine& line : ReadNumberLines(path)) {
    const std::string where = path.string() + ":" + std::to_string(line.number) + ": ";
    if (line.values.size() != 8) {
      throw InputError(where + "expected 8 numbers (stamp tx ty tz qx qy qz qw), found " +
                       std::to_string(line.values.size()));
    }
    const auto& v = line.values;
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-6) throw InputError(where + "zero quaternion");
    q.normalize();
    StampedPose pose;
    pose.stamp = v[0];
    pose.pose.linear() = q.toRotationMatrix();
    pose.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    trajectory.push_back(pose);
  }
  SortAndCheck(&trajectory, path);
  return trajectory;
}

Trajectory ReadKitti(const std::filesystem::path& path, const std::filesystem::path& times) {
  const std::vector<DataLine> lines = ReadNumberLines(path);
  std::vector<double> stamps;
  if (!times.empty()) {
    for (const DataLine& line : ReadNumberLines(times)) {
      if (line.values.size() != 1) {
        throw InputError(times.string() + ":" + std::to_string(line.number) + ": expected one time stamp per line");
      }
      stamps.push_back(line.values[0]);
    }
    if (stamps.size() != lines.size()) {
      throw InputError(times.string() + " has " + std::to_string(stamps.size()) + " stamps but " + path.string() +
                       " has " + std::to_string(lines.size()) + " poses");
    }
  }
  Trajectory trajectory;
  for (size_t i = 0; i < lines.size(); ++i) {
    const DataLine& line = lines[i];
    const std::string where = path.string() + ":" + std::to_string(line.number) + ": ";
    if (line.values.size() != 12) {
      throw InputError(where + "expected 12 numbers (3x4 row-major pose), found " + std::to_string(line.values.size()));
    }
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) r(row, col) = line.values[row * 4 + col];
      t(row) = line.values[row * 4 + 3];
    }
    // Rotations printed with ~10 digits are orthonormal only to that precision; refuse real garbage, then
    // project to the nearest rotation so later inverses are exact.
    if ((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-3 || r.determinant() < 0) {
      throw InputError(where + "the 3x3 part is not a rotation");
    }
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    StampedPose pose;
    pose.stamp = stamps.empty() ? static_cast<double>(i) : stamps[i];
    pose.pose.linear() = svd.matrixU() * svd.matrixV().transpose();
    pose.pose.translation() = t;
    trajectory.push_back(pose);
  }
  SortAndCheck(&trajectory, path);
  return trajectory;
}

TrajectoryFile ReadTrajectoryFile(const std::filesystem::path& path, const std::filesystem::path& times) {
  const std::vector<DataLine> lines = ReadNumberLines(path);
  const size_t n = lines.front().values.size();
  TrajectoryFile file;
  file.path = path;
  if (n == 12) {
    std::filesystem::path stamps = times;
    if (stamps.empty() && std::filesystem::exists(path.parent_path() / "times.txt")) {
      stamps = path.parent_path() / "times.txt";
    }
    file.poses = ReadKitti(path, stamps);
    file.frame_indexed = stamps.empty();
    return file;
  }
  if (n == 8) {
    file.poses = ReadTum(path);
    return file;
  }
  throw InputError(path.string() + ":" + std::to_string(lines.front().number) +
                   ": neither TUM (8 numbers) nor KITTI (12 numbers) format, found " + std::to_string(n));
}

Trajectory ReadTrajectory(const std::filesystem::path& path, const std::filesystem::path& times) {
  return ReadTrajectoryFile(path, times).poses;
}

void CheckAssociable(const TrajectoryFile& estimate, const TrajectoryFile& reference) {
  if (estimate.frame_indexed != reference.frame_indexed) {
    const TrajectoryFile& unstamped = estimate.frame_indexed ? estimate : reference;
    throw InputError(unstamped.path.string() +
                     " is KITTI without time stamps (no times file given, no times.txt beside it) but " +
                     (estimate.frame_indexed ? reference : estimate).path.string() +
                     " has stamps in seconds; give its times file (--est-times / --ref-times)");
  }
  if (estimate.frame_indexed && estimate.poses.size() != reference.poses.size()) {
    throw InputError("neither " + estimate.path.string() + " nor " + reference.path.string() +
                     " has time stamps and they hold " + std::to_string(estimate.poses.size()) + " and " +
                     std::to_string(reference.poses.size()) +
                     " poses, so frames cannot be paired by index; give their times files (--est-times, --ref-times)");
  }
}

void WriteTum(const std::filesystem::path& path, const Trajectory& trajectory) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "# timestamp tx ty tz qx qy qz qw (camera-to-world)\n";
    for (const StampedPose& p : trajectory) {
      const Eigen::Quaterniond q(p.pose.linear());
      const Eigen::Vector3d t = p.pose.translation();
      out << std::fixed << std::setprecision(6) << p.stamp << std::setprecision(9) << " " << t.x() << " " << t.y()
          << " " << t.z() << " " << q.x() << " " << q.y() << " " << q.z() << " " << q.w() << "\n";
    }
  });
}

void WriteKitti(const std::filesystem::path& path, const Trajectory& trajectory) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << std::scientific << std::setprecision(9);
    for (const StampedPose& p : trajectory) {
      const Eigen::Matrix<double, 3, 4> m = p.pose.matrix().topRows<3>();
      for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 4; ++col) out << (row || col ? " " : "") << m(row, col);
      }
      out << "\n";
    }
  });
}

double PathLength(const Trajectory& trajectory) {
  double length = 0.0;
  for (size_t i = 1; i < trajectory.size(); ++i) {
    length += (trajectory[i].pose.translation() - trajectory[i - 1].pose.translation()).norm();
  }
  return length;
}

}  // namespace covis::eval
