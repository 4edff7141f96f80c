#include "sw/recognize/recognition_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis {
namespace {

std::string Num(double v, int precision = 6) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
  return buf;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string RecognitionJson(const RecognitionResult& r, const std::string& model_file, const std::string& scene_file) {
  const StageTimes& t = r.times;
  std::ostringstream j;
  j << "{\n  \"model\": " << Quote(model_file) << ",\n  \"scene\": " << Quote(scene_file) << ",\n";
  j << "  \"search_backend\": " << Quote(r.search_backend) << ",\n";
  j << "  \"model_points\": " << r.model_points << ", \"scene_points\": " << r.scene_points << ",\n";
  j << "  \"model_keypoints\": " << r.model_keypoints << ", \"scene_keypoints\": " << r.scene_keypoints << ",\n";
  j << "  \"model_finite_descriptors\": " << r.model_finite_descriptors
    << ", \"scene_finite_descriptors\": " << r.scene_finite_descriptors << ",\n";
  j << "  \"correspondences\": " << r.correspondences << ",\n";
  if (r.model_resolution > 0) j << "  \"model_resolution\": " << Num(r.model_resolution) << ",\n";
  j << "  \"instances\": [";
  for (std::size_t i = 0; i < r.instances.size(); ++i) {
    const auto& in = r.instances[i];
    j << (i ? "," : "") << "\n    {\"R\": [";
    for (int k = 0; k < 9; ++k) j << (k ? ", " : "") << Num(in.R(k / 3, k % 3), 9);
    j << "], \"t\": [" << Num(in.t.x(), 9) << ", " << Num(in.t.y(), 9) << ", " << Num(in.t.z(), 9) << "]";
    j << ", \"correspondences\": " << in.correspondences << ", \"rms\": " << Num(in.rms)
      << ", \"keypoint_rms\": " << Num(in.keypoint_rms) << ", \"rotation_from_identity_deg\": "
      << Num(RotationAngle(in.R) * 180.0 / 3.14159265358979323846) << ", \"translation_from_identity_m\": "
      << Num(in.t.norm()) << ", \"icp_refined\": " << (in.icp_refined ? "true" : "false");
    if (in.icp_refined) j << ", \"icp_fitness\": " << Num(in.icp_fitness);
    j << "}";
  }
  j << (r.instances.empty() ? "" : "\n  ") << "],\n";
  j << "  \"stage_ms_host_cpu\": {\"resolution\": " << Num(t.resolution) << ", \"model_normals\": " << Num(t.model_normals)
    << ", \"scene_normals\": " << Num(t.scene_normals) << ", \"model_sampling\": " << Num(t.model_sampling)
    << ", \"scene_sampling\": " << Num(t.scene_sampling) << ", \"model_descriptors\": " << Num(t.model_descriptors)
    << ", \"scene_descriptors\": " << Num(t.scene_descriptors) << ", \"search\": " << Num(t.search)
    << ", \"reference_frames\": " << Num(t.reference_frames) << ", \"grouping\": " << Num(t.grouping)
    << ", \"clustering\": " << Num(t.clustering) << ", \"icp\": " << Num(t.icp) << ", \"total\": " << Num(t.total) << "}";
  j << ",\n  \"wall_ms_total\": " << Num(t.wall_total);
  if (t.search_fabric_ms)
    j << ",\n  \"search_fabric_ms_simulated\": " << Num(*t.search_fabric_ms) << ", \"fabric_clock_mhz\": "
      << Num(t.fabric_clock_mhz.value_or(0));
  j << "\n}\n";
  return j.str();
}

const std::vector<std::string>& StageNames() {
  static const std::vector<std::string> names = {
      "model normals", "scene normals", "model sampling", "scene sampling", "model keypoints (descriptors)",
      "scene keypoints (descriptors)", "search", "clustering", "total"};
  return names;
}

std::vector<double> StageValues(const RecognitionResult& r, bool fabric_search) {
  const StageTimes& t = r.times;
  const double search = fabric_search && t.search_fabric_ms ? *t.search_fabric_ms : t.search;
  const double total = t.total - t.search + search;
  return {t.model_normals, t.scene_normals, t.model_sampling, t.scene_sampling, t.model_descriptors,
          t.scene_descriptors, search, t.clustering, total};
}

std::vector<double> MedianStages(const std::vector<std::vector<double>>& runs) {
  if (runs.empty()) return {};
  std::vector<double> out(runs[0].size());
  for (std::size_t s = 0; s < out.size(); ++s) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(r[s]);
    std::sort(v.begin(), v.end());
    out[s] = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  }
  return out;
}

std::string StageTableMarkdown(const std::vector<StageColumn>& cols) {
  std::ostringstream o;
  o << "| stage |";
  for (const auto& c : cols) o << " " << c.path << " [ms] |";
  for (std::size_t i = 1; i < cols.size(); ++i) o << " speed-up " << cols[i].path << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < 2 * cols.size() - 1; ++i) o << "---:|";
  o << "\n";
  const auto& names = StageNames();
  for (std::size_t s = 0; s < names.size(); ++s) {
    o << "| " << names[s] << (names[s] == "search" ? " (" + [&] {
      std::string l;
      for (std::size_t i = 0; i < cols.size(); ++i) l += (i ? " / " : "") + cols[i].search_label;
      return l;
    }() + ")" : std::string()) << " |";
    char buf[64];
    for (const auto& c : cols) {
      std::snprintf(buf, sizeof(buf), " %.2f |", c.ms[s]);
      o << buf;
    }
    for (std::size_t i = 1; i < cols.size(); ++i) {
      std::snprintf(buf, sizeof(buf), " %.2fx |", cols[i].ms[s] > 0 ? cols[0].ms[s] / cols[i].ms[s] : 0.0);
      o << buf;
    }
    o << "\n";
  }
  return o.str();
}

std::string StageTableCsv(const std::vector<StageColumn>& cols) {
  std::ostringstream o;
  o << "stage";
  for (const auto& c : cols) o << ",\"" << c.path << " ms\"";
  for (std::size_t i = 1; i < cols.size(); ++i) o << ",\"speed-up " << cols[i].path << "\"";
  o << "\n";
  const auto& names = StageNames();
  for (std::size_t s = 0; s < names.size(); ++s) {
    o << "\"" << names[s] << "\"";
    for (const auto& c : cols) o << "," << Num(c.ms[s]);
    for (std::size_t i = 1; i < cols.size(); ++i) o << "," << Num(cols[i].ms[s] > 0 ? cols[0].ms[s] / cols[i].ms[s] : 0.0);
    o << "\n";
  }
  return o.str();
}

std::string StageTableJson(const std::vector<StageColumn>& cols, const std::string& extra) {
  std::ostringstream o;
  o << "{\n" << extra << "  \"stages\": [";
  const auto& names = StageNames();
  for (std::size_t i = 0; i < names.size(); ++i) o << (i ? ", " : "") << Quote(names[i]);
  o << "],\n  \"paths\": [";
  for (std::size_t i = 0; i < cols.size(); ++i) {
    o << (i ? "," : "") << "\n    {\"path\": " << Quote(cols[i].path) << ", \"search_time\": " << Quote(cols[i].search_label)
      << ", \"ms\": [";
    for (std::size_t s = 0; s < cols[i].ms.size(); ++s) o << (s ? ", " : "") << Num(cols[i].ms[s]);
    o << "]}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

void SaveStageChart(const std::filesystem::path& png, const std::vector<StageColumn>& cols, const std::string& title) {
  static const cv::Scalar kColours[] = {{180, 110, 40}, {40, 140, 240}, {60, 170, 60}, {160, 60, 180}};
  const auto& names = StageNames();
  const int label_w = 300, bar_h = 16, gap = 14, left = 10, top = 50, chart_w = 560, width = label_w + chart_w + 120;
  const int group_h = static_cast<int>(cols.size()) * bar_h + gap;
  const int height = top + static_cast<int>(names.size()) * group_h + 30 + static_cast<int>(cols.size()) * 22;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double vmax = 0;
  for (const auto& c : cols)
    for (double v : c.ms) vmax = std::max(vmax, v);
  if (!(vmax > 0)) vmax = 1;
  cv::putText(img, title, {left, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  for (std::size_t s = 0; s < names.size(); ++s) {
    const int y0 = top + static_cast<int>(s) * group_h;
    cv::putText(img, names[s], {left, y0 + bar_h}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const int y = y0 + static_cast<int>(c) * bar_h;
      const int w = std::max(1, static_cast<int>(std::lround(cols[c].ms[s] / vmax * chart_w)));
      cv::rectangle(img, {label_w, y, w, bar_h - 2}, kColours[c % 4], cv::FILLED);
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.1f ms", cols[c].ms[s]);
      cv::putText(img, buf, {label_w + w + 6, y + bar_h - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
    }
  }
  int y = top + static_cast<int>(names.size()) * group_h + 10;
  for (std::size_t c = 0; c < cols.size(); ++c, y += 22) {
    cv::rectangle(img, {left, y, 14, 14}, kColours[c % 4], cv::FILLED);
    cv::putText(img, cols[c].path + " (search: " + cols[c].search_label + "; other stages: host CPU)", {left + 22, y + 12},
                cv::FONT_HERSHEY_SIMPLEX, 0.42, {0, 0, 0}, 1, cv::LINE_AA);
  }
  WriteImageFile(png, img);
}

}  // namespace covis
