// The matcher accelerator that covis::Matcher's registered "sim" engines share (drivers/match/match_accelerator.h):
// one twin and one log line for any number of train() calls, bit-exact results on every one, a new accelerator
// when the installed options change, and a fault that moves every engine sharing it to software with one warning.
#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>

#include "drivers/accel/accel.h"
#include "drivers/match/match_accelerator.h"
#include "sw/match/matcher.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::drivers {
namespace {

using namespace std::chrono_literals;

AccelOptions Sim(bool log) {
  AccelOptions o;
  o.backend = AccelBackend::kSim;
  o.sim.twin.top = "match";
  o.sim.twin.ddr.size_bytes = 16 << 20;
  o.timeout = 1ms;  // fabric time; 300 x 400 Hamming 2-NN needs about 0.03 ms at 150 MHz
  o.log = log;
  return o;
}

// What the registered factory passes to ProcessMatchAccelerator for these installed defaults.
AccelOptions AsRegistered(AccelOptions o) {
  o.backend = AccelBackend::kSim;
  o.sim.twin.top = "match";
  return o;
}

cv::Ptr<match::Matcher> SimMatcher() {
  match::MatcherOptions m;
  m.backend = match::MatcherBackend::kSim;
  return match::Matcher::Create(m);
}

// k-NN through the Matcher against cv::BFMatcher, which is the contract of covis::Matcher.
void ExpectBfResult(match::Matcher& matcher, const cv::Mat& query, const cv::Mat& train) {
  matcher.clear();
  matcher.add(std::vector<cv::Mat>{train});
  std::vector<std::vector<cv::DMatch>> got, want;
  matcher.knnMatch(query, got, 2);
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(query, train, want, 2);
  ASSERT_EQ(got.size(), want.size());
  for (size_t q = 0; q < got.size(); ++q) {
    ASSERT_EQ(got[q].size(), want[q].size()) << q;
    for (size_t r = 0; r < got[q].size(); ++r) {
      EXPECT_EQ(got[q][r].trainIdx, want[q][r].trainIdx) << q;
      EXPECT_EQ(got[q][r].distance, want[q][r].distance) << q;
    }
  }
}

TEST(MatchAccelerator, RegisteredEnginesShareOneTwinAndLogOnce) {
  SetDefaultAccelOptions(Sim(true));
  const int made_before = ProcessMatchAcceleratorsMade();
  cv::Ptr<match::Matcher> a = SimMatcher(), b = SimMatcher();
  testing::internal::CaptureStderr();
  // Each clear/add/knnMatch is a train(): a new engine from the registry every time.
  for (unsigned i = 0; i < 4; ++i) {
    const cv::Mat q = test::RandomDescriptors(300, 32, 256, 10 + i), t = test::RandomDescriptors(400, 32, 256, 20 + i);
    ExpectBfResult(*a, q, t);
    EXPECT_EQ(a->last_run().backend, "sim");
    ExpectBfResult(*b, t, q);
    EXPECT_EQ(b->last_run().backend, "sim");
    EXPECT_GT(b->last_run().fabric_cycles, 0u);
  }
  const std::string log = testing::internal::GetCapturedStderr();
  const int made = ProcessMatchAcceleratorsMade() - made_before;
  EXPECT_LE(made, 1) << "eight train() calls must not build more than one twin";
  // The line comes with the accelerator's first search: once if this test made it, never if an earlier one did.
  const std::string line = "matcher ran on the sim accelerator";
  const size_t first = log.find(line);
  EXPECT_EQ(first != std::string::npos, made == 1) << log;
  if (first != std::string::npos) {
    EXPECT_EQ(log.find(line, first + 1), std::string::npos) << log;
  }
  SetDefaultAccelOptions(AccelOptions{});
}

TEST(MatchAccelerator, OtherInstalledOptionsGiveANewAccelerator) {
  SetDefaultAccelOptions(Sim(false));
  const std::shared_ptr<MatchAccelerator> first = ProcessMatchAccelerator(AsRegistered(DefaultAccelOptions()));
  EXPECT_EQ(ProcessMatchAccelerator(AsRegistered(DefaultAccelOptions())), first);
  AccelOptions stalls = Sim(false);
  stalls.sim.twin.ddr.SetAllStalls(0.3, 7);  // a different twin: back-pressure on the HP port
  SetDefaultAccelOptions(stalls);
  const int made = ProcessMatchAcceleratorsMade();
  cv::Ptr<match::Matcher> m = SimMatcher();
  ExpectBfResult(*m, test::RandomDescriptors(100, 32, 4, 1), test::RandomDescriptors(150, 32, 4, 2));
  EXPECT_EQ(m->last_run().backend, "sim");
  EXPECT_EQ(ProcessMatchAcceleratorsMade(), made + 1);
  const std::shared_ptr<MatchAccelerator> second = ProcessMatchAccelerator(AsRegistered(DefaultAccelOptions()));
  EXPECT_NE(second, first);
  EXPECT_EQ(second->options().sim.twin.ddr.stall_r, 0.3);
  EXPECT_EQ(first->Name(), "sim");  // whoever still holds the old one can use it
  SetDefaultAccelOptions(AccelOptions{});
}

TEST(MatchAccelerator, AFaultMovesEverySharingEngineToSoftwareWithOneWarning) {
  SetDefaultAccelOptions(Sim(true));
  const std::shared_ptr<MatchAccelerator> shared = ProcessMatchAccelerator(AsRegistered(DefaultAccelOptions()));
  ASSERT_EQ(shared->Name(), "sim") << shared->fault();
  cv::Ptr<match::Matcher> a = SimMatcher(), b = SimMatcher();
  const cv::Mat q = test::RandomDescriptors(200, 32, 256, 3), t = test::RandomDescriptors(300, 32, 256, 4);
  ExpectBfResult(*a, q, t);
  ASSERT_EQ(a->last_run().backend, "sim");
  dynamic_cast<SimPlatform&>(*shared->platform()).twin().ddr().faults().hang_reads = true;
  testing::internal::CaptureStderr();
  ExpectBfResult(*a, q, t);  // times out in the twin, answers from software
  EXPECT_EQ(a->last_run().backend, "software");
  ExpectBfResult(*b, t, q);  // another Matcher: software straight away, no second warning
  EXPECT_EQ(b->last_run().backend, "software");
  const std::string log = testing::internal::GetCapturedStderr();
  const std::string warning = "warning: matcher accelerator failed";
  const size_t first = log.find(warning);
  ASSERT_NE(first, std::string::npos) << log;
  EXPECT_NE(log.find("did not complete within", first), std::string::npos) << log;
  EXPECT_EQ(log.find(warning, first + 1), std::string::npos) << log;
  EXPECT_EQ(log.find("matcher ran in software"), std::string::npos) << log;
  EXPECT_EQ(shared->Name(), "software");
  EXPECT_FALSE(shared->fault().empty());
  // The faulted accelerator stays the process's one for these options: no new twin behind the user's back.
  EXPECT_EQ(ProcessMatchAccelerator(AsRegistered(DefaultAccelOptions())), shared);
  SetDefaultAccelOptions(AccelOptions{});
}

}  // namespace
}  // namespace covis::drivers
