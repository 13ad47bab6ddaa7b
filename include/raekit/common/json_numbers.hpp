#pragma once
// Integer reads for the readers of what raekit writes (result files, runs.jsonl, sweep summaries,
// traces), which are also read from files people copy, edit and truncate.
//
// Why not nlohmann's get<int>() / get_to / value: on a floating-point value it is a plain
// static_cast, undefined behaviour when the value does not fit (fuzz/fuzz_results found `7.8e110`
// in an integer field). These accept an integer, or a float with an integral value, that fits T;
// anything else throws std::invalid_argument naming the value. Floating-point fields keep
// nlohmann's reads (any finite or infinite double is defined behaviour there).

#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace raekit {

/// `v` as T (int, long, std::uint64_t, ...). Throws std::invalid_argument unless it is a number
/// whose value is integral and within T's range.
template <class T>
[[nodiscard]] T json_int(const nlohmann::json& v);

/// j.at(key) as T (nlohmann::json::out_of_range when missing, like get_to).
template <class T>
void get_int(const nlohmann::json& j, const char* key, T& out) {
  const nlohmann::json& v = j.at(key);
  try {
    out = json_int<T>(v);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(key) + ": " + e.what());
  }
}

/// j[key] as T, or `fallback` when j has no such key (like nlohmann's value()).
template <class T>
[[nodiscard]] T value_int(const nlohmann::json& j, const char* key, T fallback) {
  if (!j.contains(key)) return fallback;
  T out;
  get_int(j, key, out);
  return out;
}

/// An object of integers ({"no good part": 3, ...}).
[[nodiscard]] std::map<std::string, int> json_int_map(const nlohmann::json& v);

extern template int json_int<int>(const nlohmann::json&);
extern template long json_int<long>(const nlohmann::json&);
extern template unsigned long json_int<unsigned long>(const nlohmann::json&);

}  // namespace raekit
