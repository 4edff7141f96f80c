#include "sw/core/output_folder.h"

#include <stdio.h>  // renameat2, RENAME_EXCHANGE
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/text_file.h"

namespace covis {
namespace fs = std::filesystem;
namespace {

// The folder itself, whatever the spelling ("o/", "./o", a symbolic link to it).
fs::path Normalised(const fs::path& out) {
  fs::path p = fs::absolute(out).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  std::error_code ec;
  if (fs::is_symlink(p, ec)) {
    const fs::path target = fs::canonical(p, ec);
    if (!ec) p = target;
  }
  return p;
}

// Whether `inner` is `outer` or lies below it.
bool Within(const fs::path& inner, const fs::path& outer) {
  const fs::path relative = inner.lexically_relative(outer);
  return !relative.empty() && *relative.begin() != "..";
}

bool NonEmptyFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && !fs::is_empty(p, ec);
}

// The top-level names a manifest lists, and the manifest itself.
std::set<std::string> ManifestNames(const fs::path& manifest) {
  std::set<std::string> names = {kManifestName};
  TextFileReader reader(manifest, "report folder manifest");
  std::string line;
  reader.ReadLine(line);  // the command
  while (reader.ReadLine(line)) {
    if (!line.empty()) names.insert(fs::path(line).begin()->string());
  }
  return names;
}

// The pid in a staging folder's name "<out>.partial-<pid>" or "<out>.partial-<pid>-<n>", or 0.
pid_t StagingPid(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return 0;
  const std::string rest = name.substr(prefix.size());
  const std::size_t digits = rest.find_first_not_of("0123456789");
  const std::string pid = rest.substr(0, digits);
  if (pid.empty() || pid.size() > 9) return 0;
  if (digits != std::string::npos &&
      (rest[digits] != '-' || rest.size() == digits + 1 || rest.find_first_not_of("0123456789", digits + 1) != std::string::npos)) {
    return 0;
  }
  return static_cast<pid_t>(std::stol(pid));
}

bool ProcessAlive(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

}  // namespace

ReportFolder::ReportFolder(fs::path out, bool force, std::set<std::string> own_names, std::string command)
    : out_(Normalised(out)), shown_(out.string()), force_(force), own_names_(std::move(own_names)), command_(std::move(command)) {
  std::error_code ec;
  if (fs::exists(out_, ec) && !fs::is_directory(out_, ec)) {
    throw InputError("--out " + shown_ + " exists and is not a folder");
  }
  if (fs::exists(out_, ec) && Within(fs::current_path(), out_)) {
    throw InputError("--out " + shown_ + " is the current folder or holds it; name a folder below it");
  }
  if (NonEmptyFolder(out_)) {
    if (!force_) throw InputError("--out " + shown_ + " is not empty; pass --force to replace its run");
    CheckReplaceable();
  }
  fs::create_directories(out_.parent_path());
}

ReportFolder::~ReportFolder() {
  if (staging_.empty() || keep_staging_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void ReportFolder::CheckReplaceable() const {
  const fs::path manifest = out_ / kManifestName;
  std::error_code ec;
  const std::set<std::string> allowed = fs::exists(manifest, ec) ? ManifestNames(manifest) : own_names_;
  for (const fs::directory_entry& entry : fs::directory_iterator(out_)) {
    const std::string name = entry.path().filename().string();
    if (allowed.count(name) == 0) {
      throw InputError("--out " + shown_ + " holds '" + name +
                       "', which covis did not write there; --force replaces a covis report folder only: move it, "
                       "or choose another folder");
    }
  }
}

void ReportFolder::RemoveAbandonedStagingFolders() const {
  // A run stopped by a signal or a crash cannot remove its staging folder; the next run beside it does, once the
  // process that wrote it is gone. A staging folder with a manifest holds a complete run that could not be put in
  // place (Commit's errors name it): that one is the user's to keep.
  const std::string prefix = out_.filename().string() + ".partial-";
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(out_.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    const pid_t pid = StagingPid(name, prefix);
    if (pid <= 0 || pid == ::getpid() || ProcessAlive(pid)) continue;
    std::error_code entry_ec;
    if (!entry.is_directory(entry_ec) || entry.is_symlink(entry_ec)) continue;
    if (fs::exists(entry.path() / kManifestName, entry_ec)) continue;
    fs::remove_all(entry.path(), entry_ec);
  }
}

const fs::path& ReportFolder::Stage() {
  if (!staging_.empty()) return staging_;
  RemoveAbandonedStagingFolders();
  const std::string base = out_.filename().string() + ".partial-" + std::to_string(::getpid());
  for (int n = 0;; ++n) {
    const fs::path candidate = out_.parent_path() / (n == 0 ? base : base + "-" + std::to_string(n));
    if (fs::create_directory(candidate)) {
      staging_ = candidate;
      return staging_;
    }
  }
}

std::vector<std::string> ReportFolder::StagedFiles() const {
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(staging_)) {
    if (entry.is_directory()) {
      SyncFolder(entry.path());
    } else {
      files.push_back(entry.path().lexically_relative(staging_).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

void ReportFolder::Commit() {
  Stage();
  std::ostringstream manifest;
  manifest << "covis " << command_ << ": a complete run; its files:\n";
  for (const std::string& file : StagedFiles()) manifest << file << "\n";
  WriteTextFileAtomically(staging_ / kManifestName, manifest.str());
  SyncFolder(staging_);

  fs::path old;  // where the replaced run ends up, to be deleted
  if (NonEmptyFolder(out_)) {
    try {
      if (!force_) throw InputError("--out " + shown_ + " was filled while covis ran");
      CheckReplaceable();
    } catch (const InputError& e) {
      keep_staging_ = true;
      throw InputError(std::string(e.what()) + "; the new run is complete in " + staging_.string());
    }
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) == 0) {
      old = staging_;
    } else if (errno == EINVAL || errno == ENOSYS) {
      // A file system without an atomic exchange: two renames, between which `out` is briefly absent.
      old = out_.parent_path() / (out_.filename().string() + ".old-" + std::to_string(::getpid()));
      fs::rename(out_, old);
      fs::rename(staging_, out_);
    } else {
      keep_staging_ = true;
      throw InputError("cannot replace --out " + shown_ + ": " + std::strerror(errno) + "; the new run is complete in " +
                       staging_.string());
    }
  } else {
    // Over an empty folder or none.
    fs::rename(staging_, out_);
  }
  staging_.clear();
  SyncFolder(out_.parent_path());
  if (!old.empty()) {
    std::error_code ec;
    fs::remove_all(old, ec);
  }
}

}  // namespace covis
