#include "sw/core/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/support/files.h"
#include <opencv2/imgcodecs.hpp>

#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFileTest, ReplacesTheTargetAndLeavesNothingElse) {
  const fs::path dir = test::FreshFolder("covis_atomic", "replace");
  std::ofstream(dir / "map.ply") << "old";
  WriteTextFileAtomically(dir / "map.ply", "new content");
  EXPECT_EQ(test::ReadFile(dir / "map.ply"), "new content");
  EXPECT_EQ(test::Names(dir), (std::set<std::string>{"map.ply"}));
  fs::remove_all(dir);
}

TEST(AtomicFileTest, TheTemporaryIsAHiddenSiblingWithTheTargetsExtensions) {
  const fs::path dir = test::FreshFolder("covis_atomic", "names");
  const AtomicFile gz(dir / "features.yml.gz"), hidden(dir / ".notes.txt"), bare(dir / "README");
  EXPECT_EQ(gz.temporary().parent_path(), dir);
  const std::string name = gz.temporary().filename().string();
  EXPECT_EQ(name.rfind(".features.tmp-" + std::to_string(::getpid()) + "-", 0), 0u) << name;
  EXPECT_EQ(name.substr(name.size() - 7), ".yml.gz") << name;
  EXPECT_EQ(hidden.temporary().extension(), ".txt");
  EXPECT_EQ(bare.temporary().filename().string().rfind(".README.tmp-", 0), 0u);
  EXPECT_NE(AtomicFile(dir / "a.png").temporary(), AtomicFile(dir / "a.png").temporary());
  fs::remove_all(dir);
}

TEST(AtomicFileTest, AnExceptionWhileWritingLeavesTheTargetAndRemovesTheTemporary) {
  const fs::path dir = test::FreshFolder("covis_atomic", "throw");
  std::ofstream(dir / "report.txt") << "old";
  EXPECT_THROW(WriteFileAtomically(dir / "report.txt",
                                   [](std::ostream& out) {
                                     out << std::string(1 << 20, 'x');  // past the stream's buffer: on the disk
                                     throw std::runtime_error("stopped");
                                   }),
               std::runtime_error);
  EXPECT_EQ(test::ReadFile(dir / "report.txt"), "old");
  EXPECT_EQ(test::Names(dir), (std::set<std::string>{"report.txt"}));
  fs::remove_all(dir);
}

TEST(AtomicFileTest, AFailedStreamIsAnErrorNamingTheFile) {
  const fs::path dir = test::FreshFolder("covis_atomic", "badbit");
  const std::string m = test::InputErrorOf([&] {
    WriteFileAtomically(dir / "frames.csv", [](std::ostream& out) {
      out << "half";
      out.setstate(std::ios::badbit);
    });
  });
  EXPECT_NE(m.find("cannot write " + (dir / "frames.csv").string()), std::string::npos) << m;
  EXPECT_TRUE(test::Names(dir).empty());
  fs::remove_all(dir);
}

// A file size limit fails the writes as a full disk does (EFBIG instead of ENOSPC), without a disk to fill.
TEST(AtomicFileTest, AWriteTheSystemRefusesLeavesTheOldFile) {
  const fs::path dir = test::FreshFolder("covis_atomic", "limit");
  std::ofstream(dir / "map.ply") << "old";
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  void (*const saved_handler)(int) = ::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  const std::string m = test::InputErrorOf([&] {
    WriteFileAtomically(dir / "map.ply", [](std::ostream& out) { out << std::string(100000, 'v'); });
  });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, saved_handler);
  EXPECT_NE(m.find("cannot write " + (dir / "map.ply").string() + ": File too large"), std::string::npos) << m;
  EXPECT_EQ(test::ReadFile(dir / "map.ply"), "old");
  EXPECT_EQ(test::Names(dir), (std::set<std::string>{"map.ply"}));
  fs::remove_all(dir);
}

TEST(AtomicFileTest, AnUncommittedFileRemovesItsTemporary) {
  const fs::path dir = test::FreshFolder("covis_atomic", "uncommitted");
  fs::path temporary;
  {
    AtomicFile file(dir / "chart.png");
    temporary = file.temporary();
    std::ofstream(temporary) << "partial";
    ASSERT_TRUE(fs::exists(temporary));
  }
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_FALSE(fs::exists(dir / "chart.png"));
  fs::remove_all(dir);
}

TEST(AtomicFileTest, CommittingWithoutATemporaryIsAnErrorNamingTheTarget) {
  const fs::path dir = test::FreshFolder("covis_atomic", "nothing");
  AtomicFile file(dir / "out.yml");
  const std::string m = test::InputErrorOf([&] { file.Commit(); });
  EXPECT_NE(m.find("cannot write " + (dir / "out.yml").string()), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(dir / "out.yml"));
  fs::remove_all(dir);
}

TEST(AtomicFileTest, ImagesAreWrittenWholeAndAnUnknownExtensionIsRefused) {
  const fs::path dir = test::FreshFolder("covis_atomic", "image");
  const cv::Mat image(24, 32, CV_8UC3, cv::Scalar(10, 20, 30));
  WriteImageFile(dir / "chart.png", image);
  const cv::Mat back = cv::imread((dir / "chart.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0);
  std::ofstream(dir / "chart.nope") << "old";
  const std::string m = test::InputErrorOf([&] { WriteImageFile(dir / "chart.nope", image); });
  EXPECT_NE(m.find("chart.nope"), std::string::npos) << m;
  EXPECT_EQ(test::ReadFile(dir / "chart.nope"), "old");
  EXPECT_EQ(test::Names(dir), (std::set<std::string>{"chart.png", "chart.nope"}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace covis
