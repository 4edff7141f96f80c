#include "sw/slam/rgbd_list.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sw/core/error.h"
#include "sw/core/text_file.h"
#include "sw/eval/association.h"

namespace covis::slam {
namespace fs = std::filesystem;

void RgbdListOptions::Check() const {
  if (!(max_time_difference > 0)) throw InputError("RGB-D list: max_time_difference must be positive");
  if (first_frame < 0 || max_frames < 0) throw InputError("RGB-D list: first_frame and max_frames must be >= 0");
  if (!(gap_factor > 1)) throw InputError("RGB-D list: gap_factor must be > 1");
}

namespace {

struct ListLine {
  int number = 0;
  std::vector<std::string> words;
};

std::vector<ListLine> ReadLines(const fs::path& path) {
  TextFileReader in(path, "frame list");
  std::vector<ListLine> lines;
  std::string text;
  while (in.ReadLine(text)) {
    const int number = in.line_number();
    const size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos || text[first] == '#') continue;
    std::replace(text.begin(), text.end(), ',', ' ');
    ListLine line{number, {}};
    std::istringstream words(text);
    for (std::string w; words >> w;) line.words.push_back(w);
    lines.push_back(std::move(line));
  }
  return lines;
}

double Stamp(const std::string& word, const fs::path& file, int line) {
  try {
    size_t used = 0;
    const double t = std::stod(word, &used);
    if (used == word.size() && std::isfinite(t)) return t;
  } catch (const std::exception&) {
  }
  throw InputError(file.string() + ":" + std::to_string(line) + ": '" + word + "' is not a time stamp");
}

std::string Origin(const fs::path& file, int line) { return file.filename().string() + ":" + std::to_string(line); }

bool NamesDepth(const std::string& file) {
  std::string lower = file;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("depth") != std::string::npos;
}

std::vector<RgbdEntry> ReadAssociations(const fs::path& file) {
  std::vector<RgbdEntry> entries;
  for (const ListLine& line : ReadLines(file)) {
    if (line.words.size() < 4) {
      throw InputError(file.string() + ":" + std::to_string(line.number) +
                       ": expected 'stamp colour_file stamp depth_file', got " + std::to_string(line.words.size()) + " fields");
    }
    RgbdEntry e;
    const bool depth_first = NamesDepth(line.words[1]) && !NamesDepth(line.words[3]);
    const int c = depth_first ? 2 : 0, d = depth_first ? 0 : 2;
    e.stamp = Stamp(line.words[c], file, line.number);
    e.color = line.words[c + 1];
    e.depth_stamp = Stamp(line.words[d], file, line.number);
    e.depth = line.words[d + 1];
    e.origin = Origin(file, line.number);
    entries.push_back(std::move(e));
  }
  return entries;
}

struct StampedFile {
  double stamp;
  std::string file;
  int line;
};

std::vector<StampedFile> ReadStampedFiles(const fs::path& file) {
  std::vector<StampedFile> out;
  for (const ListLine& line : ReadLines(file)) {
    if (line.words.size() < 2) {
      throw InputError(file.string() + ":" + std::to_string(line.number) + ": expected 'stamp file'");
    }
    out.push_back({Stamp(line.words[0], file, line.number), line.words[1], line.number});
  }
  for (size_t i = 1; i < out.size(); ++i) {
    if (!(out[i].stamp > out[i - 1].stamp)) {
      throw InputError(file.string() + ":" + std::to_string(out[i].line) + ": stamp " + std::to_string(out[i].stamp) +
                       " does not increase (previous line " + std::to_string(out[i - 1].line) + ")");
    }
  }
  return out;
}

eval::Trajectory Stamps(const std::vector<StampedFile>& files) {
  eval::Trajectory t(files.size());
  for (size_t i = 0; i < files.size(); ++i) t[i].stamp = files[i].stamp;
  return t;
}

void CheckFiles(const fs::path& root, std::vector<RgbdEntry>* entries) {
  for (RgbdEntry& e : *entries) {
    e.color = root / e.color;
    e.depth = root / e.depth;
    for (const fs::path* p : {&e.color, &e.depth}) {
      // The error_code form: a name the file system refuses (too long, say) is the list's fault, not a crash.
      std::error_code ec;
      if (!fs::is_regular_file(*p, ec)) {
        const std::string kind = p == &e.color ? "colour" : "depth";
        const bool absent = !ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
        throw InputError(e.origin + ": " + kind + " image " + p->string() +
                         (absent ? " does not exist" : " cannot be looked up: " + ec.message()));
      }
    }
  }
}

std::vector<std::string> FindGaps(const std::vector<RgbdEntry>& entries, size_t first, double factor) {
  std::vector<std::string> gaps;
  if (entries.size() < 3) return gaps;
  std::vector<double> steps;
  for (size_t i = 1; i < entries.size(); ++i) steps.push_back(entries[i].stamp - entries[i - 1].stamp);
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] > factor * median) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), "frames %zu -> %zu (%s): %.3f s (median step %.3f s)", first + i, first + i + 1,
                    entries[i + 1].origin.c_str(), steps[i], median);
      gaps.push_back(buf);
    }
  }
  return gaps;
}

}  // namespace

RgbdList ReadRgbdList(const fs::path& root, const RgbdListOptions& options) {
  options.Check();
  if (!fs::is_directory(root)) throw InputError("RGB-D data " + root.string() + " is not a folder");
  RgbdList list;
  list.root = root;
  if (fs::exists(root / "associations.txt")) {
    list.source = "associations.txt";
    list.entries = ReadAssociations(root / "associations.txt");
    for (size_t i = 1; i < list.entries.size(); ++i) {
      if (!(list.entries[i].stamp > list.entries[i - 1].stamp)) {
        throw InputError(list.entries[i].origin + ": stamp " + std::to_string(list.entries[i].stamp) + " does not increase");
      }
    }
  } else if (fs::exists(root / "rgb.txt") && fs::exists(root / "depth.txt")) {
    list.source = "rgb.txt + depth.txt";
    const std::vector<StampedFile> colors = ReadStampedFiles(root / "rgb.txt");
    const std::vector<StampedFile> depths = ReadStampedFiles(root / "depth.txt");
    const eval::Association pairs = eval::Associate(Stamps(colors), Stamps(depths), options.max_time_difference);
    for (const auto& [c, d] : pairs) {
      RgbdEntry e;
      e.stamp = colors[c].stamp;
      e.color = colors[c].file;
      e.depth_stamp = depths[d].stamp;
      e.depth = depths[d].file;
      e.origin = Origin(root / "rgb.txt", colors[c].line) + " + " + Origin(root / "depth.txt", depths[d].line);
      list.entries.push_back(std::move(e));
    }
    list.unmatched_color = static_cast<int>(colors.size() - pairs.size());
    list.unmatched_depth = static_cast<int>(depths.size() - pairs.size());
  } else {
    throw InputError("RGB-D data " + root.string() + " has neither associations.txt nor rgb.txt and depth.txt");
  }
  if (list.entries.empty()) {
    throw InputError("RGB-D data " + root.string() + ": " + list.source + " lists no colour/depth pair" +
                     (list.source == "associations.txt" ? "" : " within " + std::to_string(options.max_time_difference) + " s"));
  }
  const size_t first = std::min(list.entries.size(), static_cast<size_t>(options.first_frame));
  list.entries.erase(list.entries.begin(), list.entries.begin() + static_cast<long>(first));
  if (options.max_frames > 0 && list.entries.size() > static_cast<size_t>(options.max_frames)) list.entries.resize(options.max_frames);
  if (list.entries.empty()) throw InputError("RGB-D data " + root.string() + ": no frames after skipping " + std::to_string(first));
  CheckFiles(root, &list.entries);
  list.gaps = FindGaps(list.entries, first, options.gap_factor);
  if (fs::exists(root / "groundtruth.txt")) list.ground_truth = root / "groundtruth.txt";
  return list;
}

}  // namespace covis::slam
