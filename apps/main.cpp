// The raekit CLI: thin. Every subcommand lives in apps/cmd_*.cpp and registers itself.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "command.hpp"
#include "raekit/common/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"raekit: robot kitting simulator and batch evaluator (RAE / RAE-Plan on MuJoCo)"};
  app.set_version_flag("--version", std::string("raekit ") + RAEKIT_VERSION);
  app.require_subcommand(1);
  std::map<CLI::App*, std::function<int()>> actions;
  for (auto& [name, info] : raekit::app::command_registry()) {
    CLI::App* sub = app.add_subcommand(name, info.description);
    actions[sub] = info.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : raekit::kExitBadInput;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const raekit::InputError& e) {
    std::cerr << e.what() << "\n";
    return raekit::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "raekit: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
