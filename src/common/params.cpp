#include "raekit/common/params.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace raekit {

namespace {

[[noreturn]] void bad_value(const std::string& name, const std::string& value, const char* kind) {
  throw std::invalid_argument(fmt::format("parameter {}: '{}' is not {}", name, value, kind));
}

}  // namespace

void ParamSet::declare(Param p) {
  if (has(p.name)) throw std::logic_error("ParamSet: " + p.name + " declared twice");
  params_.push_back(std::move(p));
}

void ParamSet::declare(std::string name, std::string description, bool& field) {
  const std::string n = name;
  declare({std::move(name), std::move(description), [&field] { return field ? "true" : "false"; },
           [&field, n](const std::string& v) {
             if (v == "true" || v == "1" || v == "on") field = true;
             else if (v == "false" || v == "0" || v == "off") field = false;
             else bad_value(n, v, "true or false");
           }});
}

void ParamSet::declare(std::string name, std::string description, std::size_t& field) {
  const std::string n = name;
  declare({std::move(name), std::move(description), [&field] { return std::to_string(field); },
           [&field, n](const std::string& v) {
             // Checked on the text: "-1" must not wrap around to a huge unsigned value.
             std::size_t used = 0;
             unsigned long long x = 0;
             try {
               if (v.empty() || v[0] == '-' || v[0] == '+') throw std::invalid_argument(v);
               x = std::stoull(v, &used);
             } catch (const std::exception&) {
               bad_value(n, v, "a whole number >= 0");
             }
             if (used != v.size()) bad_value(n, v, "a whole number >= 0");
             field = static_cast<std::size_t>(x);
           }});
}

void ParamSet::declare(std::string name, std::string description, double& field) {
  const std::string n = name;
  declare({std::move(name), std::move(description), [&field] { return fmt::format("{}", field); },
           [&field, n](const std::string& v) {
             std::size_t used = 0;
             double x = 0;
             try {
               x = std::stod(v, &used);
             } catch (const std::exception&) {
               bad_value(n, v, "a number");
             }
             if (used != v.size() || !std::isfinite(x)) bad_value(n, v, "a finite number");
             field = x;
           }});
}

void ParamSet::declare(std::string name, std::string description, std::string& field) {
  declare({std::move(name), std::move(description), [&field] { return field; },
           [&field](const std::string& v) { field = v; }});
}

void ParamSet::set(const std::string& name, const std::string& value) const {
  for (const auto& p : params_)
    if (p.name == name) return p.set(value);
  throw std::invalid_argument(
      params_.empty() ? fmt::format("unknown parameter {}: this engine has none", name)
                      : fmt::format("unknown parameter {} (known: {})", name, names()));
}

void ParamSet::set(const std::string& assignment) const {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(fmt::format("'{}': expected NAME=VALUE", assignment));
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

bool ParamSet::has(const std::string& name) const {
  for (const auto& p : params_)
    if (p.name == name) return true;
  return false;
}

std::string ParamSet::names() const {
  std::string out;
  for (const auto& p : params_) out += (out.empty() ? "" : ", ") + p.name;
  return out;
}

}  // namespace raekit
