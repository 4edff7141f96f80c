// The ORB IPs' memory records as the driver decodes them (drivers/orb/orb_records.h): corner lists and their
// placement check, Harris records, describe records (DeviceError for a record the IP cannot have written), resize
// coefficient words. Input: a level shape (width, height, edge), then record bytes.
#include <cstring>
#include <vector>

#include "drivers/device/errors.h"
#include "drivers/orb/orb_records.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;
using namespace covis::drivers;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 5) return 0;
  const uint32_t width = (data[0] | data[1] << 8) % (kOrbMaxLevelSide + 2);
  const uint32_t height = (data[2] | data[3] << 8) % (kOrbMaxLevelSide + 2);
  const uint32_t edge = data[4] % 40;
  data += 5;
  size -= 5;

  std::vector<uint32_t> words(size / 4);
  if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
  const std::vector<OrbCornerRecord> corners = UnpackOrbCorners(words.data(), words.size());
  Expect(PackOrbCorners(corners) == words, "corner words round-trip");
  const size_t bad = FirstMisplacedOrbCorner(corners, width, height, edge);
  Expect(bad <= corners.size(), "the misplaced index is in range");
  for (size_t i = 0; i < bad; ++i) {
    const OrbCornerRecord& c = corners[i];
    Expect(c.x >= static_cast<int32_t>(edge) && c.y >= static_cast<int32_t>(edge) &&
               static_cast<int64_t>(c.x) + edge < width && static_cast<int64_t>(c.y) + edge < height,
           "corners before the misplaced one are inside the level");
  }

  for (size_t i = 0; i + kOrbHarrisRecordBytes <= size; i += kOrbHarrisRecordBytes) {
    const int64_t harris = UnpackOrbHarrisRecord(data + i);
    uint8_t back[kOrbHarrisRecordBytes];
    PackOrbHarrisRecord(harris, back);
    Expect(std::memcmp(back, data + i, kOrbHarrisRecordBytes) == 0, "Harris records round-trip");
  }
  for (size_t i = 0; i + kOrbDescribeRecordBytes <= size; i += kOrbDescribeRecordBytes) {
    try {
      const OrbDescribeRecord record = UnpackOrbDescribeRecord(data + i);
      Expect(record.angle_bin < kOrbRecordAngleBins, "angle bin below 64");
      uint8_t back[kOrbDescribeRecordBytes];
      PackOrbDescribeRecord(record, back);
      Expect(std::memcmp(back, data + i, kOrbDescribeRecordBytes) == 0, "accepted describe records round-trip");
    } catch (const covis::DeviceError&) {
    }
  }
  for (const uint32_t word : words) {
    const uint32_t index0 = OrbResizeCoefIndex0(word), weight1 = OrbResizeCoefWeight1(word);
    Expect(index0 <= 0xFFFF && weight1 <= 0x1FF, "coefficient fields in range");
    Expect(PackOrbResizeCoef(index0, weight1) == (word & 0x1FFFFFFu), "coefficient words round-trip");
  }
  return 0;
}
