#include "sw/sfm/stage_timing.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"

namespace covis::sfm {

const char* StageName(Stage stage) {
  switch (stage) {
    case Stage::kDetection: return "detection";
    case Stage::kMatching: return "matching";
    case Stage::kSelection: return "selection";
    case Stage::kEssential: return "fundamental/essential";
    case Stage::kTriangulation: return "triangulation";
    case Stage::kPnp: return "pnp_ransac";
    case Stage::kEgoMotion: return "ego_motion";
    case Stage::kBundleAdjustment: return "bundle_adjustment";
    case Stage::kCount: break;
  }
  return "?";
}

const char* TimeKindName(TimeKind kind) {
  switch (kind) {
    case TimeKind::kHostCpu: return "host-cpu";
    case TimeKind::kFabricSim: return "fabric-sim";
    case TimeKind::kProjection: return "projection";
    case TimeKind::kNotAvailable: return "n/a";
    case TimeKind::kMixed: return "fabric+host";
  }
  return "?";
}

std::vector<StageRecord> StageTimer::Table() const {
  std::vector<StageRecord> out;
  for (int i = 0; i < kStageCount; ++i) {
    out.push_back({static_cast<Stage>(i), TimeKind::kHostCpu, frames_ ? sums_[i] / frames_ : 0.0, ""});
  }
  return out;
}

void StageTimer::AddAccel(Stage stage, const AccelRunStats& stats, double host_seconds) {
  AccelStageSums& a = accel_[static_cast<int>(stage)];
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

StageTable AcceleratedPlaceholder(const StageTable& software, const std::string& why) {
  StageTable acc = software;
  acc.path = "accelerated";
  double total = 0;
  for (StageRecord& r : acc.stages) {
    if (r.stage == Stage::kDetection || r.stage == Stage::kMatching) {
      r.kind = TimeKind::kNotAvailable;
      r.mean_seconds = 0;
      r.note = why;
    } else {
      total += r.mean_seconds;
    }
  }
  acc.total_kind = TimeKind::kNotAvailable;
  acc.total_seconds = total;
  acc.wall_seconds = 0;
  return acc;
}

StageTable AcceleratedTable(const StageTimer& timer, const std::string& detection_why, const std::string& matching_why) {
  StageTable acc;
  acc.path = "accelerated";
  acc.frames = timer.frames();
  acc.stages = timer.Table();
  const double frames = std::max(1, timer.frames());
  bool all_numbers = true, any_fabric = false;
  double total = 0;
  for (StageRecord& r : acc.stages) {
    if (r.stage == Stage::kDetection || r.stage == Stage::kMatching) {
      const AccelStageSums& a = timer.accel(r.stage);
      const std::string& why = r.stage == Stage::kDetection ? detection_why : matching_why;
      char note[160];
      if (a.fabric_calls > 0 && a.board_calls == 0) {
        r.kind = TimeKind::kFabricSim;
        r.mean_seconds = a.fabric_seconds / frames;
        std::snprintf(note, sizeof(note), "twin @ %.0f MHz, %d calls%s", a.clock_hz / 1e6, a.fabric_calls,
                      a.software_calls ? " (some calls on software: not counted)" : "");
        r.note = note;
        if (a.software_calls) r.note += "; " + std::to_string(a.software_calls) + " software calls";
        any_fabric = true;
      } else if (a.board_calls > 0 && a.fabric_calls == 0) {
        r.kind = TimeKind::kHostCpu;
        r.mean_seconds = a.board_seconds / frames;
        r.note = "board: host time of " + std::to_string(a.board_calls) + " calls";
      } else {
        r.kind = TimeKind::kNotAvailable;
        r.mean_seconds = 0;
        r.note = why.empty() ? "ran on software" : why;
        all_numbers = false;
        continue;
      }
    }
    total += r.mean_seconds;
  }
  acc.total_seconds = total;
  acc.total_kind = !all_numbers ? TimeKind::kNotAvailable : any_fabric ? TimeKind::kMixed : TimeKind::kHostCpu;
  acc.wall_seconds = timer.MeanWall();
  return acc;
}

double SpeedUp(const StageRecord& software, const StageRecord& accelerated) {
  if (software.kind == TimeKind::kNotAvailable || accelerated.kind == TimeKind::kNotAvailable) return 0;
  if (!(accelerated.mean_seconds > 0) || !(software.mean_seconds > 0)) return 0;
  return software.mean_seconds / accelerated.mean_seconds;
}

namespace {
std::string Ms(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", s * 1e3);
  return buf;
}
std::string Ratio(double r) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", r);
  return buf;
}
// Notes carry commas and quotes (device messages): quote them for CSV readers.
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

void WriteStagesCsv(const std::filesystem::path& path, const std::vector<StageTable>& tables) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path.string());
  // The speed-up column compares each path with the first one (software), stage by stage.
  out << "path,stage,kind,mean_ms_per_frame,speedup_vs_software,note\n";
  for (size_t k = 0; k < tables.size(); ++k) {
    const StageTable& t = tables[k];
    for (size_t i = 0; i < t.stages.size(); ++i) {
      const StageRecord& r = t.stages[i];
      const double up = k > 0 && i < tables[0].stages.size() ? SpeedUp(tables[0].stages[i], r) : 0;
      out << t.path << "," << StageName(r.stage) << "," << TimeKindName(r.kind) << ","
          << (r.kind == TimeKind::kNotAvailable ? "n/a" : Ms(r.mean_seconds)) << "," << (up > 0 ? Ratio(up) : "")
          << "," << CsvField(r.note) << "\n";
    }
    const double up = k > 0 ? SpeedUp({Stage::kCount, tables[0].total_kind, tables[0].total_seconds, ""},
                                      {Stage::kCount, t.total_kind, t.total_seconds, ""})
                            : 0;
    out << t.path << ",total," << TimeKindName(t.total_kind) << ","
        << (t.total_kind == TimeKind::kNotAvailable ? "n/a" : Ms(t.total_seconds)) << "," << (up > 0 ? Ratio(up) : "")
        << "," << (t.total_kind == TimeKind::kNotAvailable ? "ARM-side stages only: " + Ms(t.total_seconds) + " ms" : "")
        << "\n";
  }
}

void WriteStagesJson(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& extra_json) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path.string());
  out << "{\n  \"tables\": [\n";
  for (size_t k = 0; k < tables.size(); ++k) {
    const StageTable& t = tables[k];
    out << "    {\"path\": \"" << t.path << "\", \"frames\": " << t.frames << ", \"stages\": [\n";
    for (size_t i = 0; i < t.stages.size(); ++i) {
      const StageRecord& r = t.stages[i];
      out << "      {\"stage\": \"" << StageName(r.stage) << "\", \"kind\": \"" << TimeKindName(r.kind)
          << "\", \"mean_ms\": " << (r.kind == TimeKind::kNotAvailable ? "null" : Ms(r.mean_seconds));
      const double up = k > 0 && i < tables[0].stages.size() ? SpeedUp(tables[0].stages[i], r) : 0;
      if (k > 0) out << ", \"speedup_vs_software\": " << (up > 0 ? Ratio(up) : "null");
      out << ", \"note\": \"" << JsonText(r.note) << "\"}" << (i + 1 < t.stages.size() ? "," : "") << "\n";
    }
    out << "    ], \"total\": {\"kind\": \"" << TimeKindName(t.total_kind) << "\", \"mean_ms\": "
        << (t.total_kind == TimeKind::kNotAvailable ? "null" : Ms(t.total_seconds)) << "}}"
        << (k + 1 < tables.size() ? "," : "") << "\n";
  }
  out << "  ]" << (extra_json.empty() ? "" : ",\n  " + extra_json) << "\n}\n";
}

std::string FormatStagesTable(const std::vector<StageTable>& tables) {
  std::ostringstream out;
  char buf[200];
  std::snprintf(buf, sizeof(buf), "%-24s", "stage (ms / frame)");
  out << buf;
  for (const StageTable& t : tables) {
    std::snprintf(buf, sizeof(buf), " %26s", t.path.c_str());
    out << buf;
  }
  if (tables.size() > 1) out << "  speed-up";
  out << "\n";
  std::vector<std::string> notes;
  for (int i = 0; i <= kStageCount; ++i) {
    std::snprintf(buf, sizeof(buf), "%-24s", i < kStageCount ? StageName(static_cast<Stage>(i)) : "total");
    out << buf;
    const bool total = i == kStageCount;
    for (const StageTable& t : tables) {
      const TimeKind kind = total ? t.total_kind : t.stages[i].kind;
      const double s = total ? t.total_seconds : t.stages[i].mean_seconds;
      std::string cell;
      if (kind != TimeKind::kNotAvailable) {
        cell = Ms(s) + " [" + TimeKindName(kind) + "]";
      } else if (total) {
        cell = "n/a (ARM " + Ms(s) + ")";
      } else {
        cell = "n/a [" + std::to_string(notes.size() + 1) + "]";
        notes.push_back(t.path + " " + StageName(t.stages[i].stage) + ": " + t.stages[i].note);
      }
      std::snprintf(buf, sizeof(buf), " %26s", cell.c_str());
      out << buf;
    }
    if (tables.size() > 1) {
      const StageTable& a = tables[0];
      const StageTable& b = tables[1];
      const double up = total ? SpeedUp({Stage::kCount, a.total_kind, a.total_seconds, ""},
                                        {Stage::kCount, b.total_kind, b.total_seconds, ""})
                              : SpeedUp(a.stages[i], b.stages[i]);
      if (up > 0) {
        std::snprintf(buf, sizeof(buf), "  %7.2fx", up);
        out << buf;
      }
    }
    out << "\n";
  }
  for (size_t k = 0; k < notes.size(); ++k) out << "  [" << k + 1 << "] " << notes[k] << "\n";
  for (const StageTable& t : tables) {
    for (const StageRecord& r : t.stages) {
      if (r.kind == TimeKind::kFabricSim) out << "  " << t.path << " " << StageName(r.stage) << ": fabric time, " << r.note << "\n";
    }
  }
  return out.str();
}

void DrawStagesChart(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& title) {
  const int label_w = 200, bar_w = 520, row_h = 18 * static_cast<int>(std::max<size_t>(1, tables.size())) + 10;
  const int rows = kStageCount + 1;
  cv::Mat img(60 + rows * row_h + 40, label_w + bar_w + 120, CV_8UC3, cv::Scalar(255, 255, 255));
  double max_ms = 1e-9;
  for (const StageTable& t : tables) max_ms = std::max(max_ms, t.total_seconds * 1e3);
  const cv::Scalar colours[] = {{180, 120, 40}, {40, 140, 230}, {60, 170, 60}};
  cv::putText(img, title, {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  for (int i = 0; i < rows; ++i) {
    const int y0 = 50 + i * row_h;
    cv::putText(img, i < kStageCount ? StageName(static_cast<Stage>(i)) : "total", {10, y0 + row_h / 2 + 4},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    for (size_t k = 0; k < tables.size(); ++k) {
      const bool total = i == kStageCount;
      const TimeKind kind = total ? tables[k].total_kind : tables[k].stages[i].kind;
      const double ms = (total ? tables[k].total_seconds : tables[k].stages[i].mean_seconds) * 1e3;
      const int y = y0 + static_cast<int>(k) * 18;
      const int w = kind == TimeKind::kNotAvailable ? 0 : static_cast<int>(bar_w * ms / max_ms);
      cv::rectangle(img, {label_w, y}, {label_w + std::max(w, 1), y + 14}, colours[k % 3], cv::FILLED);
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%s %s", kind == TimeKind::kNotAvailable ? "n/a" : Ms(ms / 1e3).c_str(), tables[k].path.c_str());
      cv::putText(img, buf, {label_w + w + 4, y + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.38, {40, 40, 40}, 1, cv::LINE_AA);
    }
  }
  cv::putText(img, "ms per frame; host-cpu = host CPU time, fabric-sim = twin cycles / clock", {10, img.rows - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {80, 80, 80}, 1,
              cv::LINE_AA);
  if (!cv::imwrite(path.string(), img)) throw InputError("cannot write " + path.string());
}

}  // namespace covis::sfm
