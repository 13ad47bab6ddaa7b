#include "raekit/acting/step.hpp"

namespace raekit::acting {

std::string Command::to_string() const { return name + "(" + join(args) + ")"; }

const char* to_string(CommandState s) {
  switch (s) {
    case CommandState::running:
      return "running";
    case CommandState::done:
      return "done";
    case CommandState::failed:
      return "failed";
  }
  return "?";
}

}  // namespace raekit::acting
