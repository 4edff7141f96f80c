#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace covis::cli {

// A small, strict option parser: "--name value" and "--name=value" options, "--flag" switches, and positional
// words. Unknown options, missing values and malformed numbers are errors (InputError) naming the option.
class Args {
 public:
  // `options` take a value, `flags` do not.
  Args(const std::vector<std::string>& args, const std::set<std::string>& options, const std::set<std::string>& flags);

  bool Has(const std::string& name) const;
  std::string Get(const std::string& name, const std::string& fallback) const;
  std::string Require(const std::string& name) const;
  int GetInt(const std::string& name, int fallback) const;
  double GetDouble(const std::string& name, double fallback) const;
  bool Flag(const std::string& name) const { return flags_.count(name) != 0; }
  const std::vector<std::string>& Positional() const { return positional_; }

  // Value of `name`, which must be one of `choices`; throws InputError listing them otherwise.
  std::string GetChoice(const std::string& name, const std::vector<std::string>& choices, const std::string& fallback) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace covis::cli
