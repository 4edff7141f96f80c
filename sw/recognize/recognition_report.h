#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sw/recognize/recognizer.h"

namespace covis {

// JSON of one recognition: counts, instances (R row-major 3x3, t, correspondences, rms, keypoint_rms, rotation /
// translation distance from the identity), stage times [ms, host CPU] and the search's fabric time when simulated.
std::string RecognitionJson(const RecognitionResult& result, const std::string& model_file, const std::string& scene_file);

// One column of the per-stage table: a path (e.g. "software (flann)") with one time per stage.
struct StageColumn {
  std::string path;     // e.g. "software (flann)", "accelerated (sim)"
  std::string search_label;  // what the search time is: "host CPU" or "fabric @150 MHz (simulated)"
  std::vector<double> ms;    // one value per StageNames() entry, median over the runs
};

// The seed's columns: model normals, scene normals, model sampling, scene sampling, model keypoints (descriptors),
// scene keypoints (descriptors), search, clustering, total.
const std::vector<std::string>& StageNames();

// The stage values of one result, in StageNames() order. With `fabric_search` the search value is the simulated
// fabric time (and total uses it), otherwise host CPU time.
std::vector<double> StageValues(const RecognitionResult& result, bool fabric_search);

// Per-element median of several StageValues.
std::vector<double> MedianStages(const std::vector<std::vector<double>>& runs);

// Markdown table: one row per stage, one column per path, plus "speed-up" = first column / each other column.
std::string StageTableMarkdown(const std::vector<StageColumn>& columns);
std::string StageTableCsv(const std::vector<StageColumn>& columns);
std::string StageTableJson(const std::vector<StageColumn>& columns, const std::string& extra_json_fields);

// Horizontal grouped bar chart of the table (one bar per path and stage, values printed), written as PNG.
void SaveStageChart(const std::filesystem::path& png, const std::vector<StageColumn>& columns, const std::string& title);

}  // namespace covis
