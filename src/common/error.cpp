#include "raekit/common/error.hpp"

#include <fmt/format.h>

namespace raekit {

static std::string located(const std::string& file, int line, const std::string& msg) {
  return line > 0 ? fmt::format("{}:{}: {}", file, line, msg) : fmt::format("{}: {}", file, msg);
}

InputError::InputError(std::string file, int line, std::string message)
    : std::runtime_error(located(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

}  // namespace raekit
