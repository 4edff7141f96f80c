#include "sw/slam/rgbd_list.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "tests/unit/slam/slam_test_support.h"

namespace covis::slam {
namespace {
namespace fs = std::filesystem;
using test::FreshDir;
using test::WriteText;

void Touch(const fs::path& dir, const std::string& file) { WriteText(dir / file, "x"); }

TEST(RgbdList, ReadsAnAssociationListWithCommentsRelativePathsAndEitherOrder) {
  const fs::path d = FreshDir("assoc");
  for (const char* f : {"rgb/a.png", "rgb/b.png", "depth/a.png", "depth/b.png"}) Touch(d, f);
  WriteText(d / "associations.txt",
            "# t_rgb rgb t_depth depth\n\n1.000 rgb/a.png 1.004 depth/a.png\r\n"
            "1.033 depth/b.png 1.030 rgb/b.png\n");  // the second line lists depth first
  Touch(d, "groundtruth.txt");
  const RgbdList l = ReadRgbdList(d);
  EXPECT_EQ(l.source, "associations.txt");
  ASSERT_EQ(l.entries.size(), 2u);
  EXPECT_EQ(l.entries[0].color, d / "rgb/a.png");
  EXPECT_EQ(l.entries[0].depth, d / "depth/a.png");
  EXPECT_DOUBLE_EQ(l.entries[0].depth_stamp, 1.004);
  EXPECT_EQ(l.entries[1].color, d / "rgb/b.png");
  EXPECT_DOUBLE_EQ(l.entries[1].stamp, 1.030);
  EXPECT_EQ(l.entries[1].origin, "associations.txt:4");
  EXPECT_EQ(l.ground_truth, d / "groundtruth.txt");
}

TEST(RgbdList, AssociatesRgbAndDepthListsByStampAndReportsGapsAndUnmatchedImages) {
  const fs::path d = FreshDir("lists");
  std::string rgb = "# colour\n", depth = "# depth\n";
  for (int i = 0; i < 14; ++i) {
    if (i >= 5 && i <= 7) continue;  // frames missing from both lists: a gap of 0.132 s
    char name[32], line[64];
    std::snprintf(name, sizeof name, "%02d.png", i);
    std::snprintf(line, sizeof line, "%.3f rgb/%s\n", 0.033 * i, name);
    rgb += line;
    Touch(d, std::string("rgb/") + name);
    if (i == 10) continue;  // a colour image without depth: skipped, and its 0.066 s hole is no gap
    std::snprintf(line, sizeof line, "%.3f depth/%s\n", 0.033 * i + 0.007, name);
    depth += line;
    Touch(d, std::string("depth/") + name);
  }
  depth += "5.000 depth/99.png\n";  // a depth image far from every colour image
  Touch(d, "depth/99.png");
  WriteText(d / "rgb.txt", rgb);
  WriteText(d / "depth.txt", depth);
  const RgbdList l = ReadRgbdList(d);
  EXPECT_EQ(l.source, "rgb.txt + depth.txt");
  EXPECT_EQ(l.entries.size(), 10u);
  EXPECT_EQ(l.unmatched_color, 1);
  EXPECT_EQ(l.unmatched_depth, 1);
  for (const RgbdEntry& e : l.entries) EXPECT_NEAR(e.depth_stamp - e.stamp, 0.007, 1e-9);
  ASSERT_EQ(l.gaps.size(), 1u) << (l.gaps.size() > 1 ? l.gaps[1] : "");
  EXPECT_NE(l.gaps[0].find("0.132 s"), std::string::npos) << l.gaps[0];

  RgbdListOptions o;
  o.first_frame = 2;
  o.max_frames = 3;
  const RgbdList part = ReadRgbdList(d, o);
  ASSERT_EQ(part.entries.size(), 3u);
  EXPECT_NEAR(part.entries[0].stamp, 0.066, 1e-9);
  o.first_frame = 50;
  EXPECT_THROW(ReadRgbdList(d, o), InputError);
}

TEST(RgbdList, NamesTheLineOfAMissingFileAndRefusesBadLists) {
  const fs::path d = FreshDir("missing");
  Touch(d, "rgb/a.png");
  Touch(d, "depth/a.png");
  Touch(d, "rgb/b.png");
  WriteText(d / "associations.txt", "1.0 rgb/a.png 1.0 depth/a.png\n2.0 rgb/b.png 2.0 depth/b.png\n");
  try {
    ReadRgbdList(d);
    FAIL() << "a missing depth image was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("associations.txt:2: depth image"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  // A name the file system refuses (longer than NAME_MAX) is the list's error too, not an escaped filesystem_error
  // (fuzz_frame_lists).
  WriteText(d / "associations.txt", "1.0 rgb/" + std::string(300, 'x') + ".png 1.0 depth/a.png\n");
  try {
    ReadRgbdList(d);
    FAIL() << "a 300-character name was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("associations.txt:1: colour image"), std::string::npos) << e.what();
  }
  WriteText(d / "associations.txt", "2.0 rgb/a.png 2.0 depth/a.png\n1.0 rgb/a.png 1.0 depth/a.png\n");
  EXPECT_THROW(ReadRgbdList(d), InputError);  // stamps go backwards
  WriteText(d / "associations.txt", "1.0 rgb/a.png\n");
  EXPECT_THROW(ReadRgbdList(d), InputError);  // too few fields
  WriteText(d / "associations.txt", "x rgb/a.png 1.0 depth/a.png\n");
  EXPECT_THROW(ReadRgbdList(d), InputError);  // not a stamp
  WriteText(d / "associations.txt", "# nothing\n");
  EXPECT_THROW(ReadRgbdList(d), InputError);  // empty
  fs::remove(d / "associations.txt");
  EXPECT_THROW(ReadRgbdList(d), InputError);  // no list at all
  EXPECT_THROW(ReadRgbdList(d / "nowhere"), InputError);
}

}  // namespace
}  // namespace covis::slam
