#include "sw/orb/orb_features_io.h"

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/file_storage_checks.h"

namespace covis {

void WriteOrbFeatures(const std::filesystem::path& path, const std::vector<cv::KeyPoint>& keypoints,
                      const cv::Mat& descriptors, bool overwrite) {
  if (!overwrite && std::filesystem::exists(path)) {
    throw InputError("output file " + path.string() + " exists (use --force to overwrite)");
  }
  // A compressed file is written by FileStorage itself (into the temporary, whose name keeps ".gz"); any other is
  // formatted in memory and written through a checked stream, which reports a full disk.
  const bool compressed = path.extension() == ".gz";
  AtomicFile file(path);
  cv::FileStorage fs;
  try {
    fs.open(compressed ? file.temporary().string() : path.filename().string(),
            cv::FileStorage::WRITE | (compressed ? 0 : cv::FileStorage::MEMORY));
  } catch (const cv::Exception& e) {
    throw InputError("cannot write " + path.string() + ": " + e.err);
  }
  if (!fs.isOpened()) throw InputError("cannot write " + path.string() + " (use .yml, .yml.gz, .xml or .json)");
  cv::write(fs, "keypoints", keypoints);
  cv::write(fs, "descriptors", descriptors);
  if (compressed) {
    fs.release();
    file.Commit();
  } else {
    WriteTextFileAtomically(path, fs.releaseAndGetString());
  }
}

void ReadOrbFeatures(const std::filesystem::path& path, std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) {
  if (!std::filesystem::exists(path)) throw InputError("feature file not found: " + path.string());
  CheckFileStorageText(path, "feature file " + path.string());
  cv::FileStorage fs;
  try {
    fs.open(path.string(), cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw InputError("cannot read " + path.string() + ": " + e.err);
  } catch (const std::exception& e) {
    // OpenCV's YAML parser lets std::length_error and the like escape on some corrupt files.
    throw InputError("cannot read " + path.string() + ": " + e.what());
  }
  if (!fs.isOpened()) throw InputError("cannot read " + path.string());
  try {
    const cv::FileNode k = fs["keypoints"], d = fs["descriptors"];
    if (k.empty() || d.empty()) throw InputError(path.string() + " has no 'keypoints' and 'descriptors' nodes");
    CheckMatrixNode(d, path.string() + ": descriptors");
    cv::read(k, *keypoints);
    cv::read(d, *descriptors);
  } catch (const cv::Exception& e) {
    // A node of the wrong shape (a keypoint list cut short, a top level that is no map: operator[] asserts).
    throw InputError(path.string() + " holds malformed 'keypoints' or 'descriptors': " + e.err);
  }
}

}  // namespace covis
