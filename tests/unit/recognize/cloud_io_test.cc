#include "sw/recognize/cloud.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"

namespace covis {
namespace {

namespace fs = std::filesystem;

fs::path TempPath(const std::string& name) {
  return fs::temp_directory_path() / ("covis_cloud_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" + name);
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string AsciiPcd(const std::string& rows, int n) {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + std::to_string(n) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA ascii\n" + rows;
}

// Expects LoadCloud(path) to throw InputError whose message names the file.
void ExpectInputErrorNamingFile(const fs::path& path) {
  try {
    LoadCloud(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(CloudIo, MissingEmptyCorruptAndUnknownFilesAreInputErrors) {
  ExpectInputErrorNamingFile(TempPath("does_not_exist.pcd"));
  const fs::path empty = TempPath("empty.pcd");
  WriteText(empty, "");
  ExpectInputErrorNamingFile(empty);
  const fs::path garbage = TempPath("garbage.pcd");
  WriteText(garbage, "this is not a point cloud\n\x01\x02\x03");
  ExpectInputErrorNamingFile(garbage);
  const fs::path garbage_ply = TempPath("garbage.ply");
  WriteText(garbage_ply, "ply\nformat nonsense\n");
  ExpectInputErrorNamingFile(garbage_ply);
  const fs::path unknown = TempPath("cloud.xyz");
  WriteText(unknown, "0 0 0\n");
  ExpectInputErrorNamingFile(unknown);
  for (const auto& p : {empty, garbage, garbage_ply, unknown}) fs::remove(p);
}

// Found by fuzz_cloud: lines that are no PCD keyword ahead of a valid header passed the header check, and PCL's
// reader then dereferenced a null pointer.
TEST(CloudIo, DataAheadOfThePcdHeaderIsAnInputError) {
  const fs::path path = TempPath("data_first.pcd");
  WriteText(path, "0.5 0.5 0.5\n" + AsciiPcd("1 2 3\n4 5 6\n", 2));
  ExpectInputErrorNamingFile(path);
  // Control bytes inside the header made PCL count the fields differently (the same null dereference).
  std::string vt = AsciiPcd("1 2 3\n4 5 6\n", 2);
  vt.replace(vt.find("FIELDS x"), 8, "FIELDS x\v\v");
  WriteText(path, vt);
  ExpectInputErrorNamingFile(path);
  std::string type = AsciiPcd("1 2 3\n4 5 6\n", 2);
  type.replace(type.find("TYPE F"), 6, "TYPE \xff" "F");
  WriteText(path, type);
  ExpectInputErrorNamingFile(path);
  WriteText(path, " \n" + AsciiPcd("1 2 3\n4 5 6\n", 2));  // a blank header line
  ExpectInputErrorNamingFile(path);
  WriteText(path, AsciiPcd("1 2 3\n4 5 6\n", 2));
  EXPECT_EQ(LoadCloud(path).size(), 2u);
  fs::remove(path);
}

// Found by fuzz_cloud's smoke run: a COUNT of 155 million values per point made PCL's header reader allocate 2.4 GB.
TEST(CloudIo, CountBeyondTheFileIsAnInputError) {
  const fs::path path = TempPath("count.pcd");
  std::string pcd = AsciiPcd("1 2 3\n4 5 6\n", 2);
  pcd.replace(pcd.find("COUNT 1 1 1"), 11, "COUNT 1 1 155555555");
  WriteText(path, pcd);
  ExpectInputErrorNamingFile(path);
  fs::remove(path);
}

// Found by fuzz_cloud: PCL's PLY reader stops the process on an assertion for blue without red before it.
TEST(CloudIo, PlyColoursOutOfOrderAreAnInputError) {
  const fs::path path = TempPath("green_blue.ply");
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 2\nproperty uchar green\nproperty uchar blue\nend_header\n1 2\n3 4\n");
  ExpectInputErrorNamingFile(path);
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n");
  ExpectInputErrorNamingFile(path);  // no end_header
  // Colours in order after mangled property lines (the second input of that assertion), and colours without
  // coordinates (refused before PCL, as the coordinates are needed anyway).
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 1\npropertyroperty float z\nproperty uchar rerty uchar red\n"
                  "property uchar green\nproperty uchar blue\nend_header\n1 2 3\n");
  ExpectInputErrorNamingFile(path);
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 1\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                  "end_header\n1 2 3\n");
  ExpectInputErrorNamingFile(path);
  // PCL sized the cloud from a negative count (52 GB).
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex -20\nproperty float x\nproperty float y\nproperty float z\n"
                  "end_header\n1 2 3\n");
  ExpectInputErrorNamingFile(path);
  fs::remove(path);
}

// Found by fuzz_cloud: PCL's reader took data beginning with FIELDS, COLUMNS or COUNT for a header line and asked for
// about 100 TB.
TEST(CloudIo, BinaryDataThatLooksLikeAHeaderLineIsAnInputError) {
  const fs::path path = TempPath("fields_data.pcd");
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
                           "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA binary\n";
  WriteText(path, head + "FIELDS" + std::string(42, '\0'));
  ExpectInputErrorNamingFile(path);
  WriteText(path, AsciiPcd("COLUMNS0760700700\n", 1));
  ExpectInputErrorNamingFile(path);
  WriteText(path, head + "COUNT" + std::string(43, '\x9e'));
  ExpectInputErrorNamingFile(path);
  WriteText(path, head + std::string(48, '\0'));
  EXPECT_EQ(LoadCloud(path).size(), 4u);
  fs::remove(path);
}

TEST(CloudIo, AllNanAndZeroPointCloudsAreInputErrors) {
  const fs::path nan = TempPath("nan.pcd");
  WriteText(nan, AsciiPcd("nan nan nan\nnan nan nan\n", 2));
  ExpectInputErrorNamingFile(nan);
  const fs::path none = TempPath("none.pcd");
  WriteText(none, AsciiPcd("", 0));
  ExpectInputErrorNamingFile(none);
  fs::remove(nan);
  fs::remove(none);
}

TEST(CloudIo, AsciiPcdDropsNonFinitePoints) {
  const fs::path path = TempPath("mixed.pcd");
  WriteText(path, AsciiPcd("1 2 3\nnan 0 0\n4 5 6\n", 3));
  const Cloud cloud = LoadCloud(path);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.source_points, 3u);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_FALSE(cloud.has_colors());
  fs::remove(path);
}

TEST(CloudIo, PlyRoundTripKeepsPointsAndColours) {
  const fs::path path = TempPath("round.ply");
  const std::vector<Eigen::Vector3f> points = {{0.1f, 0.2f, 0.3f}, {-1.f, 2.5f, 7.f}, {3.f, 0.f, -0.5f}};
  const std::vector<std::array<std::uint8_t, 3>> colors = {{255, 0, 0}, {0, 128, 0}, {1, 2, 3}};
  SaveColoredPly(path, points, colors);
  const Cloud cloud = LoadCloud(path);
  ASSERT_EQ(cloud.size(), 3u);
  ASSERT_TRUE(cloud.has_colors());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(cloud.points[i], points[i]);
    EXPECT_EQ(cloud.colors[i], colors[i]);
  }
  fs::remove(path);
}

TEST(CloudIo, MakeCloudRejectsEmptyAndAllNan) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(MakeCloud({}, "empty"), InputError);
  EXPECT_THROW(MakeCloud({{nan, 0, 0}, {0, nan, 0}}, "nan"), InputError);
  EXPECT_EQ(MakeCloud({{nan, 0, 0}, {1, 1, 1}}, "mixed").size(), 1u);
}

TEST(CloudIo, RealOrganisedSceneSkipsNanPoints) {
  const auto scene = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
  if (!scene) GTEST_SKIP() << "real data not found under " << DataDir();
  const Cloud cloud = LoadCloud(*scene);
  EXPECT_EQ(cloud.source_width, 640);
  EXPECT_EQ(cloud.source_height, 480);
  EXPECT_EQ(cloud.source_points, 307200u);
  EXPECT_LT(cloud.size(), cloud.source_points);  // the scene has NaN holes
  EXPECT_GT(cloud.size(), 100000u);
  EXPECT_TRUE(cloud.has_colors());
  ASSERT_EQ(cloud.pixels.size(), cloud.size());  // organised: every point keeps its pixel
  EXPECT_LT(cloud.pixels.back(), 640 * 480);
  for (const auto& p : cloud.points) ASSERT_TRUE(p.allFinite());
}

TEST(CloudIo, RealTruncatedSceneIsAnInputError) {
  const auto scene = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
  if (!scene) GTEST_SKIP() << "real data not found under " << DataDir();
  const fs::path cut = TempPath("truncated.pcd");
  {
    std::ifstream in(*scene, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    WriteText(cut, bytes.substr(0, bytes.size() / 2));
  }
  ExpectInputErrorNamingFile(cut);
  fs::remove(cut);
}

}  // namespace
}  // namespace covis
