#include "sw/cli/args.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "tests/support/files.h"

namespace covis::cli {
namespace {

namespace fs = std::filesystem;

Args Parse(const std::vector<std::string>& argv) {
  return Args(argv, {"--threads", "--radius", "--size", "--lsh"}, {"--force"});
}

TEST(ArgsRangeTest, IntegerInsideItsRangeIsRead) {
  EXPECT_EQ(Parse({"--threads", "8"}).GetInt("--threads", 0, {0, 256}), 8);
  EXPECT_EQ(Parse({"--threads=256"}).GetInt("--threads", 0, {0, 256}), 256);
  EXPECT_EQ(Parse({}).GetInt("--threads", 3, {0, 256}), 3);
}

TEST(ArgsRangeTest, IntegerOutsideItsRangeNamesOptionAndRange) {
  const std::string big = test::InputErrorOf([] { Parse({"--threads", "100000"}).GetInt("--threads", 0, {0, 256}); });
  EXPECT_EQ(big, "option --threads must be in 0..256, got '100000'");
  EXPECT_NE(test::InputErrorOf([] { Parse({"--threads", "-1"}).GetInt("--threads", 0, {0, 256}); }), "");
  // Beyond long long, beyond int: still the range message, never a wrapped value.
  EXPECT_NE(test::InputErrorOf([] { Parse({"--threads", "99999999999999999999"}).GetInt("--threads", 0, {0, 256}); })
                .find("must be in 0..256"),
            std::string::npos);
  EXPECT_NE(test::InputErrorOf([] { Parse({"--threads", "4294967297"}).GetInt("--threads", 0, {0, 256}); }), "");
  EXPECT_EQ(test::InputErrorOf([] { Parse({"--threads", "8x"}).GetInt("--threads", 0, {0, 256}); }),
            "option --threads expects an integer, got '8x'");
}

TEST(ArgsRangeTest, NumbersMustBeFiniteAndInRange) {
  EXPECT_DOUBLE_EQ(Parse({"--radius", "0.02"}).GetDouble("--radius", 1, {1e-4, 1e3}), 0.02);
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "0", "5000", "1e-400"}) {
    EXPECT_NE(test::InputErrorOf([&] { Parse({"--radius", bad}).GetDouble("--radius", 1, {1e-4, 1e3}); }), "") << bad;
  }
}

TEST(ArgsRangeTest, SizeAndListsCheckEachPart) {
  const Size2 s = Parse({"--size", "640x480"}).GetSize("--size", {1, 1}, {16, 4095});
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_NE(test::InputErrorOf([] { Parse({"--size", "100000x10"}).GetSize("--size", {1, 1}, {16, 4095}); }).find("width must be in 16..4095"),
            std::string::npos);
  EXPECT_NE(test::InputErrorOf([] { Parse({"--size", "640x"}).GetSize("--size", {1, 1}, {16, 4095}); }), "");
  EXPECT_EQ(Parse({"--lsh", "12,20,2"}).GetIntList("--lsh", 3, {0, 64}), (std::vector<int>{12, 20, 2}));
  EXPECT_NE(test::InputErrorOf([] { Parse({"--lsh", "12,20,"}).GetIntList("--lsh", 3, {0, 64}); }), "");
  EXPECT_NE(test::InputErrorOf([] { Parse({"--lsh", "12,20,2000"}).GetIntList("--lsh", 3, {0, 64}); }), "");
}

class FileClaimsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("covis_file_claims_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
    std::ofstream(dir_ / "existing.png") << "x";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FileClaimsTest, ExistingOutputNeedsForce) {
  EXPECT_NE(test::InputErrorOf([&] { FileClaims(false).Output("--out", dir_ / "existing.png").Check(); }).find("pass --force"),
            std::string::npos);
  EXPECT_NO_THROW(FileClaims(true).Output("--out", dir_ / "existing.png").Check());
  EXPECT_NO_THROW(FileClaims(false).Output("--out", dir_ / "new.png").Output("--csv", "").Check());
}

TEST_F(FileClaimsTest, TwoOutputsNamingOneFileAreRefusedEvenWithForce) {
  const std::string m = test::InputErrorOf([&] {
    FileClaims(true).Output("--save", dir_ / "f.yml").Output("--out", dir_ / "sub" / ".." / "f.yml").Check();
  });
  EXPECT_NE(m.find("--save and --out name the same file"), std::string::npos) << m;
  fs::create_symlink(dir_ / "existing.png", dir_ / "link.png");
  EXPECT_NE(test::InputErrorOf([&] { FileClaims(true).Output("--json", dir_ / "link.png").Output("--out", dir_ / "existing.png").Check(); }),
            "");
  fs::create_hard_link(dir_ / "existing.png", dir_ / "hard.png");
  EXPECT_NE(test::InputErrorOf([&] { FileClaims(true).Output("--json", dir_ / "hard.png").Output("--out", dir_ / "existing.png").Check(); }),
            "");
}

TEST_F(FileClaimsTest, OutputOverAnInputIsRefused) {
  const std::string m = test::InputErrorOf([&] {
    FileClaims(true).Input("--image", dir_ / "existing.png").Output("--out", dir_ / "existing.png").Check();
  });
  EXPECT_NE(m.find("is the input --image"), std::string::npos) << m;
  EXPECT_NE(test::InputErrorOf([&] { FileClaims(true).Input("--data", dir_ / "sub").OutputDir("--out", dir_ / "sub/").Check(); })
                .find("holds the input"),
            std::string::npos);
  EXPECT_NE(test::InputErrorOf([&] { FileClaims(true).Input("--calib", dir_ / "existing.png").OutputDir("--out", dir_).Check(); }), "");
  // A folder below or above the outputs is not touched by them.
  EXPECT_NO_THROW(FileClaims(true).Input("--data", dir_ / "sub").OutputDir("--out", dir_).Check());
  EXPECT_NO_THROW(FileClaims(true).Input("--data", dir_).OutputDir("--out", dir_ / "sub").Check());
}

}  // namespace
}  // namespace covis::cli
