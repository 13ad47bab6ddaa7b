#pragma once
/// A small, safe evaluator for the arithmetic ARIAC writes in poses ('pi/2', '-pi/4', '3*pi/4').
/// Grammar: expr = term {(+|-) term}; term = unary {(*|/) unary}; unary = (+|-) unary | primary;
/// primary = number | pi | ( expr ). Numbers as in C (`1`, `0.5`, `.5`, `1e-3`). Nothing else:
/// no names but `pi`, no calls, so evaluating a file can never run code.
#include <stdexcept>
#include <string>
#include <string_view>

namespace raekit::orders {

/// A malformed expression. column() is 1-based into the text.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(int column, const std::string& message)
      : std::runtime_error(message), column_(column) {}
  [[nodiscard]] int column() const { return column_; }

 private:
  int column_;
};

/// Evaluate `text`; throws ExpressionError (bad syntax, division by zero, a non-finite result,
/// more than 256 characters or 32 nested parentheses).
[[nodiscard]] double eval_expression(std::string_view text);

}  // namespace raekit::orders
