// CosimMatcher against a "board" engine of this test: the exact bf engine behind a fake device that can be told to
// corrupt one result or to claim it ran in software, so the check is shown to catch both.
#include "sw/cosim/cosim_matcher.h"

#include <random>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "sw/match/bf_engine.h"

namespace covis::pipeline {
namespace {

struct FakeBoard {
  static inline bool corrupt = false;
  static inline bool claim_software = false;
};

class FakeBoardEngine final : public match::KnnEngine {
 public:
  std::string Name() const override { return "board"; }
  void SetTrain(match::Metric m, const match::DescriptorView& t) override { inner_->SetTrain(m, t); }
  match::KnnResult Search(const match::DescriptorView& q, int k) override {
    match::KnnResult r = inner_->Search(q, k);
    if (FakeBoard::corrupt && r.queries > 3) r.At(3, 0).distance += 1;
    return r;
  }
  AccelRunStats LastRunStats() const override {
    AccelRunStats s;
    s.backend = FakeBoard::claim_software ? "software" : "board";
    s.fabric_cycles = 1234;
    s.clock_hz = 150e6;
    return s;
  }

 private:
  std::unique_ptr<match::KnnEngine> inner_ = match::CreateBfEngine();
};

cv::Mat RandomDescriptors(int rows, uint32_t seed) {
  cv::Mat m(rows, 32, CV_8UC1);
  std::mt19937 rng(seed);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 32; ++c) m.at<uint8_t>(r, c) = static_cast<uint8_t>(rng());
  return m;
}

match::MatcherOptions BoardOptions() {
  match::MatcherOptions o;
  o.accel.backend = accel::Backend::kBoard;
  return o;
}

// The checked side: a Matcher on the fake board.
CosimMatcher OnFakeBoard() {
  return CosimMatcher(BoardOptions(), [] {
    return match::Matcher::Create(BoardOptions(), std::make_unique<FakeBoardEngine>());
  });
}

TEST(CosimMatcherTest, EqualResultsPassAndAreCounted) {
  FakeBoard::corrupt = FakeBoard::claim_software = false;
  CosimMatcher m = OnFakeBoard();
  m.add(std::vector<cv::Mat>{RandomDescriptors(300, 1)});
  std::vector<std::vector<cv::DMatch>> knn;
  m.knnMatch(RandomDescriptors(120, 2), knn, 4);
  ASSERT_EQ(knn.size(), 120u);
  EXPECT_EQ(knn[0].size(), 4u);
  EXPECT_EQ(m.totals().calls, 1);
  EXPECT_EQ(m.totals().items, 480u);
  EXPECT_EQ(m.totals().fabric_cycles, 1234u);
  EXPECT_EQ(m.last_run().backend, "board");
  // Same content through a clone (the VO may clone its matcher).
  cv::Ptr<cv::DescriptorMatcher> copy = m.clone();
  std::vector<std::vector<cv::DMatch>> again;
  copy->knnMatch(RandomDescriptors(120, 2), again, 4);
  EXPECT_EQ(CompareKnn(again, knn), "");
}

TEST(CosimMatcherTest, CorruptedHardwareResultThrows) {
  FakeBoard::corrupt = true;
  FakeBoard::claim_software = false;
  CosimMatcher m = OnFakeBoard();
  m.add(std::vector<cv::Mat>{RandomDescriptors(200, 3)});
  std::vector<std::vector<cv::DMatch>> knn;
  try {
    m.knnMatch(RandomDescriptors(50, 4), knn, 2);
    FAIL() << "no mismatch reported";
  } catch (const CosimMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("query 3, neighbour 0"), std::string::npos) << e.what();
  }
  FakeBoard::corrupt = false;
}

TEST(CosimMatcherTest, SoftwareRunIsRefused) {
  FakeBoard::corrupt = false;
  FakeBoard::claim_software = true;
  CosimMatcher m = OnFakeBoard();
  m.add(std::vector<cv::Mat>{RandomDescriptors(64, 5)});
  std::vector<std::vector<cv::DMatch>> knn;
  EXPECT_THROW(m.knnMatch(RandomDescriptors(10, 6), knn, 2), CosimMismatch);
  FakeBoard::claim_software = false;
}

TEST(CosimMatcherTest, SoftwareBackendIsRejected) {
  match::MatcherOptions o;
  o.accel.backend = accel::Backend::kOff;
  EXPECT_THROW(CosimMatcher{o}, InputError);
  o.accel.backend = accel::Backend::kAuto;  // may resolve to software: nothing to check then
  EXPECT_THROW(CosimMatcher{o}, InputError);
}

TEST(CosimMatcherTest, CompareKnnNamesTheFirstDifference) {
  std::vector<std::vector<cv::DMatch>> a = {{cv::DMatch(0, 5, 0, 10.f), cv::DMatch(0, 6, 0, 12.f)}, {cv::DMatch(1, 2, 0, 3.f)}};
  EXPECT_EQ(CompareKnn(a, a), "");
  auto b = a;
  b[0][1].trainIdx = 7;
  EXPECT_NE(CompareKnn(b, a).find("query 0, neighbour 1"), std::string::npos);
  b = a;
  b[1][0].imgIdx = 1;
  EXPECT_NE(CompareKnn(b, a).find("query 1, neighbour 0"), std::string::npos);
  b = a;
  b[1].pop_back();
  EXPECT_NE(CompareKnn(b, a).find("0 neighbours"), std::string::npos);
  b = a;
  b.pop_back();
  EXPECT_NE(CompareKnn(b, a).find("1 query rows"), std::string::npos);
}

}  // namespace
}  // namespace covis::pipeline
