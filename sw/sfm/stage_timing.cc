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

StageTable AcceleratedPlaceholder(const StageTable& software) {
  StageTable acc = software;
  acc.path = "accelerated";
  double total = 0;
  for (StageRecord& r : acc.stages) {
    if (r.stage == Stage::kDetection || r.stage == Stage::kMatching) {
      r.kind = TimeKind::kNotAvailable;
      r.mean_seconds = 0;
      r.note = "no accelerator";
    } else {
      total += r.mean_seconds;
    }
  }
  acc.total_kind = TimeKind::kNotAvailable;
  acc.total_seconds = total;
  return acc;
}

namespace {
std::string Ms(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", s * 1e3);
  return buf;
}
}  // namespace

void WriteStagesCsv(const std::filesystem::path& path, const std::vector<StageTable>& tables) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path.string());
  out << "path,stage,kind,mean_ms_per_frame,note\n";
  for (const StageTable& t : tables) {
    for (const StageRecord& r : t.stages) {
      out << t.path << "," << StageName(r.stage) << "," << TimeKindName(r.kind) << ","
          << (r.kind == TimeKind::kNotAvailable ? "n/a" : Ms(r.mean_seconds)) << "," << r.note << "\n";
    }
    out << t.path << ",total," << TimeKindName(t.total_kind) << ","
        << (t.total_kind == TimeKind::kNotAvailable ? "n/a" : Ms(t.total_seconds)) << ","
        << (t.total_kind == TimeKind::kNotAvailable ? "ARM-side stages only: " + Ms(t.total_seconds) + " ms" : "") << "\n";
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
          << "\", \"mean_ms\": " << (r.kind == TimeKind::kNotAvailable ? "null" : Ms(r.mean_seconds)) << ", \"note\": \""
          << r.note << "\"}" << (i + 1 < t.stages.size() ? "," : "") << "\n";
    }
    out << "    ], \"total\": {\"kind\": \"" << TimeKindName(t.total_kind) << "\", \"mean_ms\": "
        << (t.total_kind == TimeKind::kNotAvailable ? "null" : Ms(t.total_seconds)) << "}}"
        << (k + 1 < tables.size() ? "," : "") << "\n";
  }
  out << "  ]" << (extra_json.empty() ? "" : ",\n  " + extra_json) << "\n}\n";
}

std::string FormatStagesTable(const std::vector<StageTable>& tables) {
  std::ostringstream out;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%-24s", "stage (ms / frame)");
  out << buf;
  for (const StageTable& t : tables) {
    std::snprintf(buf, sizeof(buf), " %26s", t.path.c_str());
    out << buf;
  }
  out << "\n";
  for (int i = 0; i <= kStageCount; ++i) {
    std::snprintf(buf, sizeof(buf), "%-24s", i < kStageCount ? StageName(static_cast<Stage>(i)) : "total");
    out << buf;
    for (const StageTable& t : tables) {
      const bool total = i == kStageCount;
      const TimeKind kind = total ? t.total_kind : t.stages[i].kind;
      const double s = total ? t.total_seconds : t.stages[i].mean_seconds;
      const std::string cell = kind == TimeKind::kNotAvailable
                                   ? (total ? "n/a (ARM " + Ms(s) + ")" : "n/a (no accelerator)")
                                   : Ms(s) + " [" + TimeKindName(kind) + "]";
      std::snprintf(buf, sizeof(buf), " %26s", cell.c_str());
      out << buf;
    }
    out << "\n";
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
  cv::putText(img, "ms per frame; software = host CPU time", {10, img.rows - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {80, 80, 80}, 1,
              cv::LINE_AA);
  if (!cv::imwrite(path.string(), img)) throw InputError("cannot write " + path.string());
}

}  // namespace covis::sfm
