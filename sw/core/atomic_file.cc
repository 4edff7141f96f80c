#include "sw/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "sw/core/error.h"

namespace covis {
namespace fs = std::filesystem;
namespace {

std::atomic<unsigned> temporary_count{0};

// ".<stem>.tmp-<pid>-<n><extensions>": hidden, so that a folder listing shows the outputs, and with every
// extension of the name ("x.yml.gz" keeps ".yml.gz"). Leading dots belong to the stem.
fs::path TemporaryFor(const fs::path& target) {
  const std::string name = target.filename().string();
  std::size_t dot = name.find_first_not_of('.');
  dot = dot == std::string::npos ? std::string::npos : name.find('.', dot);
  const std::string stem = name.substr(0, dot), extensions = dot == std::string::npos ? "" : name.substr(dot);
  for (;;) {
    const fs::path candidate = target.parent_path() / ("." + stem + ".tmp-" + std::to_string(::getpid()) + "-" +
                                                       std::to_string(++temporary_count) + extensions);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(candidate, ec))) return candidate;
  }
}

// errno names the reason only for the failures of writing itself; anything else may be stale.
std::string WriteFailure(int error) {
  if (error == ENOSPC || error == EDQUOT || error == EFBIG || error == EIO) return std::string(": ") + std::strerror(error);
  return " (a write failed: is the disk full?)";
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)), temporary_(TemporaryFor(target_)) {}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(temporary_, ec);
}

void AtomicFile::Commit() {
  if (committed_) throw std::logic_error("AtomicFile::Commit: " + target_.string() + " committed twice");
  const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError("cannot write " + target_.string() + ": " + std::strerror(errno));
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file system without fsync
  const int sync_error = errno;
  ::close(fd);
  if (!synced) throw InputError("cannot write " + target_.string() + ": " + std::strerror(sync_error));
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw InputError("cannot write " + target_.string() + ": " + std::strerror(errno));
  }
  committed_ = true;
}

void WriteFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write " + path.string() + ": " + std::strerror(errno));
    errno = 0;
    write(out);
    out.flush();
    if (!out) throw InputError("cannot write " + path.string() + WriteFailure(errno));
    out.close();
    if (!out) throw InputError("cannot write " + path.string() + WriteFailure(errno));
  }
  file.Commit();
}

void WriteTextFileAtomically(const fs::path& path, const std::string& text) {
  WriteFileAtomically(path, [&](std::ostream& out) { out << text; });
}

void SyncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace covis
