// covis: one executable, one subcommand per task (`covis help` lists them).
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/cli/command.h"
#include "sw/core/error.h"

namespace covis::cli {

std::map<std::string, Command>& Commands() {
  static std::map<std::string, Command> commands;
  return commands;
}

std::map<std::string, Command>& BenchCommands() {
  static std::map<std::string, Command> commands;
  return commands;
}

namespace {

// A failure that is not an InputError, as one line: OpenCV's own text spans lines and names its source files.
std::string OneLine(const std::exception& e) {
  std::string text;
  if (const auto* cv_error = dynamic_cast<const cv::Exception*>(&e)) {
    text = "OpenCV " + cv_error->func + ": " + cv_error->err;
  } else if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
    text = "out of memory";
  } else {
    text = e.what();
  }
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

int PrintHelp(std::ostream& out) {
  out << "usage: covis <command> [options]\n\ncommands:\n";
  for (const auto& [name, command] : Commands()) out << "  " << name << std::string(12 - std::min<size_t>(name.size(), 11), ' ') << command.summary << "\n";
  if (!BenchCommands().empty()) {
    out << "\nbenchmarks (covis bench <name>):\n";
    for (const auto& [name, command] : BenchCommands()) out << "  " << name << std::string(12 - std::min<size_t>(name.size(), 11), ' ') << command.summary << "\n";
  }
  out << "\n`covis <command> --help` describes a command's options.\n";
  return 0;
}

}  // namespace
}  // namespace covis::cli

int main(int argc, char** argv) {
  using namespace covis::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
    PrintHelp(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  // `covis bench <name>` goes to the bench table when <name> is registered there.
  if (args[0] == "bench" && args.size() > 1 && BenchCommands().count(args[1]) != 0) {
    try {
      return BenchCommands()[args[1]].run(std::vector<std::string>(args.begin() + 2, args.end()));
    } catch (const covis::InputError& e) {
      std::cerr << "covis bench " << args[1] << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "covis bench " << args[1] << ": failed: " << OneLine(e) << "\n";
      return 1;
    }
  }
  auto it = Commands().find(args[0]);
  if (it == Commands().end()) {
    std::cerr << "covis: unknown command '" << args[0] << "'\n";
    PrintHelp(std::cerr);
    return 2;
  }
  try {
    return it->second.run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch (const covis::InputError& e) {
    std::cerr << "covis " << args[0] << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "covis " << args[0] << ": failed: " << OneLine(e) << "\n";
    return 1;
  }
}
