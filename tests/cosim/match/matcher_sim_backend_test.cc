// covis::Matcher with --accel sim: the matcher driver on the PL twin behind cv::DescriptorMatcher, through the
// Matcher's accelerated engine (sw/match/match_accel_engine.h).
#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/match/matcher.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::match {
namespace {

TEST(MatcherSimBackend, KnnMatchEqualsBfMatcherOnRealOrb) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  const test::DescriptorPair& p = pairs.front();  // graf1-graf2
  MatcherOptions options;
  options.accel.backend = accel::Backend::kSim;
  cv::Ptr<Matcher> sim = Matcher::Create(options);
  sim->add(std::vector<cv::Mat>{p.train});
  sim->train();
  EXPECT_EQ(sim->ActiveBackend(), "sim");
  std::vector<std::vector<cv::DMatch>> got, want;
  sim->knnMatch(p.query, got, 2);
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(p.query, p.train, want, 2);
  // Fabric cost of that knnMatch, read through the Matcher as the pipelines do.
  const AccelRunStats& run = sim->last_run();
  EXPECT_EQ(run.backend, "sim");
  EXPECT_TRUE(run.ran_on_fabric());
  EXPECT_GT(run.fabric_cycles, static_cast<uint64_t>(p.train.rows));  // at least one cycle per train row loaded
  EXPECT_EQ(run.clock_hz, 150e6);
  ASSERT_EQ(run.phases.size(), 1u);
  EXPECT_LE(run.phases[0].second, run.fabric_cycles);  // the IP's own count excludes register traffic
  ASSERT_EQ(got.size(), want.size());
  for (size_t q = 0; q < got.size(); ++q) {
    ASSERT_EQ(got[q].size(), want[q].size()) << q;
    for (size_t r = 0; r < got[q].size(); ++r) {
      EXPECT_EQ(got[q][r].trainIdx, want[q][r].trainIdx) << q;
      EXPECT_EQ(got[q][r].distance, want[q][r].distance) << q;
    }
  }
}

}  // namespace
}  // namespace covis::match
