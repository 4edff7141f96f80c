#pragma once
// Report folders (covis sfm, slam, demo, synth) written as a whole: the folder the user names holds the previous
// complete run or the new complete one, never a run cut short nor a mix of two.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace covis {

// The file a complete report folder holds, written last: its first line names the command, then one line per
// file of the run (paths relative to the folder).
inline constexpr const char* kManifestName = "covis-manifest.txt";

// A run writes into a staging folder "<out>.partial-<pid>" beside `out`; Commit() writes the manifest into it and
// puts it in `out`'s place with one rename (an old `out` is exchanged with it and then deleted). So:
// - an interrupted run (an error, Ctrl-C, a kill, a power loss) leaves `out` as it was; an error removes the
//   staging folder, a signal or a crash leaves it, without a manifest: it is never a result, and the next run
//   into `out` removes it once its process has ended;
// - --force replaces the old run only once the new one is complete, and never mixes the two.
// What --force may replace: a folder holding only what covis writes there, i.e. the files its manifest lists, or,
// in a folder without manifest (written by an older covis), names the command writes (`own_names`). A folder with
// anything else is refused, --force or not: those files are the user's.
class ReportFolder {
 public:
  // Checks `out` before any work: a file in its place is refused; a non-empty folder needs `force` and must hold
  // covis's files only (see above); the current folder or one above it is refused when not empty. `command`
  // ("sfm") goes into the manifest. Throws InputError naming --out.
  ReportFolder(std::filesystem::path out, bool force, std::set<std::string> own_names, std::string command);
  // Removes the staging folder of a run that was not committed (an exception stopped it).
  ~ReportFolder();
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;

  // Creates the staging folder (once) and returns it: where the run writes its files.
  const std::filesystem::path& Stage();
  // The folder the user named.
  const std::filesystem::path& out() const { return out_; }
  // Writes the manifest and puts the staging folder in `out`'s place. Throws InputError when `out` gained files of
  // the user's during the run (the new run then stays in the staging folder, with its manifest) or a rename fails.
  void Commit();

 private:
  void CheckReplaceable() const;
  void RemoveAbandonedStagingFolders() const;
  std::vector<std::string> StagedFiles() const;

  std::filesystem::path out_;
  std::string shown_;  // `out` as the user spelled it, for messages
  bool force_;
  std::set<std::string> own_names_;
  std::string command_;
  std::filesystem::path staging_;
  bool keep_staging_ = false;
};

}  // namespace covis
