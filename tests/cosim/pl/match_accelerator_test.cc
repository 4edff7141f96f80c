// The matcher on one accelerator shared by several engines (sw/accel/accelerator.h): one twin for any number of
// Matchers and train() calls, bit-exact results on every one, train sets that never mix up on the one IP, other
// options that give a twin of their own, and a fault that moves every engine sharing it to software with one
// warning.
#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>

#include "sim/device/sim_platform.h"
#include "sw/accel/accelerator.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"
#include "sw/match/matcher.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::match {
namespace {

using namespace std::chrono_literals;

accel::AccelOptions Sim(bool log) {
  accel::AccelOptions o;
  o.backend = accel::Backend::kSim;
  o.sim.twin.ddr.size_bytes = 16 << 20;
  o.timeout = 1ms;  // fabric time; 300 x 400 Hamming 2-NN needs about 0.03 ms at 150 MHz
  o.log = log;
  return o;
}

// The same, falling back after a fault (what --accel auto does on a board) so that the fault handling shows.
accel::AccelOptions SimFallingBack(bool log) {
  accel::AccelOptions o = Sim(log);
  o.on_fault = accel::OnFault::kFallBack;
  return o;
}

cv::Ptr<Matcher> SimMatcher(const std::shared_ptr<accel::Accelerator>& accelerator) {
  MatcherOptions m;
  m.accel = accelerator->options();
  return Matcher::Create(m, accelerator);
}

sim::SimPlatform& TwinOf(const accel::Accelerator& accelerator) {
  return dynamic_cast<sim::SimPlatform&>(*accelerator.OpenedPlatform(MatcherSite()));
}

DescriptorView View(const cv::Mat& m) { return DescriptorView{m.data, m.rows, m.cols, m.step[0]}; }

// k-NN through the Matcher against cv::BFMatcher, which is the contract of covis::Matcher.
void ExpectBfResult(Matcher& matcher, const cv::Mat& query, const cv::Mat& train) {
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

TEST(MatchAccelerator, MatchersOnOneAcceleratorShareOneTwinAndLogOnceEach) {
  const auto accelerator = accel::Accelerator::Create(Sim(true));
  cv::Ptr<Matcher> a = SimMatcher(accelerator), b = SimMatcher(accelerator);
  testing::internal::CaptureStderr();
  // Each clear/add/knnMatch is a train() of the Matcher's one engine.
  const sim::SimPlatform* twin = nullptr;
  for (unsigned i = 0; i < 4; ++i) {
    const cv::Mat q = test::RandomDescriptors(300, 32, 256, 10 + i), t = test::RandomDescriptors(400, 32, 256, 20 + i);
    ExpectBfResult(*a, q, t);
    EXPECT_EQ(a->last_run().backend, "sim");
    ExpectBfResult(*b, t, q);
    EXPECT_EQ(b->last_run().backend, "sim");
    EXPECT_GT(b->last_run().fabric_cycles, 0u);
    if (!twin) twin = &TwinOf(*accelerator);
    EXPECT_EQ(&TwinOf(*accelerator), twin) << "eight train() calls must not build a second twin";
  }
  const std::string log = testing::internal::GetCapturedStderr();
  // One line per engine, with its first search.
  const std::string line = "matcher ran on the sim accelerator";
  const size_t first = log.find(line);
  ASSERT_NE(first, std::string::npos) << log;
  const size_t second = log.find(line, first + 1);
  ASSERT_NE(second, std::string::npos) << log;
  EXPECT_EQ(log.find(line, second + 1), std::string::npos) << log;
  EXPECT_EQ(accelerator->FaultCount("matcher"), 0);
}

// Two engines on one platform drive the same IP: one's search replaces the train set the other left on chip, and
// neither may search the other's.
TEST(MatchAccelerator, TwoEnginesOnOneAcceleratorShareOnePlatformAndOneFaultState) {
  const auto accelerator = accel::Accelerator::Create(SimFallingBack(false));
  MatchAccelEngine a(accelerator), b(accelerator);
  const cv::Mat q = test::RandomDescriptors(50, 32, 256, 1);
  const cv::Mat ta = test::RandomDescriptors(80, 32, 256, 2), tb = test::RandomDescriptors(80, 32, 256, 3);
  a.SetTrain(Metric::kHamming, View(ta));
  b.SetTrain(Metric::kHamming, View(tb));
  EXPECT_EQ(a.Search(View(q), 2), GoldenKnn(Metric::kHamming, q, ta, 2));
  EXPECT_EQ(a.Search(View(q), 2), GoldenKnn(Metric::kHamming, q, ta, 2));
  EXPECT_EQ(a.last_driver_run().train_uploads, 0);  // its own train set was still on chip
  EXPECT_EQ(b.Search(View(q), 2), GoldenKnn(Metric::kHamming, q, tb, 2));
  EXPECT_EQ(b.last_driver_run().train_uploads, 1);
  EXPECT_EQ(a.Search(View(q), 2), GoldenKnn(Metric::kHamming, q, ta, 2));
  EXPECT_EQ(a.last_driver_run().train_uploads, 1) << "b's train set replaced a's on chip";
  EXPECT_EQ(a.fallback().last_backend(), "sim");
  EXPECT_EQ(b.fallback().last_backend(), "sim");
  EXPECT_EQ(accelerator->OpenedPlatform(MatcherSite()), &TwinOf(*accelerator));

  // A fault of one is the fault of both.
  TwinOf(*accelerator).twin().ddr().faults().hang_reads = true;
  EXPECT_EQ(a.Search(View(q), 2), GoldenKnn(Metric::kHamming, q, ta, 2));
  EXPECT_EQ(a.fallback().last_backend(), "software");
  EXPECT_TRUE(accelerator->Faulted("matcher"));
  const uint64_t cycles = TwinOf(*accelerator).Counters()->cycles;
  EXPECT_EQ(b.Search(View(q), 2), GoldenKnn(Metric::kHamming, q, tb, 2));
  EXPECT_EQ(b.fallback().last_backend(), "software");
  EXPECT_EQ(b.fallback().software_reason(), "accelerator failed");
  EXPECT_EQ(TwinOf(*accelerator).Counters()->cycles, cycles) << "b must not touch the faulted fabric";
  EXPECT_EQ(accelerator->FaultCount("matcher"), 1);
}

TEST(MatchAccelerator, OtherOptionsGiveAnAcceleratorOfTheirOwn) {
  const auto plain = accel::Accelerator::Create(Sim(false));
  accel::AccelOptions stalls = Sim(false);
  stalls.sim.twin.ddr.SetAllStalls(0.3, 7);  // a different twin: back-pressure on the HP port
  const auto pressured = accel::Accelerator::Create(stalls);
  cv::Ptr<Matcher> m = SimMatcher(plain), n = SimMatcher(pressured);
  const cv::Mat q = test::RandomDescriptors(100, 32, 4, 1), t = test::RandomDescriptors(150, 32, 4, 2);
  ExpectBfResult(*m, q, t);
  ExpectBfResult(*n, q, t);
  EXPECT_EQ(m->last_run().backend, "sim");
  EXPECT_EQ(n->last_run().backend, "sim");
  EXPECT_NE(&TwinOf(*plain), &TwinOf(*pressured));
  EXPECT_EQ(n->accelerator()->options().sim.twin.ddr.stall_r, 0.3);
  EXPECT_GT(n->last_run().fabric_cycles, m->last_run().fabric_cycles);  // the stalls cost clocks
}

TEST(MatchAccelerator, AFaultMovesEverySharingEngineToSoftwareWithOneWarning) {
  const auto accelerator = accel::Accelerator::Create(SimFallingBack(true));
  cv::Ptr<Matcher> a = SimMatcher(accelerator), b = SimMatcher(accelerator);
  const cv::Mat q = test::RandomDescriptors(200, 32, 256, 3), t = test::RandomDescriptors(300, 32, 256, 4);
  testing::internal::CaptureStderr();
  ExpectBfResult(*a, q, t);
  ASSERT_EQ(a->last_run().backend, "sim");
  TwinOf(*accelerator).twin().ddr().faults().hang_reads = true;
  ExpectBfResult(*a, q, t);  // times out in the twin, answers from software
  EXPECT_EQ(a->last_run().backend, "software");
  EXPECT_EQ(a->ActiveBackend(), "bf");
  ExpectBfResult(*b, t, q);  // another Matcher: software straight away, no second warning
  EXPECT_EQ(b->last_run().backend, "software");
  const std::string log = testing::internal::GetCapturedStderr();
  const std::string warning = "warning: matcher accelerator failed";
  const size_t first = log.find(warning);
  ASSERT_NE(first, std::string::npos) << log;
  EXPECT_NE(log.find("did not complete within", first), std::string::npos) << log;
  EXPECT_EQ(log.find(warning, first + 1), std::string::npos) << log;
  EXPECT_NE(log.find("matcher ran in software (accelerator failed)"), std::string::npos) << log;
  EXPECT_EQ(accelerator->FaultCount("matcher"), 1);
  // A new Matcher on the faulted accelerator does not try the fabric again.
  cv::Ptr<Matcher> c = SimMatcher(accelerator);
  ExpectBfResult(*c, q, t);
  EXPECT_EQ(c->last_run().backend, "software");
}

}  // namespace
}  // namespace covis::match
