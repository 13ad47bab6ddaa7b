#include "raekit/acting/value.hpp"

#include <charconv>
#include <stdexcept>

namespace raekit::acting {
namespace {

const char* kind_name(std::size_t index) {
  static const char* const kNames[] = {"int", "double", "string", "list"};
  return kNames[index];
}

[[noreturn]] void wrong_type(const char* wanted, std::size_t index, const Value& v) {
  throw std::invalid_argument(std::string("value ") + v.to_string() + " is a " + kind_name(index) +
                              ", not a " + wanted);
}

}  // namespace

std::int64_t Value::as_int() const {
  if (const auto* i = std::get_if<std::int64_t>(&v_)) return *i;
  wrong_type("int", v_.index(), *this);
}

double Value::as_double() const {
  if (const auto* d = std::get_if<double>(&v_)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v_)) return static_cast<double>(*i);
  wrong_type("number", v_.index(), *this);
}

const std::string& Value::as_string() const {
  if (const auto* s = std::get_if<std::string>(&v_)) return *s;
  wrong_type("string", v_.index(), *this);
}

const Value::List& Value::as_list() const {
  if (const auto* l = std::get_if<List>(&v_)) return *l;
  wrong_type("list", v_.index(), *this);
}

std::string Value::to_string() const {
  switch (v_.index()) {
    case 0:
      return std::to_string(std::get<std::int64_t>(v_));
    case 1: {
      char buf[64];
      auto [end, ec] = std::to_chars(buf, buf + sizeof buf, std::get<double>(v_));
      std::string s(buf, end);
      // Keep doubles distinguishable from ints: 2 -> 2.0.
      if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
      return s;
    }
    case 2:
      return std::get<std::string>(v_);
    default:
    {
      std::string s(1, '[');  // (not "[" + ...: GCC 12 warns falsely, -Wrestrict)
      s += join(std::get<List>(v_));
      s += ']';
      return s;
    }
  }
}

bool operator==(const Value& a, const Value& b) { return a.v_ == b.v_; }
bool operator<(const Value& a, const Value& b) { return a.v_ < b.v_; }

std::string join(const Values& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += values[i].to_string();
  }
  return out;
}

std::string Task::to_string() const { return name + "(" + join(args) + ")"; }

}  // namespace raekit::acting
