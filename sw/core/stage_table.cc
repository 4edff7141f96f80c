#include "sw/core/stage_table.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/core/report_text.h"

namespace covis {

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

void AccelStageSums::Add(const AccelRunStats& stats, double host_seconds) {
  if (stats.backend == "sim" && stats.clock_hz > 0) {
    fabric_seconds += stats.fabric_seconds();
    clock_hz = stats.clock_hz;
    ++fabric_calls;
  } else if (stats.backend == "board") {
    board_seconds += host_seconds;
    ++board_calls;
  } else {
    ++software_calls;
  }
}

namespace {

// The row of one kernel stage: where its calls ran. Returns false when it has no number.
bool PlaceKernelStage(const KernelStage& kernel, double frames, StageRecord* r) {
  const AccelStageSums& a = kernel.calls;
  if (a.fabric_calls > 0 && a.board_calls == 0) {
    r->kind = TimeKind::kFabricSim;
    r->mean_seconds = a.fabric_seconds / frames;
    char note[160];
    std::snprintf(note, sizeof(note), "twin @ %.0f MHz, %d calls", a.clock_hz / 1e6, a.fabric_calls);
    r->note = note;
    if (a.software_calls) r->note += "; " + std::to_string(a.software_calls) + " calls on software, not counted";
    return true;
  }
  if (a.board_calls > 0 && a.fabric_calls == 0) {
    r->kind = TimeKind::kHostCpu;
    r->mean_seconds = a.board_seconds / frames;
    r->note = "board: host time of " + std::to_string(a.board_calls) + " calls";
    return true;
  }
  r->kind = TimeKind::kNotAvailable;
  r->mean_seconds = 0;
  r->note = kernel.why.empty() ? "ran on software" : kernel.why;
  return false;
}

std::string Ratio(double r) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", r);
  return buf;
}

double TotalSpeedUp(const StageTable& software, const StageTable& accelerated) {
  return SpeedUp(software.total_kind, software.total_seconds, accelerated.total_kind, accelerated.total_seconds);
}

void CheckSameStages(const std::vector<StageTable>& tables) {
  for (const StageTable& t : tables) {
    bool same = t.stages.size() == tables.front().stages.size();
    for (size_t i = 0; same && i < t.stages.size(); ++i) same = t.stages[i].stage == tables.front().stages[i].stage;
    if (!same) throw std::logic_error("stage tables '" + tables.front().path + "' and '" + t.path + "' list other stages");
  }
}

}  // namespace

StageTable PlaceKernelStages(const StageTable& host, const std::vector<KernelStage>& kernels) {
  StageTable t = host;
  const double frames = std::max(1, host.frames);
  bool numbers = true, fabric = false;
  for (const KernelStage& kernel : kernels) {
    const auto it = std::find_if(t.stages.begin(), t.stages.end(),
                                 [&](const StageRecord& r) { return r.stage == kernel.stage; });
    if (it == t.stages.end()) throw std::logic_error("stage table has no stage '" + kernel.stage + "'");
    t.total_seconds -= it->mean_seconds;  // the stage's host time is replaced by where it ran
    numbers = PlaceKernelStage(kernel, frames, &*it) && numbers;
    fabric = fabric || it->kind == TimeKind::kFabricSim;
    t.total_seconds += it->mean_seconds;
  }
  t.total_kind = !numbers ? TimeKind::kNotAvailable : fabric ? TimeKind::kMixed : TimeKind::kHostCpu;
  return t;
}

double SpeedUp(TimeKind software_kind, double software_seconds, TimeKind accelerated_kind, double accelerated_seconds) {
  if (software_kind == TimeKind::kNotAvailable || accelerated_kind == TimeKind::kNotAvailable) return 0;
  if (!(accelerated_seconds > 0) || !(software_seconds > 0)) return 0;
  return software_seconds / accelerated_seconds;
}

double SpeedUp(const StageRecord& software, const StageRecord& accelerated) {
  return SpeedUp(software.kind, software.mean_seconds, accelerated.kind, accelerated.mean_seconds);
}

std::string FormatStageTables(const std::vector<StageTable>& tables) {
  if (tables.empty()) return "";
  CheckSameStages(tables);
  const std::vector<StageRecord>& stages = tables.front().stages;
  int name_width = 22;
  for (const StageRecord& r : stages) name_width = std::max(name_width, static_cast<int>(r.stage.size()) + 2);
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-*s", name_width, "stage (ms / frame)");
  out << buf;
  for (const StageTable& t : tables) {
    std::snprintf(buf, sizeof(buf), " %26s", t.path.c_str());
    out << buf;
  }
  if (tables.size() > 1) out << "  speed-up";
  out << "\n";
  std::vector<std::string> notes;
  for (size_t i = 0; i <= stages.size(); ++i) {
    const bool total = i == stages.size();
    std::snprintf(buf, sizeof(buf), "%-*s", name_width, total ? "total" : stages[i].stage.c_str());
    out << buf;
    for (const StageTable& t : tables) {
      const TimeKind kind = total ? t.total_kind : t.stages[i].kind;
      const double s = total ? t.total_seconds : t.stages[i].mean_seconds;
      std::string cell;
      if (kind != TimeKind::kNotAvailable) {
        cell = MsText(s) + " [" + TimeKindName(kind) + "]";
      } else if (total) {
        cell = "n/a (rest " + MsText(s) + " host-cpu)";
      } else {
        cell = "n/a [" + std::to_string(notes.size() + 1) + "]";
        notes.push_back(t.path + " " + t.stages[i].stage + ": " + t.stages[i].note);
      }
      std::snprintf(buf, sizeof(buf), " %26s", cell.c_str());
      out << buf;
    }
    if (tables.size() > 1) {
      const double up = total ? TotalSpeedUp(tables[0], tables[1]) : SpeedUp(tables[0].stages[i], tables[1].stages[i]);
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
      if (r.kind == TimeKind::kFabricSim) out << "  " << t.path << " " << r.stage << ": fabric time, " << r.note << "\n";
    }
  }
  return out.str();
}

void WriteStagesCsv(const std::filesystem::path& path, const std::vector<StageTable>& tables) {
  CheckSameStages(tables);
  WriteFileAtomically(path, [&](std::ostream& out) {
    // The speed-up column compares each path with the first one (software), stage by stage.
    out << "path,stage,kind,mean_ms_per_frame,speedup_vs_software,note\n";
    for (size_t k = 0; k < tables.size(); ++k) {
      const StageTable& t = tables[k];
      for (size_t i = 0; i < t.stages.size(); ++i) {
        const StageRecord& r = t.stages[i];
        const double up = k > 0 ? SpeedUp(tables[0].stages[i], r) : 0;
        out << t.path << "," << CsvField(r.stage) << "," << TimeKindName(r.kind) << ","
            << (r.kind == TimeKind::kNotAvailable ? "n/a" : MsText(r.mean_seconds)) << "," << (up > 0 ? Ratio(up) : "")
            << "," << CsvField(r.note) << "\n";
      }
      const double up = k > 0 ? TotalSpeedUp(tables[0], t) : 0;
      out << t.path << ",total," << TimeKindName(t.total_kind) << ","
          << (t.total_kind == TimeKind::kNotAvailable ? "n/a" : MsText(t.total_seconds)) << "," << (up > 0 ? Ratio(up) : "")
          << "," << (t.total_kind == TimeKind::kNotAvailable ? "the other stages only: " + MsText(t.total_seconds) + " ms host CPU" : "")
          << "\n";
    }
  });
}

void WriteStagesJson(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& extra_json) {
  CheckSameStages(tables);
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "{\n  \"tables\": [\n";
    for (size_t k = 0; k < tables.size(); ++k) {
      const StageTable& t = tables[k];
      out << "    {\"path\": \"" << JsonEscape(t.path) << "\", \"frames\": " << t.frames << ", \"stages\": [\n";
      for (size_t i = 0; i < t.stages.size(); ++i) {
        const StageRecord& r = t.stages[i];
        out << "      {\"stage\": \"" << JsonEscape(r.stage) << "\", \"kind\": \"" << TimeKindName(r.kind)
            << "\", \"mean_ms\": " << (r.kind == TimeKind::kNotAvailable ? "null" : MsText(r.mean_seconds));
        const double up = k > 0 ? SpeedUp(tables[0].stages[i], r) : 0;
        if (k > 0) out << ", \"speedup_vs_software\": " << (up > 0 ? Ratio(up) : "null");
        out << ", \"note\": \"" << JsonEscape(r.note) << "\"}" << (i + 1 < t.stages.size() ? "," : "") << "\n";
      }
      out << "    ], \"total\": {\"kind\": \"" << TimeKindName(t.total_kind) << "\", \"mean_ms\": "
          << (t.total_kind == TimeKind::kNotAvailable ? "null" : MsText(t.total_seconds))
          << ", \"wall_ms\": " << (t.wall_seconds > 0 ? MsText(t.wall_seconds) : "null") << "}}"
          << (k + 1 < tables.size() ? "," : "") << "\n";
    }
    out << "  ]" << (extra_json.empty() ? "" : ",\n  " + extra_json) << "\n}\n";
  });
}

void DrawStagesChart(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& title) {
  if (tables.empty()) throw std::logic_error("DrawStagesChart: no table");
  CheckSameStages(tables);
  const std::vector<StageRecord>& stages = tables.front().stages;
  const int label_w = 200, bar_w = 520, row_h = 18 * static_cast<int>(tables.size()) + 10;
  const int rows = static_cast<int>(stages.size()) + 1;
  cv::Mat img(60 + rows * row_h + 40, label_w + bar_w + 120, CV_8UC3, cv::Scalar(255, 255, 255));
  double max_ms = 1e-9;
  for (const StageTable& t : tables) max_ms = std::max(max_ms, t.total_seconds * 1e3);
  const cv::Scalar colours[] = {{180, 120, 40}, {40, 140, 230}, {60, 170, 60}};
  cv::putText(img, title, {10, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  for (int i = 0; i < rows; ++i) {
    const bool total = i + 1 == rows;
    const int y0 = 50 + i * row_h;
    cv::putText(img, total ? "total" : stages[static_cast<size_t>(i)].stage, {10, y0 + row_h / 2 + 4},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    for (size_t k = 0; k < tables.size(); ++k) {
      const StageTable& t = tables[k];
      const TimeKind kind = total ? t.total_kind : t.stages[static_cast<size_t>(i)].kind;
      const double ms = (total ? t.total_seconds : t.stages[static_cast<size_t>(i)].mean_seconds) * 1e3;
      const int y = y0 + static_cast<int>(k) * 18;
      const int w = kind == TimeKind::kNotAvailable ? 0 : static_cast<int>(bar_w * ms / max_ms);
      cv::rectangle(img, {label_w, y}, {label_w + std::max(w, 1), y + 14}, colours[k % 3], cv::FILLED);
      const std::string label = (kind == TimeKind::kNotAvailable ? "n/a" : MsText(ms / 1e3)) + " " + t.path;
      cv::putText(img, label, {label_w + w + 4, y + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.38, {40, 40, 40}, 1, cv::LINE_AA);
    }
  }
  cv::putText(img, "ms per frame; host-cpu = host CPU time, fabric-sim = twin cycles / clock", {10, img.rows - 12},
              cv::FONT_HERSHEY_SIMPLEX, 0.42, {80, 80, 80}, 1, cv::LINE_AA);
  WriteImageFile(path, img);
}

}  // namespace covis
