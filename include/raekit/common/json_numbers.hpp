#pragma once
// A guard for the readers of what raekit writes (result files, runs.jsonl, sweep summaries).

#include <nlohmann/json.hpp>

namespace raekit {

/// Throws std::invalid_argument if `j` holds a floating-point number that no integer field could
/// take: NaN, infinite, or beyond int's range (|x| >= 2^31).
///
/// Why: nlohmann's get<int>() (and get_to, value) on a floating-point value is a plain
/// static_cast, undefined behaviour when the value does not fit (fuzz/fuzz_results found
/// `7.8e110` in an integer field). Checking every integer field by its type at each reader would
/// leave the next added field unguarded; no measurement raekit writes as a floating-point number
/// (times, costs, means, fractions, memory in MB) comes near 2^31, so the whole document is checked
/// once. Integers are left alone: integer-to-integer conversion is defined behaviour.
void require_int_range_floats(const nlohmann::json& j);

}  // namespace raekit
