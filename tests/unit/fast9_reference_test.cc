// label slow: the plain definition DetectFast9Reference against the fast path on all 170 real images.
#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/fast/fast9.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

TEST(Fast9ReferenceTest, EqualsFastPathOnAllRealImages) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(gray.empty()) << image.path;
    for (int t : {7, 20, 40}) EXPECT_EQ(DetectFast9(gray, {t}), DetectFast9Reference(gray, {t})) << image.name << " t=" << t;
  }
}

}  // namespace
}  // namespace covis
