#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "raekit/orders/expr.hpp"

using raekit::orders::eval_expression;
using raekit::orders::ExpressionError;
constexpr double kPi = std::numbers::pi;

TEST(Expression, NumbersParseExactly) {
  EXPECT_EQ(eval_expression("0"), 0.0);
  EXPECT_EQ(eval_expression("0.18255783516786045"), 0.18255783516786045);
  EXPECT_EQ(eval_expression("-2.09224130008687"), -2.09224130008687);
  EXPECT_EQ(eval_expression(".5"), 0.5);
  EXPECT_EQ(eval_expression("1e-3"), 1e-3);
  EXPECT_EQ(eval_expression("2.5E2"), 250.0);
}

TEST(Expression, PiArithmetic) {
  EXPECT_DOUBLE_EQ(eval_expression("pi"), kPi);
  EXPECT_DOUBLE_EQ(eval_expression("pi/2"), kPi / 2);
  EXPECT_DOUBLE_EQ(eval_expression("-pi/4"), -kPi / 4);
  EXPECT_DOUBLE_EQ(eval_expression("3*pi/4"), 3 * kPi / 4);
  EXPECT_DOUBLE_EQ(eval_expression(" 2 * ( pi - 1 ) "), 2 * (kPi - 1));
  EXPECT_DOUBLE_EQ(eval_expression("--pi"), kPi);
  EXPECT_DOUBLE_EQ(eval_expression("+1"), 1.0);
}

TEST(Expression, PrecedenceAndAssociativity) {
  EXPECT_DOUBLE_EQ(eval_expression("1+2*3"), 7.0);
  EXPECT_DOUBLE_EQ(eval_expression("(1+2)*3"), 9.0);
  EXPECT_DOUBLE_EQ(eval_expression("8/4/2"), 1.0);
  EXPECT_DOUBLE_EQ(eval_expression("10-4-3"), 3.0);
  EXPECT_DOUBLE_EQ(eval_expression("-2*-3"), 6.0);
  EXPECT_DOUBLE_EQ(eval_expression("2*-pi"), -2 * kPi);
}

int error_column(const std::string& text) {
  try {
    (void)eval_expression(text);
  } catch (const ExpressionError& e) {
    return e.column();
  }
  return -1;
}

TEST(Expression, ErrorsAreLocated) {
  EXPECT_EQ(error_column(""), 1);
  EXPECT_EQ(error_column("pi/"), 4);
  EXPECT_EQ(error_column("pi/*2"), 4);
  EXPECT_EQ(error_column("2 pi"), 3);
  EXPECT_EQ(error_column("(1+2"), 5);
  EXPECT_EQ(error_column("1+2)"), 4);
  EXPECT_EQ(error_column("abc"), 1);
  EXPECT_EQ(error_column("1/0"), 3);
  EXPECT_EQ(error_column("1/(pi-pi)"), 3);
  EXPECT_EQ(error_column("inf"), 1);
  EXPECT_EQ(error_column("nan"), 1);
  EXPECT_EQ(error_column("__import__('os')"), 1);  // nothing but pi is a name
  EXPECT_EQ(error_column("1e400"), 1);           // out of range
}

TEST(Expression, RejectsHugeInput) {
  EXPECT_THROW((void)eval_expression(std::string(300, '1')), ExpressionError);
  EXPECT_THROW((void)eval_expression(std::string(40, '(') + "1" + std::string(40, ')')),
               ExpressionError);
  EXPECT_THROW((void)eval_expression(std::string(100, '-') + "1"), ExpressionError);
  EXPECT_DOUBLE_EQ(eval_expression(std::string(10, '(') + "1" + std::string(10, ')')), 1.0);
}
