#pragma once
/// Errors for bad input (configuration, order files): reported as `file:line: message`, exit 2.
#include <stdexcept>
#include <string>

namespace raekit {

/// Exit code for bad input (a malformed order, a bad option).
inline constexpr int kExitBadInput = 2;

/// A configuration or input error located in a file. what() is `file:line: message`
/// (or `file: message` when the line is unknown, line = 0).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string message);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace raekit
