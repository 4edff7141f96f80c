#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace covis::cli {

// A subcommand: gets the arguments after its own name, returns the process exit code.
using CommandFn = std::function<int(const std::vector<std::string>& args)>;

struct Command {
  std::string summary;  // one line for `covis help`
  CommandFn run;
};

// Subcommands register themselves from their own source file (see COVIS_CLI_COMMAND), so adding a command
// touches no shared file but the CMake list of the covis executable.
std::map<std::string, Command>& Commands();

struct CommandRegistration {
  CommandRegistration(const std::string& name, const std::string& summary, CommandFn run) {
    Commands()[name] = Command{summary, std::move(run)};
  }
};

// `covis bench <name>` entries. Several modules each own one benchmark, so they register here instead of each
// registering a "bench" command (main dispatches `covis bench <name>` to this table first).
std::map<std::string, Command>& BenchCommands();

struct BenchRegistration {
  BenchRegistration(const std::string& name, const std::string& summary, CommandFn run) {
    BenchCommands()[name] = Command{summary, std::move(run)};
  }
};

}  // namespace covis::cli

#define COVIS_CLI_CONCAT2(a, b) a##b
#define COVIS_CLI_CONCAT(a, b) COVIS_CLI_CONCAT2(a, b)
// COVIS_CLI_COMMAND("fast", "one-line summary", RunFastCommand);
#define COVIS_CLI_COMMAND(name, summary, fn) \
  static const ::covis::cli::CommandRegistration COVIS_CLI_CONCAT(covis_cli_command_, __LINE__)(name, summary, fn)
// COVIS_CLI_BENCH("recognize", "one-line summary", RunBenchRecognize);  ->  `covis bench recognize ...`
#define COVIS_CLI_BENCH(name, summary, fn) \
  static const ::covis::cli::BenchRegistration COVIS_CLI_CONCAT(covis_cli_bench_, __LINE__)(name, summary, fn)
