// Self-registration of subcommands, so a new command or study is one new file:
//   static traction::cli::CommandRegistrar reg("sweep", &add_sweep_command);
//   static traction::cli::StudyRegistrar reg("ch3-sweep", &add_ch3_sweep_study);
// (Both live in the `traction` executable, whose objects are always linked.)
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

namespace traction::cli {

/// Everything an added command needs: the app to add to, the exit code to set,
/// and the whole command line (for reports).
struct CommandContext {
  int* rc = nullptr;
  std::string command_line;
};

using Adder = void (*)(CLI::App& parent, const CommandContext& ctx);

std::vector<std::pair<std::string, Adder>>& command_adders();
std::vector<std::pair<std::string, Adder>>& study_adders();

struct CommandRegistrar {
  CommandRegistrar(const char* name, Adder f) { command_adders().emplace_back(name, f); }
};
struct StudyRegistrar {
  StudyRegistrar(const char* name, Adder f) { study_adders().emplace_back(name, f); }
};

}  // namespace traction::cli
