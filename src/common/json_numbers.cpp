#include "raekit/common/json_numbers.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace raekit {

namespace {

std::string shown(const nlohmann::json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

}  // namespace

template <class T>
T json_int(const nlohmann::json& v) {
  static_assert(std::is_integral_v<T>);
  using L = std::numeric_limits<T>;
  const auto out_of_range = [&] {
    return std::invalid_argument(
        fmt::format("{} is not an integer in [{}, {}]", shown(v), L::min(), L::max()));
  };
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(L::max())) throw out_of_range();
    return static_cast<T>(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if constexpr (std::is_signed_v<T>) {
      if (i < static_cast<std::int64_t>(L::min()) || i > static_cast<std::int64_t>(L::max()))
        throw out_of_range();
    } else {
      if (i < 0 || static_cast<std::uint64_t>(i) > static_cast<std::uint64_t>(L::max()))
        throw out_of_range();
    }
    return static_cast<T>(i);
  }
  if (v.is_number_float()) {
    const double x = v.get<double>();
    // [min, max + 1) in doubles: both bounds are powers of two (or 0), exactly representable.
    const double lo = static_cast<double>(L::min());
    const double hi = static_cast<double>(L::max()) + 1.0;
    if (!(x >= lo && x < hi) || std::floor(x) != x) throw out_of_range();
    return static_cast<T>(x);
  }
  throw std::invalid_argument(fmt::format("{} is not a number", shown(v)));
}

template int json_int<int>(const nlohmann::json&);
template long json_int<long>(const nlohmann::json&);
template unsigned long json_int<unsigned long>(const nlohmann::json&);

std::map<std::string, int> json_int_map(const nlohmann::json& v) {
  if (!v.is_object()) throw std::invalid_argument(fmt::format("{} is not an object", shown(v)));
  std::map<std::string, int> out;
  for (const auto& [k, x] : v.items()) out[k] = json_int<int>(x);
  return out;
}

}  // namespace raekit
