// covis::LoadCloud. PCL's PCDReader / PLYReader parse the files; covis's own parts are the PCD header check made
// before PCL sees the file (PCL 1.13 dereferences header fields it never found) and the field-by-field conversion of
// PCL's blob. The first input byte picks .pcd or .ply. A cloud returned holds finite points only.
#include "sw/core/error.h"
#include "sw/recognize/cloud.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const char* name = (data[0] & 1) ? "cloud.ply" : "cloud.pcd";
  const auto path = covis::fuzz::WriteScratch(name, covis::fuzz::AsText(data + 1, size - 1));
  try {
    const covis::Cloud cloud = covis::LoadCloud(path);
    Expect(!cloud.empty(), "a cloud has points");
    for (const auto& p : cloud.points) Expect(p.allFinite(), "finite points only");
    Expect(cloud.colors.empty() || cloud.colors.size() == cloud.size(), "one colour per point or none");
    Expect(cloud.pixels.empty() || cloud.pixels.size() == cloud.size(), "one pixel per point or none");
  } catch (const covis::InputError&) {
  }
  return 0;
}
