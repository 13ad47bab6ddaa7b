#pragma once
/// Values and tasks of the generic acting engine: a small variant (int64, double, string, or a list
/// of these) and a task = a name applied to values, e.g. fetch("gear_part", 2).
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace raekit::acting {

/// A task argument, method parameter or command argument: int64, double, string, or a list.
class Value {
 public:
  using List = std::vector<Value>;

  /// The integer 0.
  Value() : v_(std::int64_t{0}) {}
  Value(int i) : v_(std::int64_t{i}) {}                // NOLINT(google-explicit-constructor)
  Value(long i) : v_(std::int64_t{i}) {}               // NOLINT(google-explicit-constructor)
  Value(long long i) : v_(std::int64_t(i)) {}          // NOLINT(google-explicit-constructor)
  Value(unsigned i) : v_(std::int64_t{i}) {}           // NOLINT(google-explicit-constructor)
  Value(unsigned long i) : v_(std::int64_t(i)) {}      // NOLINT(google-explicit-constructor)
  Value(double d) : v_(d) {}                           // NOLINT(google-explicit-constructor)
  Value(std::string s) : v_(std::move(s)) {}           // NOLINT(google-explicit-constructor)
  Value(const char* s) : v_(std::string(s)) {}         // NOLINT(google-explicit-constructor)
  Value(List l) : v_(std::move(l)) {}                  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool is_int() const { return std::holds_alternative<std::int64_t>(v_); }
  [[nodiscard]] bool is_double() const { return std::holds_alternative<double>(v_); }
  [[nodiscard]] bool is_string() const { return std::holds_alternative<std::string>(v_); }
  [[nodiscard]] bool is_list() const { return std::holds_alternative<List>(v_); }

  /// The integer; throws std::invalid_argument when the value is not an int.
  [[nodiscard]] std::int64_t as_int() const;
  /// The number (an int is converted); throws std::invalid_argument for strings and lists.
  [[nodiscard]] double as_double() const;
  /// The string; throws std::invalid_argument when the value is not a string.
  [[nodiscard]] const std::string& as_string() const;
  /// The list; throws std::invalid_argument when the value is not a list.
  [[nodiscard]] const List& as_list() const;

  /// Readable form: 3, 0.5, "abc" unquoted (abc), lists as [a, b].
  [[nodiscard]] std::string to_string() const;

  /// Same alternative and equal contents (1 != 1.0).
  friend bool operator==(const Value& a, const Value& b);
  /// A total order (by alternative, then contents), for sets and maps of values.
  friend bool operator<(const Value& a, const Value& b);

 private:
  std::variant<std::int64_t, double, std::string, List> v_;
};

/// A list of values (task arguments, method parameters, command arguments).
using Values = std::vector<Value>;

/// "a, b, c".
[[nodiscard]] std::string join(const Values& values);

/// A task (or an event): a name and arguments, e.g. fetch(gear_part, 2).
struct Task {
  std::string name;
  Values args;

  /// "name(a, b)".
  [[nodiscard]] std::string to_string() const;
  friend bool operator==(const Task& a, const Task& b) {
    return a.name == b.name && a.args == b.args;
  }
};

}  // namespace raekit::acting
