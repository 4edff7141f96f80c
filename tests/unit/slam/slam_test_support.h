#pragma once
// Small RGB-D folders for the slam tests, written under the system's temporary folder.

#include <unistd.h>

#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>

namespace covis::slam::test {

inline std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("covis_slam_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  FILE* f = std::fopen(path.string().c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
}

inline void WriteImage(const std::filesystem::path& path, const cv::Mat& image) {
  std::filesystem::create_directories(path.parent_path());
  cv::imwrite(path.string(), image);
}

}  // namespace covis::slam::test
