#include "raekit/orders/expr.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace raekit::orders {
namespace {

constexpr std::size_t kMaxLength = 256;
constexpr int kMaxDepth = 32;

class Parser {
 public:
  explicit Parser(std::string_view s) : s_(s) {}

  double parse() {
    skip_space();
    if (pos_ == s_.size()) fail("empty expression");
    const double v = expr(0);
    skip_space();
    if (pos_ != s_.size()) fail(fmt::format("unexpected '{}'", s_[pos_]));
    if (!std::isfinite(v)) fail("result is not finite", 0);
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& msg) { fail(msg, pos_); }
  [[noreturn]] void fail(const std::string& msg, std::size_t at) {
    throw ExpressionError(static_cast<int>(at) + 1, msg);
  }
  void skip_space() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  bool eat(char c) {
    skip_space();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  double expr(int depth) {
    double v = term(depth);
    for (;;) {
      if (eat('+')) v += term(depth);
      else if (eat('-')) v -= term(depth);
      else return v;
    }
  }
  double term(int depth) {
    double v = unary(depth);
    for (;;) {
      if (eat('*')) {
        v *= unary(depth);
      } else if (eat('/')) {
        const std::size_t at = pos_;
        const double d = unary(depth);
        if (d == 0.0) fail("division by zero", at);
        v /= d;
      } else {
        return v;
      }
    }
  }
  double unary(int depth) {
    if (depth > kMaxDepth) fail("expression nested too deeply");
    if (eat('-')) return -unary(depth + 1);
    if (eat('+')) return unary(depth + 1);
    return primary(depth);
  }
  double primary(int depth) {
    skip_space();
    if (pos_ == s_.size()) fail("expected a number, 'pi' or '(' at the end");
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      const double v = expr(depth + 1);
      if (!eat(')')) fail("expected ')'");
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) ||
                                  s_[pos_] == '_'))
        ++pos_;
      const std::string_view name = s_.substr(start, pos_ - start);
      if (name == "pi") return std::numbers::pi;
      fail(fmt::format("unknown name '{}' (only 'pi' is allowed)", name), start);
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      // from_chars: locale-independent and correctly rounded (same double as the literal).
      double v = 0;
      const char* first = s_.data() + pos_;
      const auto [end, ec] = std::from_chars(first, s_.data() + s_.size(), v);
      if (ec != std::errc() || end == first) fail("malformed number");
      pos_ += static_cast<std::size_t>(end - first);
      return v;
    }
    fail(fmt::format("expected a number, 'pi' or '(' but found '{}'", c));
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

}  // namespace

double eval_expression(std::string_view text) {
  if (text.size() > kMaxLength)
    throw ExpressionError(1, fmt::format("expression longer than {} characters", kMaxLength));
  return Parser(text).parse();
}

}  // namespace raekit::orders
