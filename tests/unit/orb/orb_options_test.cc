#include "sw/orb/orb_options.h"

#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis {
namespace {

TEST(OrbOptionsTest, LevelBudgetsMatchCvOrbFormula) {
  OrbOptions o;
  o.nfeatures = 500;
  EXPECT_EQ(OrbLevelBudgets(o), (std::vector<int>{109, 90, 75, 63, 52, 44, 36, 31}));
  o.nfeatures = 1000;
  EXPECT_EQ(OrbLevelBudgets(o), (std::vector<int>{217, 181, 151, 126, 105, 87, 73, 60}));
  o.nlevels = 1;
  EXPECT_EQ(OrbLevelBudgets(o), (std::vector<int>{1000}));
  for (int n : {1, 7, 499, 2000, 5000}) {
    o.nfeatures = n;
    o.nlevels = 8;
    int sum = 0;
    for (int b : OrbLevelBudgets(o)) {
      EXPECT_GE(b, 0);
      sum += b;
    }
    EXPECT_GE(sum, n) << "the budgets must cover nfeatures";
  }
}

TEST(OrbOptionsTest, LevelSizesMatchCvOrb) {
  const auto sizes = OrbLevelSizes({640, 480}, OrbOptions{});
  const std::vector<cv::Size> expected = {{640, 480}, {533, 400}, {444, 333}, {370, 278},
                                          {309, 231}, {257, 193}, {214, 161}, {179, 134}};
  EXPECT_EQ(sizes, expected);
}

TEST(OrbOptionsTest, CheckRejectsUnsupported) {
  EXPECT_NO_THROW(OrbOptions{}.Check());
  auto bad = [](auto edit) {
    OrbOptions o;
    edit(o);
    EXPECT_THROW(o.Check(), InputError);
  };
  bad([](OrbOptions& o) { o.nfeatures = 0; });
  bad([](OrbOptions& o) { o.scale_factor = 1.5f; });
  bad([](OrbOptions& o) { o.scale_factor = std::nextafter(1.2f, 2.f); });
  bad([](OrbOptions& o) { o.nlevels = 9; });
  bad([](OrbOptions& o) { o.nlevels = 0; });
  bad([](OrbOptions& o) { o.edge_threshold = 17; });
  bad([](OrbOptions& o) { o.first_level = 1; });
  bad([](OrbOptions& o) { o.wta_k = 3; });
  bad([](OrbOptions& o) { o.patch_size = 25; });
  bad([](OrbOptions& o) { o.fast_threshold = 256; });
  bad([](OrbOptions& o) { o.fast_threshold = -1; });
}

TEST(OrbOptionsTest, AcceleratorOptionsAreCheckedToo) {
  OrbOptions o;
  EXPECT_EQ(o.accel.backend, accel::Backend::kAuto);
  EXPECT_NO_THROW(o.Check());
  o.accel.timeout = std::chrono::microseconds(0);
  EXPECT_THROW(o.Check(), InputError);
  o = OrbOptions{};
  o.accel.board.sysfs_root.clear();
  EXPECT_THROW(o.Check(), InputError);
  o.accel.backend = accel::Backend::kOff;  // software: the board's settings do not matter
  EXPECT_NO_THROW(o.Check());
}

}  // namespace
}  // namespace covis
