#pragma once
// A registry of subcommands keyed by name: each apps/cmd_<name>.cpp registers itself with
// RAEKIT_COMMAND, so adding a subcommand never touches main.cpp.
#include <CLI/CLI.hpp>
#include <cmath>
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

/// A whole number >= lo. Checked on the text, so "-1" is refused before it can wrap around an
/// unsigned option (CLI::PositiveNumber's message also names a range that includes 0).
inline CLI::Validator at_least(long long lo) {
  return CLI::Validator(
      [lo](std::string& s) -> std::string {
        const std::string bad = "must be a whole number >= " + std::to_string(lo) + ", got '" + s + "'";
        std::size_t used = 0;
        try {
          if (!s.empty() && s[0] == '-') {
            const long long v = std::stoll(s, &used);
            if (used != s.size() || v < lo) return bad;
          } else {
            const unsigned long long v = std::stoull(s, &used);
            if (used != s.size() || (lo > 0 && v < static_cast<unsigned long long>(lo))) return bad;
          }
        } catch (const std::exception&) {
          return bad;
        }
        return {};
      },
      "INT>=" + std::to_string(lo));
}

/// A finite number >= 0 (seconds).
inline CLI::Validator finite_non_negative() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != s.size() || !std::isfinite(v) || v < 0)
          return "must be a finite number >= 0, got '" + s + "'";
        return {};
      },
      "NUM>=0");
}

}  // namespace raekit::app

#define RAEKIT_CONCAT2(a, b) a##b
#define RAEKIT_CONCAT(a, b) RAEKIT_CONCAT2(a, b)
/// RAEKIT_COMMAND("validate", "Check order files", [](CLI::App& sub) { ...; return [=]{...}; });
#define RAEKIT_COMMAND(name, description, setup) \
  static const ::raekit::app::CommandRegistrar RAEKIT_CONCAT(raekit_cmd_, __LINE__){name, description, setup}
