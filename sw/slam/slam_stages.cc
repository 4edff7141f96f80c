#include "sw/slam/slam_stages.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sw/core/error.h"

namespace covis::slam {

const char* StageName(Stage stage) {
  switch (stage) {
    case Stage::kDetection: return "detection";
    case Stage::kMatching: return "matching";
    case Stage::kLifting: return "3-D lifting";
    case Stage::kMotion: return "RANSAC motion";
    case Stage::kGraph: return "graph optimisation";
    case Stage::kMap: return "map insertion";
    case Stage::kCount: break;
  }
  return "?";
}

void StageTimer::AddAccel(Stage stage, const AccelRunStats& stats, double host_seconds) {
  sfm::AccelStageSums& a = accel_[static_cast<int>(stage)];
  if (stats.backend == "sim" && stats.clock_hz > 0) {
    a.fabric_seconds += stats.fabric_seconds();
    a.clock_hz = stats.clock_hz;
    ++a.fabric_calls;
  } else if (stats.backend == "board") {
    a.board_seconds += host_seconds;
    ++a.board_calls;
  } else {
    ++a.software_calls;
  }
}

namespace {

bool KernelStage(Stage s) { return s == Stage::kDetection || s == Stage::kMatching; }

std::string Ms(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", s * 1e3);
  return buf;
}

double SpeedUp(TimeKind ka, double a, TimeKind kb, double b) {
  if (ka == TimeKind::kNotAvailable || kb == TimeKind::kNotAvailable || !(a > 0) || !(b > 0)) return 0;
  return a / b;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += c == '\n' ? ' ' : c;
  }
  return o + "\"";
}

std::string JsonText(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c == '\n' ? ' ' : c;
  }
  return o;
}

}  // namespace

StageTable SoftwareTable(const StageTimer& timer) {
  StageTable t;
  t.path = "software";
  t.frames = timer.frames();
  const double n = std::max(1, timer.frames());
  for (int i = 0; i < kStageCount; ++i) t.rows.push_back({static_cast<Stage>(i), TimeKind::kHostCpu, timer.Sum(static_cast<Stage>(i)) / n, ""});
  t.total_seconds = timer.TotalSum() / n;
  t.wall_seconds = timer.WallSum() / n;
  return t;
}

StageTable AcceleratedTable(const StageTimer& timer, const std::string& why) {
  StageTable t = SoftwareTable(timer);
  t.path = "accelerated";
  const double n = std::max(1, timer.frames());
  bool numbers = true, fabric = false;
  double total = timer.TotalSum() / n;
  for (StageRow& r : t.rows) {
    if (!KernelStage(r.stage)) continue;
    const sfm::AccelStageSums& a = timer.accel(r.stage);
    total -= r.mean_seconds;  // the host time of the stage is replaced by where it ran
    if (a.fabric_calls > 0 && a.board_calls == 0) {
      r.kind = TimeKind::kFabricSim;
      r.mean_seconds = a.fabric_seconds / n;
      char note[160];
      std::snprintf(note, sizeof(note), "twin @ %.0f MHz, %d calls%s", a.clock_hz / 1e6, a.fabric_calls,
                    a.software_calls ? "; some calls on software, not counted" : "");
      r.note = note;
      fabric = true;
    } else if (a.board_calls > 0 && a.fabric_calls == 0) {
      r.mean_seconds = a.board_seconds / n;
      r.note = "board: host time of " + std::to_string(a.board_calls) + " calls";
    } else {
      r.kind = TimeKind::kNotAvailable;
      r.mean_seconds = 0;
      r.note = why.empty() ? "ran on software" : why;
      numbers = false;
    }
    total += r.mean_seconds;
  }
  t.total_seconds = total;
  t.total_kind = !numbers ? TimeKind::kNotAvailable : fabric ? TimeKind::kMixed : TimeKind::kHostCpu;
  return t;
}

StageTable NotAccelerated(const StageTable& software, const std::string& why) {
  StageTable t = software;
  t.path = "accelerated";
  for (StageRow& r : t.rows) {
    if (!KernelStage(r.stage)) continue;
    t.total_seconds -= r.mean_seconds;
    r.kind = TimeKind::kNotAvailable;
    r.mean_seconds = 0;
    r.note = why;
  }
  t.total_kind = TimeKind::kNotAvailable;
  t.wall_seconds = 0;
  return t;
}

std::string FormatStageTables(const std::vector<StageTable>& tables) {
  std::ostringstream out;
  char buf[200];
  std::snprintf(buf, sizeof(buf), "%-22s", "stage (ms / frame)");
  out << buf;
  for (const StageTable& t : tables) {
    std::snprintf(buf, sizeof(buf), " %26s", t.path.c_str());
    out << buf;
  }
  if (tables.size() > 1) out << "  speed-up";
  out << "\n";
  std::vector<std::string> notes;
  for (int i = 0; i <= kStageCount; ++i) {
    const bool total = i == kStageCount;
    std::snprintf(buf, sizeof(buf), "%-22s", total ? "total" : StageName(static_cast<Stage>(i)));
    out << buf;
    for (const StageTable& t : tables) {
      const TimeKind kind = total ? t.total_kind : t.rows[static_cast<size_t>(i)].kind;
      const double s = total ? t.total_seconds : t.rows[static_cast<size_t>(i)].mean_seconds;
      std::string cell;
      if (kind != TimeKind::kNotAvailable) {
        cell = Ms(s) + " [" + sfm::TimeKindName(kind) + "]";
      } else if (total) {
        cell = "n/a (ARM " + Ms(s) + ")";
      } else {
        cell = "n/a [" + std::to_string(notes.size() + 1) + "]";
        notes.push_back(t.path + " " + StageName(static_cast<Stage>(i)) + ": " + t.rows[static_cast<size_t>(i)].note);
      }
      std::snprintf(buf, sizeof(buf), " %26s", cell.c_str());
      out << buf;
    }
    if (tables.size() > 1) {
      const StageTable& a = tables[0];
      const StageTable& b = tables[1];
      const double up = total ? SpeedUp(a.total_kind, a.total_seconds, b.total_kind, b.total_seconds)
                              : SpeedUp(a.rows[static_cast<size_t>(i)].kind, a.rows[static_cast<size_t>(i)].mean_seconds,
                                        b.rows[static_cast<size_t>(i)].kind, b.rows[static_cast<size_t>(i)].mean_seconds);
      if (up > 0) {
        std::snprintf(buf, sizeof(buf), "  %7.2fx", up);
        out << buf;
      }
    }
    out << "\n";
  }
  for (size_t k = 0; k < notes.size(); ++k) out << "  [" << k + 1 << "] " << notes[k] << "\n";
  for (const StageTable& t : tables) {
    for (const StageRow& r : t.rows) {
      if (r.kind == TimeKind::kFabricSim) out << "  " << t.path << " " << StageName(r.stage) << ": fabric time, " << r.note << "\n";
    }
  }
  return out.str();
}

void WriteStagesCsv(const std::filesystem::path& path, const std::vector<StageTable>& tables) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path.string());
  out << "path,stage,kind,mean_ms_per_frame,speedup_vs_software,note\n";
  for (size_t k = 0; k < tables.size(); ++k) {
    const StageTable& t = tables[k];
    for (size_t i = 0; i < t.rows.size(); ++i) {
      const StageRow& r = t.rows[i];
      const double up = k > 0 ? SpeedUp(tables[0].rows[i].kind, tables[0].rows[i].mean_seconds, r.kind, r.mean_seconds) : 0;
      char ratio[32] = "";
      if (up > 0) std::snprintf(ratio, sizeof(ratio), "%.2f", up);
      out << t.path << "," << StageName(r.stage) << "," << sfm::TimeKindName(r.kind) << ","
          << (r.kind == TimeKind::kNotAvailable ? "n/a" : Ms(r.mean_seconds)) << "," << ratio << "," << CsvField(r.note) << "\n";
    }
    const double up = k > 0 ? SpeedUp(tables[0].total_kind, tables[0].total_seconds, t.total_kind, t.total_seconds) : 0;
    char ratio[32] = "";
    if (up > 0) std::snprintf(ratio, sizeof(ratio), "%.2f", up);
    out << t.path << ",total," << sfm::TimeKindName(t.total_kind) << ","
        << (t.total_kind == TimeKind::kNotAvailable ? "n/a" : Ms(t.total_seconds)) << "," << ratio << ","
        << (t.total_kind == TimeKind::kNotAvailable ? "ARM-side stages only: " + Ms(t.total_seconds) + " ms" : "") << "\n";
  }
  if (!out) throw InputError("cannot write " + path.string());
}

void WriteStagesJson(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& extra_json) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path.string());
  out << "{\n  \"tables\": [\n";
  for (size_t k = 0; k < tables.size(); ++k) {
    const StageTable& t = tables[k];
    out << "    {\"path\": \"" << t.path << "\", \"frames\": " << t.frames << ", \"stages\": [\n";
    for (size_t i = 0; i < t.rows.size(); ++i) {
      const StageRow& r = t.rows[i];
      out << "      {\"stage\": \"" << StageName(r.stage) << "\", \"kind\": \"" << sfm::TimeKindName(r.kind)
          << "\", \"mean_ms\": " << (r.kind == TimeKind::kNotAvailable ? "null" : Ms(r.mean_seconds));
      if (k > 0) {
        const double up = SpeedUp(tables[0].rows[i].kind, tables[0].rows[i].mean_seconds, r.kind, r.mean_seconds);
        char ratio[32] = "null";
        if (up > 0) std::snprintf(ratio, sizeof(ratio), "%.2f", up);
        out << ", \"speedup_vs_software\": " << ratio;
      }
      out << ", \"note\": \"" << JsonText(r.note) << "\"}" << (i + 1 < t.rows.size() ? "," : "") << "\n";
    }
    out << "    ], \"total\": {\"kind\": \"" << sfm::TimeKindName(t.total_kind) << "\", \"mean_ms\": "
        << (t.total_kind == TimeKind::kNotAvailable ? "null" : Ms(t.total_seconds)) << ", \"wall_ms\": " << Ms(t.wall_seconds)
        << "}}" << (k + 1 < tables.size() ? "," : "") << "\n";
  }
  out << "  ]" << (extra_json.empty() ? "" : ",\n  " + extra_json) << "\n}\n";
  if (!out) throw InputError("cannot write " + path.string());
}

}  // namespace covis::slam
