#pragma once
// The per-stage timing table every pipeline prints and writes (stages.csv, stages.json, stages.png): one column per
// run path (software first, then accelerated), one row per stage, every number labelled with the kind of time it
// is. A pipeline names its stages and says which of them are kernel stages (detection, matching: the ones the
// fabric takes over); everything else here is the same for every pipeline.

#include <filesystem>
#include <string>
#include <vector>

#include "sw/core/accel_stats.h"

namespace covis {

// Where a number comes from: measured host CPU time, simulated fabric time from the Verilator twin at a stated
// clock, or a projection. kNotAvailable: the path has no number for the stage (it ran elsewhere). kMixed: a total
// that adds fabric time of the accelerated stages to host time of the others.
enum class TimeKind { kHostCpu, kFabricSim, kProjection, kNotAvailable, kMixed };
const char* TimeKindName(TimeKind kind);

struct StageRecord {
  std::string stage;  // "detection", "bundle_adjustment", ...
  TimeKind kind = TimeKind::kHostCpu;
  double mean_seconds = 0;  // mean per frame
  std::string note;         // e.g. "twin @ 150 MHz, 160 calls", or why a stage is n/a
};

// Where the accelerated calls of one stage ran, summed over a run.
struct AccelStageSums {
  double fabric_seconds = 0;  // twin: cycles / clock
  double clock_hz = 0;
  int fabric_calls = 0;  // calls that ran on the twin with cycle counts
  int board_calls = 0;   // calls that ran on the board (no cycle counter: host time of the call)
  double board_seconds = 0;
  int software_calls = 0;  // calls of the stage's kernel that ran on software

  // One call: `stats` says where it ran, `host_seconds` is its host CPU time.
  void Add(const AccelRunStats& stats, double host_seconds);
};

// One run path of the table.
struct StageTable {
  std::string path;  // "software" / "accelerated"
  std::vector<StageRecord> stages;
  TimeKind total_kind = TimeKind::kHostCpu;
  double total_seconds = 0;  // per frame: the whole pipeline, stages and the bookkeeping between them
  int frames = 0;
  double wall_seconds = 0;  // mean elapsed time per frame (0 = not measured)
};

// A kernel stage of an accelerated run: where its calls ran, and why it has no number when none ran on the fabric.
struct KernelStage {
  std::string stage;
  AccelStageSums calls;
  std::string why;  // "" = "ran on software"
};

// The accelerated path of a run from its host CPU table (`host`: every stage and the total in host CPU time): each
// kernel stage is replaced by where its calls ran — fabric time when they all ran on the twin, the host time of the
// calls when they ran on the board, n/a with `why` otherwise — and the total is the host total with the kernel
// stages' host time replaced by those numbers (n/a when a kernel stage is n/a: it then holds the host time of the
// other stages; fabric + host when any stage is fabric time). A software-only run gives its accelerated column with
// KernelStages that have no calls.
StageTable PlaceKernelStages(const StageTable& host, const std::vector<KernelStage>& kernels);

// software / accelerated, 0 when either is not a number.
double SpeedUp(TimeKind software_kind, double software_seconds, TimeKind accelerated_kind, double accelerated_seconds);
double SpeedUp(const StageRecord& software, const StageRecord& accelerated);

// The table as text (one column per path, speed-ups of the second against the first, notes below); the CSV
// (path, stage, kind, mean_ms_per_frame, speedup_vs_software, note; a total row per path), the JSON (`extra_json`:
// further top-level fields, without braces) and a bar chart. The tables' stage lists must be equal.
std::string FormatStageTables(const std::vector<StageTable>& tables);
void WriteStagesCsv(const std::filesystem::path& path, const std::vector<StageTable>& tables);
void WriteStagesJson(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& extra_json);
void DrawStagesChart(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& title);

}  // namespace covis
