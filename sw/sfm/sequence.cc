#include "sw/sfm/sequence.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sw/core/error.h"
#include "sw/core/text_file.h"
#include "sw/core/image_io.h"

namespace covis::sfm {
namespace fs = std::filesystem;
namespace {

bool IsImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".ppm" || ext == ".bmp" ||
         ext == ".tif" || ext == ".tiff";
}

std::optional<Camera> CalibrationBeside(const fs::path& dir) {
  for (const char* name : {"calib.txt", "calibration.yaml", "calib.yaml", "camera.yaml", "calibration.yml"}) {
    if (fs::exists(dir / name)) return ReadCalibration(dir / name);
  }
  return std::nullopt;
}

// A list of (stamp, image path) read ahead; images are loaded lazily.
class ListSequence : public Sequence {
 public:
  ListSequence(std::string what, fs::path root, std::vector<std::pair<double, fs::path>> items, fs::path gt, fs::path times)
      : what_(std::move(what)), root_(std::move(root)), items_(std::move(items)), gt_(std::move(gt)), times_(std::move(times)) {
    calibration_ = CalibrationBeside(root_);
  }
  std::optional<Frame> Next() override {
    if (next_ >= items_.size()) return std::nullopt;
    Frame f;
    f.index = static_cast<int>(next_);
    f.stamp = items_[next_].first;
    f.name = items_[next_].second.filename().string();
    f.gray = LoadGray8(items_[next_].second);
    ++next_;
    return f;
  }
  std::optional<Camera> Calibration() const override { return calibration_; }
  std::string Describe() const override { return what_ + " " + root_.string() + " (" + std::to_string(items_.size()) + " frames)"; }
  fs::path GroundTruth() const override { return gt_; }
  fs::path Times() const override { return times_; }

 private:
  std::string what_;
  fs::path root_;
  std::vector<std::pair<double, fs::path>> items_;
  fs::path gt_, times_;
  std::optional<Camera> calibration_;
  size_t next_ = 0;
};

class VideoSequence : public Sequence {
 public:
  VideoSequence(const std::string& source, int max_frames, double fps) : source_(source), max_frames_(max_frames), fps_(fps) {
    bool opened = false;
    if (source.rfind("camera:", 0) == 0) {
      int id = 0;
      try {
        id = std::stoi(source.substr(7));
      } catch (const std::exception&) {
        throw InputError("camera source must be camera:N, got " + source);
      }
      opened = capture_.open(id);
    } else {
      opened = capture_.open(source);
    }
    if (!opened || !capture_.isOpened()) throw InputError("cannot open video source " + source);
    const double f = capture_.get(cv::CAP_PROP_FPS);
    if (f > 0 && f < 1000) fps_ = f;
  }
  std::optional<Frame> Next() override {
    if (max_frames_ > 0 && index_ >= max_frames_) return std::nullopt;
    cv::Mat image;
    if (!capture_.read(image) || image.empty()) return std::nullopt;
    Frame f;
    f.index = index_;
    f.stamp = index_ / fps_;
    f.name = "video:" + std::to_string(index_);
    if (image.channels() == 3) {
      cv::cvtColor(image, f.gray, cv::COLOR_BGR2GRAY);
    } else if (image.channels() == 4) {
      cv::cvtColor(image, f.gray, cv::COLOR_BGRA2GRAY);
    } else {
      f.gray = image;
    }
    if (f.gray.depth() != CV_8U) f.gray.convertTo(f.gray, CV_8U);
    ++index_;
    return f;
  }
  std::optional<Camera> Calibration() const override {
    const fs::path p(source_);
    return fs::exists(p) ? CalibrationBeside(p.parent_path()) : std::nullopt;
  }
  std::string Describe() const override { return "video " + source_; }

 private:
  std::string source_;
  cv::VideoCapture capture_;
  int max_frames_;
  double fps_;
  int index_ = 0;
};

std::vector<double> ReadTimes(const fs::path& path, size_t expected) {
  std::vector<double> times;
  TextFileReader in(path, "times file");
  std::string line;
  while (in.ReadLine(line)) {
    std::istringstream words(line);
    double t;
    while (words >> t) times.push_back(t);
    if (!words.eof()) throw InputError(path.string() + ":" + std::to_string(in.line_number()) + ": not a list of numbers");
  }
  if (times.size() < expected) {
    throw InputError(path.string() + " has " + std::to_string(times.size()) + " stamps for " + std::to_string(expected) + " images");
  }
  return times;
}

void Truncate(std::vector<std::pair<double, fs::path>>* items, int max_frames) {
  if (max_frames > 0 && static_cast<int>(items->size()) > max_frames) items->resize(max_frames);
}

}  // namespace

std::unique_ptr<Sequence> OpenSequence(const std::string& source, int max_frames, double fps) {
  if (!(fps > 0)) throw InputError("fps must be positive");
  const fs::path root(source);
  if (source.rfind("camera:", 0) == 0 || (fs::is_regular_file(root) && !IsImage(root))) {
    return std::make_unique<VideoSequence>(source, max_frames, fps);
  }
  if (!fs::is_directory(root)) throw InputError("data source " + source + " is neither a folder, a video file nor camera:N");

  std::vector<std::pair<double, fs::path>> items;
  if (fs::is_directory(root / "image_0")) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(root / "image_0")) {
      if (IsImage(e.path())) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(source + "/image_0 holds no images");
    std::vector<double> times;
    const fs::path times_path = root / "times.txt";
    if (fs::exists(times_path)) times = ReadTimes(times_path, files.size());
    for (size_t i = 0; i < files.size(); ++i) items.emplace_back(times.empty() ? i / fps : times[i], files[i]);
    Truncate(&items, max_frames);
    return std::make_unique<ListSequence>("KITTI sequence", root, std::move(items),
                                          fs::exists(root / "poses.txt") ? root / "poses.txt" : fs::path(),
                                          fs::exists(times_path) ? times_path : fs::path());
  }
  if (fs::exists(root / "rgb.txt")) {
    TextFileReader in(root / "rgb.txt", "image list");
    std::string line;
    while (in.ReadLine(line)) {
      const int number = in.line_number();
      if (line.empty() || line[0] == '#') continue;
      std::istringstream words(line);
      double stamp;
      std::string file;
      if (!(words >> stamp >> file)) throw InputError((root / "rgb.txt").string() + ":" + std::to_string(number) + ": expected 'stamp path'");
      items.emplace_back(stamp, root / file);
    }
    if (items.empty()) throw InputError((root / "rgb.txt").string() + " lists no images");
    Truncate(&items, max_frames);
    return std::make_unique<ListSequence>("TUM list", root, std::move(items),
                                          fs::exists(root / "groundtruth.txt") ? root / "groundtruth.txt" : fs::path(), fs::path());
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(root)) {
    if (e.is_regular_file() && IsImage(e.path())) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError("folder " + source + " has no images, image_0/ or rgb.txt");
  for (size_t i = 0; i < files.size(); ++i) items.emplace_back(i / fps, files[i]);
  Truncate(&items, max_frames);
  return std::make_unique<ListSequence>("image folder", root, std::move(items), fs::path(), fs::path());
}

}  // namespace covis::sfm
