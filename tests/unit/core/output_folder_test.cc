#include "sw/core/output_folder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "tests/support/files.h"

namespace covis {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kOwn = {"report.txt", "map.ply"};

// A complete run with `files` (name -> content) in `out`.
void CompleteRun(const fs::path& out, bool force, const std::map<std::string, std::string>& files) {
  ReportFolder folder(out, force, kOwn, "test");
  for (const auto& [name, text] : files) std::ofstream(folder.Stage() / name) << text;
  folder.Commit();
}

TEST(ReportFolderTest, ARunIsWrittenBesideTheFolderAndRenamedWithItsManifest) {
  const fs::path parent = test::FreshFolder("covis_report", "fresh");
  ReportFolder folder(parent / "out", false, kOwn, "test");
  const fs::path staging = folder.Stage();
  EXPECT_EQ(staging, parent / ("out.partial-" + std::to_string(::getpid())));
  std::ofstream(staging / "report.txt") << "run";
  fs::create_directories(staging / "colmap");
  std::ofstream(staging / "colmap" / "points3D.txt") << "points";
  EXPECT_FALSE(fs::exists(parent / "out"));
  folder.Commit();
  EXPECT_EQ(test::Names(parent), (std::set<std::string>{"out"}));
  EXPECT_EQ(test::ReadFile(parent / "out" / "report.txt"), "run");
  EXPECT_EQ(test::ReadFile(parent / "out" / kManifestName), "covis test: a complete run; its files:\ncolmap/points3D.txt\nreport.txt\n");
  fs::remove_all(parent);
}

TEST(ReportFolderTest, ForceReplacesTheOldRunOnlyOnceTheNewOneIsComplete) {
  const fs::path parent = test::FreshFolder("covis_report", "force");
  CompleteRun(parent / "out", false, {{"report.txt", "old"}, {"extra.csv", "old only"}});
  {
    ReportFolder folder(parent / "out", true, kOwn, "test");
    std::ofstream(folder.Stage() / "report.txt") << "new";
    EXPECT_EQ(test::ReadFile(parent / "out" / "report.txt"), "old");
    folder.Commit();
  }
  EXPECT_EQ(test::ReadFile(parent / "out" / "report.txt"), "new");
  EXPECT_EQ(test::Names(parent / "out"), (std::set<std::string>{"report.txt", kManifestName}));
  EXPECT_EQ(test::Names(parent), (std::set<std::string>{"out"}));
  fs::remove_all(parent);
}

TEST(ReportFolderTest, AnErrorDuringTheRunLeavesTheOldRunAndRemovesTheStagingFolder) {
  const fs::path parent = test::FreshFolder("covis_report", "error");
  CompleteRun(parent / "out", false, {{"report.txt", "old"}});
  EXPECT_THROW(
      {
        ReportFolder folder(parent / "out", true, kOwn, "test");
        std::ofstream(folder.Stage() / "report.txt") << "half";
        throw std::runtime_error("disk full");
      },
      std::runtime_error);
  EXPECT_EQ(test::Names(parent), (std::set<std::string>{"out"}));
  EXPECT_EQ(test::ReadFile(parent / "out" / "report.txt"), "old");
  fs::remove_all(parent);
}

TEST(ReportFolderTest, RefusesANonEmptyFolderWithoutForceAndAFileInItsPlace) {
  const fs::path parent = test::FreshFolder("covis_report", "refuse");
  CompleteRun(parent / "out", false, {{"report.txt", "old"}});
  EXPECT_NE(test::InputErrorOf([&] { ReportFolder(parent / "out", false, kOwn, "test"); }).find("is not empty; pass --force"),
            std::string::npos);
  std::ofstream(parent / "file") << "x";
  EXPECT_NE(test::InputErrorOf([&] { ReportFolder(parent / "file", true, kOwn, "test"); }).find("exists and is not a folder"),
            std::string::npos);
  EXPECT_EQ(test::ReadFile(parent / "file"), "x");
  fs::remove_all(parent);
}

TEST(ReportFolderTest, ForceRefusesAFolderHoldingTheUsersFiles) {
  const fs::path parent = test::FreshFolder("covis_report", "user");
  // A folder without manifest (an older covis): its names must be the command's.
  fs::create_directories(parent / "older");
  std::ofstream(parent / "older" / "report.txt") << "old";
  CompleteRun(parent / "older", true, {{"map.ply", "new"}});
  EXPECT_EQ(test::Names(parent / "older"), (std::set<std::string>{"map.ply", kManifestName}));
  // Anything else, beside a manifest or not, is the user's.
  fs::create_directories(parent / "mine");
  std::ofstream(parent / "mine" / "notes.txt") << "mine";
  std::ofstream(parent / "older" / "notes.txt") << "mine too";
  for (const char* name : {"mine", "older"}) {
    const std::string m = test::InputErrorOf([&] { ReportFolder(parent / name, true, kOwn, "test"); });
    EXPECT_NE(m.find("holds 'notes.txt', which covis did not write there"), std::string::npos) << m;
  }
  EXPECT_EQ(test::ReadFile(parent / "mine" / "notes.txt"), "mine");
  EXPECT_EQ(test::ReadFile(parent / "older" / "notes.txt"), "mine too");
  fs::remove_all(parent);
}

TEST(ReportFolderTest, AFileTheUserAddsDuringTheRunKeepsTheOldFolderAndTheNewRun) {
  const fs::path parent = test::FreshFolder("covis_report", "during");
  CompleteRun(parent / "out", false, {{"report.txt", "old"}});
  ReportFolder folder(parent / "out", true, kOwn, "test");
  std::ofstream(folder.Stage() / "report.txt") << "new";
  std::ofstream(parent / "out" / "notes.txt") << "mine";
  const std::string m = test::InputErrorOf([&] { folder.Commit(); });
  EXPECT_NE(m.find("the new run is complete in " + folder.Stage().string()), std::string::npos) << m;
  EXPECT_EQ(test::ReadFile(parent / "out" / "notes.txt"), "mine");
  EXPECT_EQ(test::ReadFile(parent / "out" / "report.txt"), "old");
  EXPECT_EQ(test::ReadFile(folder.Stage() / "report.txt"), "new");
  EXPECT_TRUE(fs::exists(folder.Stage() / kManifestName));
  fs::remove_all(parent);
}

// The pid of a process that has ended.
pid_t EndedPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(ReportFolderTest, ARunRemovesStagingFoldersLeftByEndedRunsOnly) {
  const fs::path parent = test::FreshFolder("covis_report", "abandoned");
  const std::string ended = std::to_string(EndedPid());
  const auto stage = [&](const std::string& name, bool complete) {
    fs::create_directories(parent / name);
    std::ofstream(parent / name / "report.txt") << name;
    if (complete) std::ofstream(parent / name / kManifestName) << "covis test: a complete run; its files:\nreport.txt\n";
  };
  stage("out.partial-" + ended, false);        // killed mid-run: removed
  stage("out.partial-" + ended + "-2", false);  // the same, a second staging name
  stage("out.partial-" + ended + "-c", false);  // not a name covis makes: kept
  stage("out.partial-1", false);                // its process (init) still runs: kept
  stage("out.partial-" + ended + "-4", true);    // a complete run Commit could not put in place: kept
  stage("other.partial-" + ended, false);       // another output's: kept
  std::ofstream(parent / ("out.partial-" + ended + "-3")) << "a file, not a folder: kept";
  CompleteRun(parent / "out", false, {{"report.txt", "new"}});
  EXPECT_EQ(test::Names(parent),
            (std::set<std::string>{"out", "out.partial-" + ended + "-c", "out.partial-1", "out.partial-" + ended + "-4",
                                   "other.partial-" + ended, "out.partial-" + ended + "-3"}));
  EXPECT_EQ(test::ReadFile(parent / "out" / "report.txt"), "new");
  fs::remove_all(parent);
}

TEST(ReportFolderTest, RefusesTheCurrentFolder) {
  const fs::path parent = test::FreshFolder("covis_report", "cwd");
  CompleteRun(parent / "out", false, {{"report.txt", "old"}});
  const fs::path saved = fs::current_path();
  fs::current_path(parent / "out");
  const std::string m = test::InputErrorOf([&] { ReportFolder(".", true, kOwn, "test"); });
  fs::current_path(saved);
  EXPECT_NE(m.find("is the current folder or holds it"), std::string::npos) << m;
  EXPECT_EQ(test::ReadFile(parent / "out" / "report.txt"), "old");
  fs::remove_all(parent);
}

}  // namespace
}  // namespace covis
