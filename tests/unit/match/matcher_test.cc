#include "sw/match/matcher.h"

#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::match {
namespace {

using Knn = std::vector<std::vector<cv::DMatch>>;

void ExpectSameKnn(const Knn& expected, const Knn& actual, const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (size_t q = 0; q < expected.size(); ++q) {
    ASSERT_EQ(expected[q].size(), actual[q].size()) << what << " query " << q;
    for (size_t r = 0; r < expected[q].size(); ++r) {
      ASSERT_EQ(expected[q][r].queryIdx, actual[q][r].queryIdx) << what << " q " << q << " r " << r;
      ASSERT_EQ(expected[q][r].trainIdx, actual[q][r].trainIdx) << what << " q " << q << " r " << r;
      ASSERT_EQ(expected[q][r].imgIdx, actual[q][r].imgIdx) << what << " q " << q << " r " << r;
      ASSERT_EQ(expected[q][r].distance, actual[q][r].distance) << what << " q " << q << " r " << r;
    }
  }
}

// A board root without any UIO device: auto finds no matcher there, board is absent.
class NoBoard {
 public:
  NoBoard() {
    root_ = std::filesystem::temp_directory_path() / ("covis_no_board_" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(root_ / "sys" / "class" / "uio");
    std::filesystem::create_directories(root_ / "dev");
  }
  ~NoBoard() { std::filesystem::remove_all(root_); }
  accel::AccelOptions Accel(accel::Backend backend) const {
    accel::AccelOptions a;
    a.backend = backend;
    a.board.sysfs_root = (root_ / "sys").string();
    a.board.dev_root = (root_ / "dev").string();
    return a;
  }

 private:
  std::filesystem::path root_;
};

MatcherOptions Software(SoftwareSearch search, int norm = cv::NORM_HAMMING) {
  MatcherOptions o;
  o.accel.backend = accel::Backend::kOff;
  o.search = search;
  o.norm = norm;
  return o;
}

MatcherOptions OnBoard(const NoBoard& board, accel::Backend backend) {
  MatcherOptions o;
  o.accel = board.Accel(backend);
  o.accel.log = false;
  return o;
}

TEST(Matcher, DropInForBfMatcherThroughTheOpenCvInterface) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  const NoBoard board;
  for (const MatcherOptions& options : {OnBoard(board, accel::Backend::kAuto), Software(SoftwareSearch::kBf)}) {
    // Used only through the base class, as existing OpenCV code would.
    cv::Ptr<cv::DescriptorMatcher> ours = Matcher::Create(options);
    cv::Ptr<cv::DescriptorMatcher> theirs = cv::BFMatcher::create(cv::NORM_HAMMING);
    for (size_t i = 0; i < pairs.size(); i += 6) {
      const auto& p = pairs[i];
      Knn a, b;
      theirs->knnMatch(p.query, p.train, a, 2);
      ours->knnMatch(p.query, p.train, b, 2);
      ExpectSameKnn(a, b, p.name + " knnMatch(query, train)");
      std::vector<cv::DMatch> ma, mb;
      theirs->match(p.query, p.train, ma);
      ours->match(p.query, p.train, mb);
      ExpectSameKnn({ma}, {mb}, p.name + " match");
      // Stored train set: add + train + knnMatch(query).
      ours->clear();
      theirs->clear();
      ours->add(std::vector<cv::Mat>{p.train});
      theirs->add(std::vector<cv::Mat>{p.train});
      ours->train();
      theirs->train();
      Knn a3, b3;  // fresh vectors: cv::BFMatcher appends to a non-empty output
      theirs->knnMatch(p.query, a3, 3);
      ours->knnMatch(p.query, b3, 3);
      a = a3;
      b = b3;
      ExpectSameKnn(a, b, p.name + " knnMatch(query) k=3");
      ours->clear();
      theirs->clear();
    }
  }
}

TEST(Matcher, AutoResolvesToSoftwareWithoutAccelerator) {
  const NoBoard board;
  MatcherOptions o = OnBoard(board, accel::Backend::kAuto);
  o.accel.log = true;  // the one line that says so is part of the contract
  auto m = Matcher::Create(o);
  m->add(std::vector<cv::Mat>{test::RandomDescriptors(10, 32, 256, 1)});
  m->train();
  EXPECT_EQ(m->ActiveBackend(), "bf");
  Knn got;
  testing::internal::CaptureStderr();
  m->knnMatch(test::RandomDescriptors(5, 32, 256, 2), got, 2);
  m->knnMatch(test::RandomDescriptors(5, 32, 256, 3), got, 2);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(log, "covis: matcher ran in software (no UIO device 'match_accel' under " + o.accel.board.sysfs_root +
                     "/class/uio)\n");
  EXPECT_EQ(m->last_run().backend, "software");
  EXPECT_FALSE(m->last_run().ran_on_fabric());
  EXPECT_EQ(m->last_run().fabric_cycles, 0u);
  EXPECT_EQ(BackendName(m->options()), "auto");
}

TEST(Matcher, BoardAskedForAndAbsentIsADeviceError) {
  const NoBoard board;
  MatcherOptions o = OnBoard(board, accel::Backend::kBoard);
  const cv::Mat query = test::RandomDescriptors(20, 32, 256, 2), train = test::RandomDescriptors(30, 32, 256, 3);
  auto m = Matcher::Create(o);
  m->add(std::vector<cv::Mat>{train});
  Knn got;
  try {
    m->train();
    m->knnMatch(query, got, 2);
    FAIL() << "no DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("--accel board: no UIO device named 'match_accel'"), std::string::npos)
        << e.what();
  }
}

// auto without a matcher on a board: the software search asked for answers (FLANN here), as the help says.
TEST(Matcher, AutoWithoutABoardRunsTheSoftwareSearchAskedFor) {
  const NoBoard board;
  MatcherOptions o = OnBoard(board, accel::Backend::kAuto);
  o.search = SoftwareSearch::kFlann;
  auto m = Matcher::Create(o);
  EXPECT_TRUE(m->runs_flann());
  EXPECT_FALSE(m->accelerator());
  const cv::Mat query = test::RandomDescriptors(20, 32, 256, 2), train = test::RandomDescriptors(300, 32, 256, 3);
  m->add(std::vector<cv::Mat>{train});
  m->train();
  Knn got;
  m->knnMatch(query, got, 2);
  EXPECT_EQ(m->ActiveBackend(), "flann");
  o.search = SoftwareSearch::kBf;
  EXPECT_FALSE(Matcher::Create(o)->runs_flann());
}

TEST(Matcher, BoardAskedForAndAbsentSetToFallBackWarnsAndRunsInSoftware) {
  const NoBoard board;
  MatcherOptions o = OnBoard(board, accel::Backend::kBoard);
  o.accel.log = true;
  o.accel.on_fault = accel::OnFault::kFallBack;
  const cv::Mat query = test::RandomDescriptors(20, 32, 256, 2), train = test::RandomDescriptors(30, 32, 256, 3);
  auto m = Matcher::Create(o);
  m->add(std::vector<cv::Mat>{train});
  testing::internal::CaptureStderr();
  m->train();
  Knn got;
  m->knnMatch(query, got, 2);
  const std::string log = testing::internal::GetCapturedStderr();
  ExpectSameKnn(ToDMatches(GoldenKnn(Metric::kHamming, query, train, 2)), got, "board absent");
  EXPECT_NE(log.find("warning: matcher accelerator failed: --accel board: no UIO device named 'match_accel'"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("the matcher runs in software from now on"), std::string::npos) << log;
  EXPECT_EQ(m->ActiveBackend(), "bf");
  EXPECT_EQ(m->last_run().backend, "software");
  EXPECT_TRUE(m->accelerator()->Faulted("matcher"));
}

// The engine a Matcher is given serves it; a device fault inside it surfaces (the fallback to software is the
// accelerated engine's, not the Matcher's).
class FakeEngine final : public KnnEngine {
 public:
  explicit FakeEngine(bool fail) : fail_(fail) {}
  std::string Name() const override { return "board"; }
  void SetTrain(Metric metric, const DescriptorView& train) override {
    metric_ = metric;
    ++trains_;
    train_ = cv::Mat(train.rows, train.dims, CV_8UC1, const_cast<uint8_t*>(train.data), train.stride).clone();
  }
  KnnResult Search(const DescriptorView& query, int k) override {
    if (fail_) throw DeviceError("fake board: timeout waiting for done");
    ++searches_;
    return GoldenKnn(metric_, query, ViewOf(train_, "train"), k);
  }
  AccelRunStats LastRunStats() const override {
    AccelRunStats s;
    s.backend = "board";
    s.fabric_cycles = 1000 * searches_;
    s.clock_hz = 150e6;
    return s;
  }
  int trains() const { return trains_; }

 private:
  bool fail_;
  uint64_t searches_ = 0;
  int trains_ = 0;
  Metric metric_ = Metric::kHamming;
  cv::Mat train_;
};

TEST(Matcher, EngineOfTheCallerServesEveryTrainAndReportsItsRuns) {
  const cv::Mat query = test::RandomDescriptors(20, 32, 256, 2);
  const cv::Mat train = test::RandomDescriptors(30, 32, 256, 3);
  const Knn expected = ToDMatches(GoldenKnn(Metric::kHamming, query, train, 2));
  auto owned = std::make_unique<FakeEngine>(false);
  FakeEngine* engine = owned.get();
  auto m = Matcher::Create(Software(SoftwareSearch::kBf), std::move(owned));
  for (int round = 1; round <= 2; ++round) {
    m->clear();
    m->add(std::vector<cv::Mat>{train});
    m->train();
    EXPECT_EQ(m->ActiveBackend(), "board");
    Knn got;
    m->knnMatch(query, got, 2);
    ExpectSameKnn(expected, got, "round " + std::to_string(round));
    EXPECT_EQ(m->last_run().backend, "board");
    EXPECT_EQ(m->last_run().fabric_cycles, 1000u * round);
    EXPECT_TRUE(m->last_run().ran_on_fabric());
    EXPECT_EQ(engine->trains(), round);  // the same engine every time
  }
  auto failing = Matcher::Create(Software(SoftwareSearch::kBf), std::make_unique<FakeEngine>(true));
  failing->add(std::vector<cv::Mat>{train});
  Knn got;
  EXPECT_THROW(failing->knnMatch(query, got, 2), DeviceError);
  EXPECT_THROW(Matcher(Software(SoftwareSearch::kBf), std::unique_ptr<KnnEngine>()), InputError);
  EXPECT_THROW(Matcher(Software(SoftwareSearch::kFlann), std::make_unique<FakeEngine>(false)), InputError);
}

TEST(Matcher, OneAcceleratorForTheMatcherAndItsClones) {
  const NoBoard board;
  auto m = Matcher::Create(OnBoard(board, accel::Backend::kAuto));
  ASSERT_TRUE(m->accelerator());
  m->add(std::vector<cv::Mat>{test::RandomDescriptors(10, 32, 256, 1)});
  auto copy = m->clone();
  EXPECT_EQ(dynamic_cast<Matcher&>(*copy).accelerator(), m->accelerator());
  const auto shared = accel::Accelerator::Create(board.Accel(accel::Backend::kAuto));
  EXPECT_EQ(Matcher::Create(OnBoard(board, accel::Backend::kAuto), shared)->accelerator(), shared);
  // Software: no accelerator, even when one is offered.
  EXPECT_FALSE(Matcher::Create(Software(SoftwareSearch::kBf), shared)->accelerator());
  EXPECT_FALSE(Matcher::Create(Software(SoftwareSearch::kFlann))->accelerator());
}

TEST(Matcher, MultipleTrainImagesGiveImageIndices) {
  const cv::Mat query = test::RandomDescriptors(15, 32, 256, 4);
  const cv::Mat a = test::RandomDescriptors(7, 32, 256, 5);
  const cv::Mat b = test::RandomDescriptors(9, 32, 256, 6);
  cv::Mat all;
  cv::vconcat(a, b, all);
  auto m = Matcher::Create(Software(SoftwareSearch::kBf));
  m->add(std::vector<cv::Mat>{a, b});
  Knn got;
  m->knnMatch(query, got, 4);
  const Knn flat = ToDMatches(GoldenKnn(Metric::kHamming, query, all, 4));
  ASSERT_EQ(got.size(), flat.size());
  for (size_t q = 0; q < got.size(); ++q) {
    ASSERT_EQ(got[q].size(), flat[q].size());
    for (size_t r = 0; r < got[q].size(); ++r) {
      const int global = got[q][r].imgIdx == 0 ? got[q][r].trainIdx : got[q][r].trainIdx + a.rows;
      EXPECT_EQ(global, flat[q][r].trainIdx);
      EXPECT_EQ(got[q][r].imgIdx, flat[q][r].trainIdx < a.rows ? 0 : 1);
    }
  }
}

TEST(Matcher, FloatDescriptorsAreQuantisedAndReportedInFloatUnits) {
  cv::Mat query(40, 352, CV_32FC1), train(60, 352, CV_32FC1);
  cv::randu(query, 0.0f, 0.2f);
  cv::randu(train, 0.0f, 0.2f);
  MatcherOptions o = Software(SoftwareSearch::kBf, cv::NORM_L2SQR);
  auto m = Matcher::Create(o);
  Knn got;
  m->knnMatch(query, train, got, 2);
  const cv::Mat qq = QuantizeU8(query, o.quantize), qt = QuantizeU8(train, o.quantize);
  const KnnResult exact = GoldenKnn(Metric::kSquaredL2U8, qq, qt, 2);
  const Knn ref = FloatReferenceKnn(query, train, 1);
  int same_top1 = 0;
  for (int q = 0; q < query.rows; ++q) {
    ASSERT_EQ(got[q][0].trainIdx, exact.At(q, 0).train);
    EXPECT_FLOAT_EQ(got[q][0].distance, static_cast<float>(exact.At(q, 0).distance / (o.quantize.scale * o.quantize.scale)));
    EXPECT_NEAR(got[q][0].distance, cv::norm(query.row(q), train.row(got[q][0].trainIdx), cv::NORM_L2SQR), 0.02);
    same_top1 += got[q][0].trainIdx == ref[q][0].trainIdx;
  }
  EXPECT_GE(same_top1, query.rows * 9 / 10);  // random data: quantisation may swap near-equal neighbours
  o.norm = cv::NORM_L2;
  auto m2 = Matcher::Create(o);
  Knn got2;
  m2->knnMatch(query, train, got2, 1);
  EXPECT_FLOAT_EQ(got2[0][0].distance * got2[0][0].distance, got[0][0].distance);
  cv::Mat nan_query = query.clone();
  nan_query.at<float>(3, 4) = NAN;
  EXPECT_THROW(m->knnMatch(nan_query, train, got, 1), InputError);
}

TEST(Matcher, FlannBackendGivesPlausibleMatches) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  const auto& p = pairs.front();
  auto m = Matcher::Create(Software(SoftwareSearch::kFlann));
  Knn got;
  m->knnMatch(p.query, p.train, got, 2);
  ASSERT_EQ(got.size(), static_cast<size_t>(p.query.rows));
  const KnnResult exact = GoldenKnn(Metric::kHamming, p.query, p.train, 1);
  int equal = 0;
  for (size_t q = 0; q < got.size(); ++q) {
    for (const cv::DMatch& d : got[q]) {
      ASSERT_GE(d.trainIdx, 0);
      ASSERT_LT(d.trainIdx, p.train.rows);
      // FLANN's distance must be the true Hamming distance of the pair it names.
      ASSERT_EQ(d.distance, cv::norm(p.query.row(q), p.train.row(d.trainIdx), cv::NORM_HAMMING));
    }
    if (!got[q].empty()) equal += got[q][0].distance == static_cast<float>(exact.At(q, 0).distance);
  }
  // LSH is approximate; it must still find the exact nearest distance for a clear majority.
  EXPECT_GT(equal, p.query.rows / 2);
  EXPECT_THROW(m->KnnSearch(p.query, 1), InputError);

  cv::Mat fq(30, 16, CV_32FC1), ft(50, 16, CV_32FC1);
  cv::randu(fq, 0.0f, 1.0f);
  cv::randu(ft, 0.0f, 1.0f);
  MatcherOptions o = Software(SoftwareSearch::kFlann, cv::NORM_L2SQR);
  o.flann.checks = -1;  // unlimited checks on one tree: the kd-tree search is exact
  o.flann.kdtree_trees = 1;
  auto kd = Matcher::Create(o);
  kd->knnMatch(fq, ft, got, 1);
  const Knn ref = FloatReferenceKnn(fq, ft, 1);
  for (int q = 0; q < fq.rows; ++q) {
    EXPECT_EQ(got[q][0].trainIdx, ref[q][0].trainIdx);
    EXPECT_NEAR(got[q][0].distance, ref[q][0].distance, 1e-4);
  }
}

TEST(Matcher, ClearErrorsForBadUse) {
  auto m = Matcher::Create(Software(SoftwareSearch::kBf));
  const cv::Mat desc = test::RandomDescriptors(5, 32, 256, 7);
  Knn got;
  std::vector<std::vector<cv::DMatch>> radius;
  EXPECT_THROW(m->radiusMatch(desc, desc, radius, 10.0f), InputError);
  EXPECT_THROW(m->knnMatch(cv::Mat(5, 32, CV_32FC1, cv::Scalar(0)), desc, got, 1), InputError);
  EXPECT_THROW(m->knnMatch(desc, test::RandomDescriptors(5, 16, 256, 8), got, 1), InputError);
  EXPECT_THROW(m->knnMatch(desc, desc, got, 5), InputError);
  const cv::Mat mask = cv::Mat::ones(5, 5, CV_8UC1);
  EXPECT_THROW(m->knnMatch(desc, desc, got, 1, mask), InputError);
  MatcherOptions bad;
  bad.norm = cv::NORM_L1;
  EXPECT_THROW(Matcher::Create(bad), InputError);
  bad = MatcherOptions{};
  bad.max_k = 0;
  EXPECT_THROW(Matcher::Create(bad), InputError);
  bad = MatcherOptions{};
  bad.accel.timeout = std::chrono::microseconds(0);
  EXPECT_THROW(Matcher::Create(bad), InputError);
  EXPECT_THROW(ParseSoftwareSearch("gpu"), InputError);
  EXPECT_EQ(ParseSoftwareSearch("flann"), SoftwareSearch::kFlann);
  EXPECT_EQ(BackendName(Software(SoftwareSearch::kFlann)), "flann");
  // Empty sets follow cv::BFMatcher: no train or no query gives an empty result.
  m->knnMatch(desc, got, 2);
  EXPECT_TRUE(got.empty());
  m->add(std::vector<cv::Mat>{desc});
  m->knnMatch(cv::Mat(), got, 2);
  EXPECT_TRUE(got.empty());
  // clone keeps the train set unless asked not to.
  auto copy = m->clone();
  copy->knnMatch(desc, got, 1);
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[2][0].trainIdx, 2);
  EXPECT_TRUE(m->clone(true)->empty());
}

}  // namespace
}  // namespace covis::match
