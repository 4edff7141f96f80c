// The frame lists of the data-set readers: slam::ReadRgbdList (associations.txt, or rgb.txt + depth.txt associated
// by stamp) and sfm::OpenSequence's TUM rgb.txt and KITTI times.txt. The input is the first list, then after a NUL
// byte the second (depth.txt). The folders hold the first listed image names of the real data sets, so a list that
// parses reaches the file checks and the gap report.
#include <filesystem>
#include <string>

#include "sw/core/error.h"
#include "sw/sfm/sequence.h"
#include "sw/slam/rgbd_list.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;
namespace fs = std::filesystem;

namespace {

// Empty files named like the first frames of 7-Scenes (rgb/000000.jpg ...) and of the small synthetic seeds.
void AddImages(const std::string& folder) {
  for (int i = 0; i < 3; ++i) {
    const std::string n = "00000" + std::to_string(i);
    covis::fuzz::WriteScratch(folder + "/rgb/0" + n + ".jpg", "");
    covis::fuzz::WriteScratch(folder + "/depth/0" + n + ".png", "");
  }
  covis::fuzz::WriteScratch(folder + "/c.png", "");
  covis::fuzz::WriteScratch(folder + "/d.png", "");
}

void CheckList(const covis::slam::RgbdList& list) {
  Expect(!list.entries.empty(), "a list has frames");
  for (size_t i = 1; i < list.entries.size(); ++i) {
    Expect(list.entries[i - 1].stamp < list.entries[i].stamp, "colour stamps increase");
  }
  Expect(list.unmatched_color >= 0 && list.unmatched_depth >= 0, "unmatched counts are counts");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool folders_made = [] {
    AddImages("assoc");
    AddImages("pair");
    covis::fuzz::WriteScratch("kitti/image_0/000000.png", "");
    covis::fuzz::WriteScratch("kitti/image_0/000001.png", "");
    covis::fuzz::WriteScratch("tum/.keep", "");
    return true;
  }();
  (void)folders_made;
  const std::string_view text = covis::fuzz::AsText(data, size);
  const auto [first, second] = covis::fuzz::SplitAtNul(text);
  const fs::path dir = covis::fuzz::ScratchDir();

  covis::fuzz::WriteScratch("assoc/associations.txt", text);
  try {
    CheckList(covis::slam::ReadRgbdList(dir / "assoc"));
  } catch (const covis::InputError&) {
  }

  covis::fuzz::WriteScratch("pair/rgb.txt", first);
  covis::fuzz::WriteScratch("pair/depth.txt", second);
  try {
    CheckList(covis::slam::ReadRgbdList(dir / "pair"));
  } catch (const covis::InputError&) {
  }

  covis::fuzz::WriteScratch("tum/rgb.txt", first);
  try {
    Expect(covis::sfm::OpenSequence((dir / "tum").string()) != nullptr, "a TUM list opens");
  } catch (const covis::InputError&) {
  }

  covis::fuzz::WriteScratch("kitti/times.txt", first);
  try {
    Expect(covis::sfm::OpenSequence((dir / "kitti").string()) != nullptr, "a KITTI folder opens");
  } catch (const covis::InputError&) {
  }
  return 0;
}
