#include "tests/cosim/sfm/sfm_accel_compare.h"

#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

namespace covis::sfm::test {
namespace fs = std::filesystem;

namespace {

RunOptions Options(const std::string& data, int max_frames, const fs::path& out, FrontEndBackend backend) {
  RunOptions o;
  o.data = data;
  o.max_frames = max_frames;
  o.out = out;
  o.force = true;
  o.vo.front_end.backend = backend;
  return o;
}

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TwoPaths RunBothPaths(const std::string& data, int max_frames, const fs::path& out) {
  fs::remove_all(out);
  TwoPaths r;
  r.accelerated_out = out / "accelerated";
  r.software_out = out / "software";
  r.accelerated = RunSfm(Options(data, max_frames, r.accelerated_out, FrontEndBackend::kSim));
  r.software = RunSfm(Options(data, max_frames, r.software_out, FrontEndBackend::kOff));
  return r;
}

void ExpectIdenticalPaths(const TwoPaths& runs) {
  const RunReport& a = runs.accelerated;
  const RunReport& s = runs.software;
  EXPECT_NE(a.front_end.find("covis::Matcher(sim)"), std::string::npos) << a.front_end;
  // The run's own comparison: the software path beside the twin, frame by frame, exact.
  ASSERT_TRUE(a.compared);
  EXPECT_EQ(a.differing_frames, 0) << "accelerated and software paths differ";
  EXPECT_EQ(a.max_pose_difference, 0.0);
  // And against a separate software-only run: same statuses, map and outputs, byte for byte.
  EXPECT_FALSE(s.compared);
  EXPECT_EQ(a.frames, s.frames);
  EXPECT_EQ(a.tracked, s.tracked);
  EXPECT_EQ(a.lost, s.lost);
  EXPECT_EQ(a.segments, s.segments);
  EXPECT_EQ(a.keyframes, s.keyframes);
  EXPECT_EQ(a.points, s.points);
  EXPECT_EQ(a.gate.queries, s.gate.queries);
  EXPECT_EQ(a.gate.accepted, s.gate.accepted);
  EXPECT_EQ(a.gate.undecidable, s.gate.undecidable);
  ASSERT_EQ(a.ate.has_value(), s.ate.has_value());
  if (a.ate) {
    EXPECT_EQ(a.ate->pairs, s.ate->pairs);
    EXPECT_EQ(a.ate->translation.rmse, s.ate->translation.rmse);
  }
  ASSERT_EQ(a.trajectory.size(), s.trajectory.size());
  for (const char* file : {"trajectory.tum", "trajectory.kitti", "map.ply"}) {
    const std::string got = Contents(runs.accelerated_out / file), want = Contents(runs.software_out / file);
    EXPECT_FALSE(want.empty()) << file;
    EXPECT_TRUE(got == want) << file << " differs between the accelerated and the software run";
  }
}

void ExpectFabricTable(const RunReport& accelerated, double clock_hz) {
  ASSERT_EQ(accelerated.tables.size(), 2u);
  const StageTable& software = accelerated.tables[0];
  const StageTable& acc = accelerated.tables[1];
  EXPECT_EQ(software.path, "software");
  EXPECT_EQ(acc.path, "accelerated");
  EXPECT_EQ(acc.frames, accelerated.frames);
  char mhz[32];
  std::snprintf(mhz, sizeof(mhz), "twin @ %.0f MHz", clock_hz / 1e6);
  for (const StageRecord& r : software.stages) EXPECT_EQ(r.kind, TimeKind::kHostCpu) << r.stage;
  for (const StageRecord& r : acc.stages) {
    if (r.stage == StageName(Stage::kDetection) || r.stage == StageName(Stage::kMatching)) {
      EXPECT_EQ(r.kind, TimeKind::kFabricSim) << r.stage << ": " << r.note;
      EXPECT_GT(r.mean_seconds, 0.0) << r.stage;
      EXPECT_NE(r.note.find(mhz), std::string::npos) << r.note;
      EXPECT_EQ(r.note.find("software"), std::string::npos) << "every call must run on the twin: " << r.note;
    } else {
      EXPECT_EQ(r.kind, TimeKind::kHostCpu) << r.stage;
    }
  }
  EXPECT_EQ(acc.total_kind, TimeKind::kMixed);
}

}  // namespace covis::sfm::test
