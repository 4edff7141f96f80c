#include "sw/cli/args.h"

#include <cerrno>
#include <cstdlib>

#include "sw/core/error.h"

namespace covis::cli {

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

int Args::GetInt(const std::string& name, int fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  const char* text = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < -2147483647L || value > 2147483647L) {
    throw InputError("option " + name + " expects an integer, got '" + it->second + "'");
  }
  return static_cast<int>(value);
}

double Args::GetDouble(const std::string& name, double fallback) const {
  auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  const char* text = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  if (errno != 0 || end == text || *end != '\0') {
    throw InputError("option " + name + " expects a number, got '" + it->second + "'");
  }
  return value;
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

}  // namespace covis::cli
