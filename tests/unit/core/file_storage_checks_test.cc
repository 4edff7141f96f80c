#include "sw/core/file_storage_checks.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis {
namespace {

cv::FileNode Node(cv::FileStorage& fs, const std::string& yaml) {
  fs.open("%YAML:1.0\n---\nm: " + yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  return fs["m"];
}

TEST(FileStorageChecks, MatrixNodeMustHoldWhatItDeclares) {
  cv::FileStorage fs;
  EXPECT_NO_THROW(CheckMatrixNode(Node(fs, "!!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [ 1, 2, 3, 4 ]\n"), "m"));
  EXPECT_NO_THROW(CheckMatrixNode(Node(fs, "!!opencv-matrix\n   rows: 1\n   cols: 2\n   dt: \"2f\"\n   data: [ 1, 2, 3, 4 ]\n"), "m"));
  EXPECT_NO_THROW(CheckMatrixNode(fs["absent"], "m"));
  EXPECT_THROW(CheckMatrixNode(Node(fs, "!!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [ 1, 2, 3 ]\n"), "m"), InputError);
  EXPECT_THROW(CheckMatrixNode(Node(fs, "!!opencv-matrix\n   rows: 100000\n   cols: 100000\n   dt: u\n   data: [ 1 ]\n"), "m"), InputError);
  EXPECT_THROW(CheckMatrixNode(Node(fs, "!!opencv-matrix\n   rows: -1\n   cols: 2\n   dt: u\n   data: [ 1 ]\n"), "m"), InputError);
  EXPECT_THROW(CheckMatrixNode(Node(fs, "!!opencv-matrix\n   rows: x\n   cols: 2\n   dt: u\n   data: [ 1, 2 ]\n"), "m"), InputError);
  EXPECT_THROW(CheckMatrixNode(Node(fs, "!!opencv-matrix\n   rows: 1\n   cols: 2\n   data: [ 1, 2 ]\n"), "m"), InputError);
  EXPECT_THROW(CheckMatrixNode(Node(fs, "[ 1, 2 ]\n"), "m"), InputError);
}

TEST(FileStorageChecks, TextWithANulByteIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() / ("covis_fs_checks_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "clean.yml") << "%YAML:1.0\n---\na: 1\n";
  EXPECT_NO_THROW(CheckFileStorageText(dir / "clean.yml", "clean"));
  std::ofstream(dir / "nul.yml", std::ios::binary) << std::string("%YAML:1.0\n---\na: \0 1\n", 21);
  try {
    CheckFileStorageText(dir / "nul.yml", "nul.yml");
    FAIL() << "a NUL byte passed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("offset 17"), std::string::npos) << e.what();
  }
  // OpenCV's YAML parser did not return on this one (text after '---', then a '-- -' line).
  std::ofstream(dir / "marker.yml") << "%YAML:1.0\n---r:0\n-- -\n";
  EXPECT_THROW(CheckFileStorageText(dir / "marker.yml", "marker.yml"), InputError);
  std::ofstream(dir / "marker.yml") << "%YAML:1.0\n--- \na: 1\n";
  EXPECT_NO_THROW(CheckFileStorageText(dir / "marker.yml", "marker.yml"));
  // Nor on a line starting with "--" after a mapping (found by fuzz_features with the smoke run's seed 1).
  std::ofstream(dir / "dashes.yml") << "%YAML:1.0\n   cols: 321\n ! :\n--386,- 0\n 0\n";
  EXPECT_THROW(CheckFileStorageText(dir / "dashes.yml", "dashes.yml"), InputError);
  // Nor on control characters or bytes past ASCII (two more fuzz_calibration / fuzz_features findings).
  std::ofstream(dir / "control.yml") << "%YAML:1.0\n   cols: 3\nP\x10-- d\n   dt: d\n";
  EXPECT_THROW(CheckFileStorageText(dir / "control.yml", "control.yml"), InputError);
  std::ofstream(dir / "high.yml") << "%YAML:1.0\nrow: BBB\x86\x8f\x90}\n";
  EXPECT_THROW(CheckFileStorageText(dir / "high.yml", "high.yml"), InputError);
  std::ofstream(dir / "tabs.yml") << "%YAML:1.0\r\n---\r\na:\t1\r\n";
  EXPECT_NO_THROW(CheckFileStorageText(dir / "tabs.yml", "tabs.yml"));
  // OpenCV's XML parser crashed (null pointer) on an attribute's '=' with only white space after it up to the end
  // of the file (fuzz_calibration, smoke run with the seeds in name order); XML wants a quoted value there.
  for (const char* text : {"<?xml versionP=", "<?xml a= \n", "<?xml version=\"1.0\"?>\n<opencv_storage>\n<x a=",
                           "<?xml version=\"1.0\"?>\n<opencv_storage>\n<x a=1>"}) {
    std::ofstream(dir / "attr.xml") << text;
    EXPECT_THROW(CheckFileStorageText(dir / "attr.xml", "attr.xml"), InputError) << text;
  }
  std::ofstream(dir / "attr.xml") << "<?xml version=\"1.0\"?>\n<opencv_storage>\n<K type_id = 'opencv-matrix'>\n"
                                     "<rows>1</rows><note>a=b</note></K>\n</opencv_storage>\n";
  EXPECT_NO_THROW(CheckFileStorageText(dir / "attr.xml", "attr.xml"));
  std::ofstream(dir / "equals.yml") << "%YAML:1.0\nname: \"<a b=\"\n";  // not XML: '<' and '=' are text there
  EXPECT_NO_THROW(CheckFileStorageText(dir / "equals.yml", "equals.yml"));
  std::ofstream(dir / "packed.yml.gz", std::ios::binary) << std::string("\x1f\x8b\0\0", 4);
  EXPECT_NO_THROW(CheckFileStorageText(dir / "packed.yml.gz", "gz"));  // compressed: FileStorage inflates it first
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace covis
