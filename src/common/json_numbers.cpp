#include "raekit/common/json_numbers.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace raekit {

void require_int_range_floats(const nlohmann::json& j) {
  constexpr double kLimit = 2147483648.0;  // 2^31
  // An explicit stack: the document may nest deeper than the call stack would like.
  std::vector<const nlohmann::json*> todo{&j};
  while (!todo.empty()) {
    const nlohmann::json* v = todo.back();
    todo.pop_back();
    if (v->is_structured()) {
      for (const auto& child : *v) todo.push_back(&child);
    } else if (v->is_number_float()) {
      const double x = v->get<double>();
      if (!std::isfinite(x) || std::fabs(x) >= kLimit)
        throw std::invalid_argument(
            fmt::format("number {} is out of range (raekit writes none beyond +-2^31)", v->dump()));
    }
  }
}

}  // namespace raekit
