// The kitting methods: one family per file in methods/ (methods/families.hpp), registered here
// in a fixed order. The queries they share are in methods/queries.cpp, their preconditions in
// methods/preconditions.cpp, their shared steps in methods/common.cpp.
#include "raekit/domain/methods.hpp"

#include <cmath>
#include <stdexcept>

#include "methods/families.hpp"

namespace raekit::domain {

void MethodOptions::validate() const {
  for (double v : {pregrasp, approach_extra, lift, tray_lift, place_above, place_gap, wait_for_part,
                   time_reserve, arm_spacing, spot_wait_max, belt_lead, belt_descend, belt_hover,
                   await_belt_within, await_belt_max, belt_first_within, slot_time}) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument("MethodOptions: every distance and time must be > 0");
  }
  if (max_attempts < 1) throw std::invalid_argument("MethodOptions: max_attempts must be >= 1");
  if (flip_tries < 0) throw std::invalid_argument("MethodOptions: flip_tries must be >= 0");
  if (later_order_weight < 1)
    throw std::invalid_argument("MethodOptions: later_order_weight must be >= 1");
  if (stock_spare < 0 || !(stock_idle >= 0.0) || !std::isfinite(stock_idle))
    throw std::invalid_argument("MethodOptions: stock_spare and stock_idle must be >= 0");
}

void register_methods(acting::MethodLibrary& lib, const MethodOptions& o) {
  o.validate();
  // Top of the task tree first; within a task, the files add methods in RAE's order of
  // preference.
  methods::register_order(lib, o);
  methods::register_kit(lib, o);
  methods::register_slot(lib, o);
  methods::register_transfer(lib, o);
  methods::register_flip(lib, o);
  methods::register_pick(lib, o);
  methods::register_place(lib, o);
  methods::register_qc(lib, o);
  methods::register_discard(lib, o);
  methods::register_hands(lib, o);
  methods::register_stock(lib, o);
}

acting::MethodLibrary make_library(const MethodOptions& options) {
  acting::MethodLibrary lib;
  register_methods(lib, options);
  return lib;
}

}  // namespace raekit::domain
