#include "sw/cli/args.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sw/core/error.h"

namespace covis::cli {
namespace {

std::string RangeText(Range<int> range) { return std::to_string(range.min) + ".." + std::to_string(range.max); }

std::string RangeText(Range<double> range) {
  std::ostringstream s;
  s << range.min << ".." << range.max;
  return s.str();
}

}  // namespace

int ParseInt(const std::string& text, Range<int> range, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(begin, &end, 10);
  if (end == begin || *end != '\0') throw InputError(what + " expects an integer, got '" + text + "'");
  if (errno == ERANGE || value < range.min || value > range.max) {
    throw InputError(what + " must be in " + RangeText(range) + ", got '" + text + "'");
  }
  return static_cast<int>(value);
}

double ParseDouble(const std::string& text, Range<double> range, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || std::isnan(value)) throw InputError(what + " expects a number, got '" + text + "'");
  if (errno == ERANGE || !std::isfinite(value) || value < range.min || value > range.max) {
    throw InputError(what + " must be in " + RangeText(range) + ", got '" + text + "'");
  }
  return value;
}

Args::Args(const std::vector<std::string>& args, const std::set<std::string>& options,
           const std::set<std::string>& flags) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word.rfind("--", 0) != 0 || word == "--") {
      positional_.push_back(word);
      continue;
    }
    std::string name = word;
    std::optional<std::string> inline_value;
    if (const size_t eq = word.find('='); eq != std::string::npos) {
      name = word.substr(0, eq);
      inline_value = word.substr(eq + 1);
    }
    if (flags.count(name) != 0) {
      if (inline_value) throw InputError("option " + name + " takes no value");
      flags_.insert(name);
    } else if (options.count(name) != 0) {
      if (inline_value) {
        values_[name] = *inline_value;
      } else {
        if (i + 1 >= args.size()) throw InputError("option " + name + " needs a value");
        values_[name] = args[++i];
      }
    } else {
      throw InputError("unknown option " + name);
    }
  }
}

bool Args::Has(const std::string& name) const { return values_.count(name) != 0; }

std::string Args::Get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string Args::Require(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw InputError("missing required option " + name);
  return it->second;
}

int Args::GetInt(const std::string& name, int fallback, Range<int> range) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  return ParseInt(it->second, range, "option " + name);
}

double Args::GetDouble(const std::string& name, double fallback, Range<double> range) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  return ParseDouble(it->second, range, "option " + name);
}

Size2 Args::GetSize(const std::string& name, Size2 fallback, Range<int> side) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  const std::string& text = it->second;
  const size_t x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == text.size()) {
    throw InputError("option " + name + " expects WIDTHxHEIGHT (e.g. 640x480), got '" + text + "'");
  }
  return {ParseInt(text.substr(0, x), side, "option " + name + " width"),
          ParseInt(text.substr(x + 1), side, "option " + name + " height")};
}

std::vector<int> Args::GetIntList(const std::string& name, std::size_t count, Range<int> range) const {
  auto it = values_.find(name);
  if (it == values_.end()) return {};
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(it->second);
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (!it->second.empty() && it->second.back() == ',') parts.push_back("");
  if (parts.size() != count) {
    throw InputError("option " + name + " expects " + std::to_string(count) + " comma-separated integers, got '" +
                     it->second + "'");
  }
  std::vector<int> values;
  for (const std::string& p : parts) values.push_back(ParseInt(p, range, "option " + name));
  return values;
}

std::string Args::GetChoice(const std::string& name, const std::vector<std::string>& choices,
                            const std::string& fallback) const {
  const std::string value = Get(name, fallback);
  for (const auto& c : choices) {
    if (c == value) return value;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
  throw InputError("option " + name + " must be one of " + list + ", got '" + value + "'");
}

namespace {

namespace fs = std::filesystem;

// Absolute, with "..", "." and the symbolic links of the existing part resolved.
fs::path Resolved(const fs::path& path) {
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal() : resolved;
}

bool SameFile(const fs::path& a, const fs::path& b) {
  if (Resolved(a) == Resolved(b)) return true;
  struct stat sa {}, sb {};
  // Hard links: one inode under two names.
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

// Whether a folder the command fills would take `input`'s place: it is the input folder, or the input is a file
// directly in it (where an output of the same name would land). Folders deeper down are left alone.
bool Overlaps(const fs::path& input, const fs::path& dir) {
  const fs::path in = Resolved(input), d = Resolved(dir);
  std::error_code ec;
  if (SameFile(in, d)) return true;
  return !fs::is_directory(in, ec) && SameFile(in.parent_path(), d);
}

}  // namespace

FileClaims& FileClaims::Input(const std::string& option, const fs::path& path) {
  if (!path.empty()) inputs_.push_back({option, path});
  return *this;
}

FileClaims& FileClaims::Output(const std::string& option, const fs::path& path) {
  if (!path.empty()) outputs_.push_back({option, path});
  return *this;
}

FileClaims& FileClaims::OutputDir(const std::string& option, const fs::path& dir) {
  if (!dir.empty()) output_dirs_.push_back({option, dir});
  return *this;
}

void FileClaims::Check() const {
  for (size_t i = 0; i < outputs_.size(); ++i) {
    const Claim& out = outputs_[i];
    for (size_t j = 0; j < i; ++j) {
      if (SameFile(out.path, outputs_[j].path)) {
        throw InputError(outputs_[j].option + " and " + out.option + " name the same file '" + out.path.string() +
                         "'; give each its own");
      }
    }
    for (const Claim& in : inputs_) {
      if (SameFile(out.path, in.path)) {
        throw InputError("output " + out.option + " '" + out.path.string() + "' is the input " + in.option +
                         "; writing it would destroy the input");
      }
    }
    std::error_code ec;
    if (fs::is_directory(out.path, ec)) throw InputError(out.option + " '" + out.path.string() + "' is a directory");
    if (!force_ && fs::exists(out.path, ec)) {
      throw InputError(out.option + " '" + out.path.string() + "' exists; pass --force to overwrite it");
    }
  }
  for (const Claim& dir : output_dirs_) {
    for (const Claim& in : inputs_) {
      std::error_code ec;
      if (fs::exists(in.path, ec) && Overlaps(in.path, dir.path)) {
        throw InputError("output folder " + dir.option + " '" + dir.path.string() + "' holds the input " + in.option +
                         " '" + in.path.string() + "'; write the outputs elsewhere");
      }
    }
  }
}

}  // namespace covis::cli
