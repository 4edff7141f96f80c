#include "sw/sfm/stage_timing.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace covis::sfm {
namespace {

TEST(StageTiming, MeansPerFrameAndPlaceholderMarksAcceleratedStagesNotAvailable) {
  StageTimer timer;
  timer.Add(Stage::kDetection, 0.010);
  timer.Add(Stage::kPnp, 0.002);
  timer.EndFrame(0.014, 0.02);
  timer.Add(Stage::kDetection, 0.030);
  timer.EndFrame(0.034, 0.04);
  const auto table = timer.Table();
  ASSERT_EQ(table.size(), static_cast<size_t>(kStageCount));
  EXPECT_DOUBLE_EQ(table[0].mean_seconds, 0.020);
  EXPECT_DOUBLE_EQ(table[static_cast<int>(Stage::kPnp)].mean_seconds, 0.001);
  EXPECT_DOUBLE_EQ(timer.MeanTotal(), 0.024);
  const StageTable sw = timer.HostTable("software");
  const StageTable acc = AcceleratedPlaceholder(sw);
  EXPECT_EQ(acc.stages[0].kind, TimeKind::kNotAvailable);
  EXPECT_EQ(acc.stages[1].kind, TimeKind::kNotAvailable);
  EXPECT_EQ(acc.stages[2].kind, TimeKind::kHostCpu);
  // The other stages and the bookkeeping between them: the total less detection and matching.
  EXPECT_NEAR(acc.total_seconds, 0.004, 1e-12);

  const auto dir = std::filesystem::temp_directory_path();
  WriteStagesCsv(dir / "covis_stages.csv", {sw, acc});
  WriteStagesJson(dir / "covis_stages.json", {sw, acc}, "\"x\": 1");
  DrawStagesChart(dir / "covis_stages.png", {sw, acc}, "test");
  std::ifstream csv(dir / "covis_stages.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_NE(text.str().find("software,detection,host-cpu,20.000"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("accelerated,matching,n/a,n/a,,no accelerator"), std::string::npos) << text.str();
  EXPECT_FALSE(cv::imread((dir / "covis_stages.png").string()).empty());
  EXPECT_NE(FormatStageTables({sw, acc}).find("accelerated matching: no accelerator"), std::string::npos)
      << FormatStageTables({sw, acc});
}

}  // namespace
}  // namespace covis::sfm
