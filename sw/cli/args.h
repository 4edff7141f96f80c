#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace covis::cli {

// The values a numeric option accepts, both ends included. Every numeric option declares one, so a value that
// would exhaust memory or threads (--threads 100000) is refused with its option's name before any work starts.
template <typename T>
struct Range {
  T min;
  T max;
};

// Seeds: any non-negative int (they become uint64_t seeds).
inline constexpr Range<int> kSeedRange{0, 2147483647};
// Frame counts and offsets into a sequence (0 = all / from the start where a command says so).
inline constexpr Range<int> kFrameCountRange{0, 100000000};

// A "WxH" option's value.
struct Size2 {
  int width = 0;
  int height = 0;
};

// A small, strict option parser: "--name value" and "--name=value" options, "--flag" switches, and positional
// words. Unknown options, missing values, malformed numbers and numbers outside their declared Range are errors
// (InputError) naming the option.
class Args {
 public:
  // `options` take a value, `flags` do not.
  Args(const std::vector<std::string>& args, const std::set<std::string>& options, const std::set<std::string>& flags);

  bool Has(const std::string& name) const;
  std::string Get(const std::string& name, const std::string& fallback) const;
  std::string Require(const std::string& name) const;
  // The value of `name`, or `fallback` when the option is absent; a given value outside `range` is an error.
  int GetInt(const std::string& name, int fallback, Range<int> range) const;
  // Finite values only (nan and inf are refused whatever the range).
  double GetDouble(const std::string& name, double fallback, Range<double> range) const;
  // "WxH", each side in `side`.
  Size2 GetSize(const std::string& name, Size2 fallback, Range<int> side) const;
  // N comma-separated integers, each in `range`.
  std::vector<int> GetIntList(const std::string& name, std::size_t count, Range<int> range) const;
  bool Flag(const std::string& name) const { return flags_.count(name) != 0; }
  const std::vector<std::string>& Positional() const { return positional_; }

  // Value of `name`, which must be one of `choices`; throws InputError listing them otherwise.
  std::string GetChoice(const std::string& name, const std::vector<std::string>& choices, const std::string& fallback) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

// Parses `text` as an integer / a finite number in `range`; `what` names the value in the error.
int ParseInt(const std::string& text, Range<int> range, const std::string& what);
double ParseDouble(const std::string& text, Range<double> range, const std::string& what);

// The files one command run reads and writes, checked together before any work starts: an existing output is
// refused unless `force`, and two outputs, or an output and an input, that name the same file are refused
// whatever `force` says (one of them would be lost). Paths are compared after resolving symbolic links and
// "..", and by device and inode when both exist, so two spellings of one file are caught. Empty paths (an
// option not given) are skipped.
class FileClaims {
 public:
  explicit FileClaims(bool force) : force_(force) {}
  // `option` names the path in messages ("--out").
  FileClaims& Input(const std::string& option, const std::filesystem::path& path);
  FileClaims& Output(const std::string& option, const std::filesystem::path& path);
  // A folder the command fills (its own rule decides about a non-empty one): it must not be an input folder
  // nor directly hold an input file, which an output of the same name would overwrite.
  FileClaims& OutputDir(const std::string& option, const std::filesystem::path& dir);
  // Throws InputError for the first conflict.
  void Check() const;

 private:
  struct Claim {
    std::string option;
    std::filesystem::path path;
  };
  bool force_;
  std::vector<Claim> inputs_;
  std::vector<Claim> outputs_;
  std::vector<Claim> output_dirs_;
};

}  // namespace covis::cli
