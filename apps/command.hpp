#pragma once
// A registry of subcommands keyed by name: each apps/cmd_<name>.cpp registers itself with
// RAEKIT_COMMAND, so adding a subcommand never touches main.cpp.
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>

namespace raekit::app {

/// Configure `sub` (options, flags); return the action main() runs when `sub` was chosen.
/// The action returns the exit code: 0 ok, 1 failure of the job, 2 bad input.
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandInfo {
  std::string description;
  CommandSetup setup;
};

inline std::map<std::string, CommandInfo>& command_registry() {
  static std::map<std::string, CommandInfo> r;
  return r;
}

struct CommandRegistrar {
  CommandRegistrar(const std::string& name, std::string description, CommandSetup setup) {
    command_registry()[name] = {std::move(description), std::move(setup)};
  }
};

}  // namespace raekit::app

#define RAEKIT_CONCAT2(a, b) a##b
#define RAEKIT_CONCAT(a, b) RAEKIT_CONCAT2(a, b)
/// RAEKIT_COMMAND("validate", "Check order files", [](CLI::App& sub) { ...; return [=]{...}; });
#define RAEKIT_COMMAND(name, description, setup) \
  static const ::raekit::app::CommandRegistrar RAEKIT_CONCAT(raekit_cmd_, __LINE__){name, description, setup}
