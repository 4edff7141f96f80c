#pragma once
// Output files that are either complete or absent: what a full disk, an error or a signal in the middle of writing
// leaves is the old file (or none), never one cut short.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace covis {

// One output file written under a temporary name beside `target` and renamed over it by Commit(). The temporary,
// ".<stem>.tmp-<pid>-<n><extensions>" in the target's folder, keeps the target's extensions for the writers that
// choose the format by name (cv::imwrite, cv::FileStorage). Destroying an AtomicFile that was not committed (an
// exception on the way) removes the temporary; the target is then as it was.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& target() const { return target_; }
  // Where the writer writes.
  const std::filesystem::path& temporary() const { return temporary_; }
  // Flushes the temporary to the disk and renames it over the target. Throws InputError naming the target when the
  // writer left no temporary or it cannot be synced or renamed.
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// Writes `path` from `write`, which fills the (binary) stream. A stream that `write` leaves failed, or that fails
// on flushing or closing (a full disk, a file size limit), is an InputError naming `path`; `path` is then as it
// was and the temporary removed, as after an exception from `write`.
void WriteFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// `text` as the whole content of `path`, as WriteFileAtomically.
void WriteTextFileAtomically(const std::filesystem::path& path, const std::string& text);

// Flushes a folder's entries (the names renamed into it) to the disk; errors are ignored, the data is synced
// file by file.
void SyncFolder(const std::filesystem::path& folder);

}  // namespace covis
