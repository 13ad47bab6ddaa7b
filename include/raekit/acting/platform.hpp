#pragma once
/// The execution platform the engine sends commands to (a robot, a simulator, a test double).
#include <cstdint>

#include "raekit/acting/step.hpp"

namespace raekit::acting {

/// Identifies a triggered command on its platform.
using CommandId = std::uint64_t;

/// Executes commands asynchronously. The engine triggers a command with start() and then polls
/// status() once per Progress of its stack until it is no longer running. A command that cannot
/// even start reports failed on its first status().
class Platform {
 public:
  virtual ~Platform() = default;
  /// Triggers `command`; returns at once.
  [[nodiscard]] virtual CommandId start(const Command& command) = 0;
  /// Where command `id` is.
  [[nodiscard]] virtual CommandStatus status(CommandId id) = 0;
  /// Asks the platform to stop command `id` (the engine no longer waits for it). Default: nothing.
  virtual void cancel(CommandId id) {}
};

}  // namespace raekit::acting
