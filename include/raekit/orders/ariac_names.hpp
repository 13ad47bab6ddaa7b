#pragma once
/// ARIAC 2019's model names for the parts of a trial, as its gear.py gives them, so that a
/// `faulty_products` name marks the part it marks in the competition (docs/orders.md, "ARIAC
/// names").
///
/// gear.py (osrf/ariac 0fb5984, initialize_model_id_mappings and get_next_model_id): every part of
/// `models_over_bins` and `models_to_spawn` is named `<type>_<id>`. The ids of a type are 1..30,
/// or, when the trial has `random_seed`, 30 ids of `random.sample(range(150), 150)` after
/// `random.seed(random_seed)`, taken 30 per type in the order disk, gasket, gear, piston rod,
/// pulley. Bins and spawns share one counter per type and are visited in Python 2.7 dict order
/// of the file's keys (top level, bin names, spawn frames, model names within a frame); within a
/// grid, x index outer, y inner. Bins are numbered whether or not they are inserted. Belt parts
/// come from a pool per type named `<type>_<index>` from 0 (gear.world.template), so one name can
/// mark a bin part and a belt part at once. 2020's coloured types are named `<type>_<colour>_<id>`
/// with one counter per colour.
#include <string>
#include <vector>

#include "raekit/orders/trial.hpp"

namespace raekit::orders {

/// ARIAC names at most this many parts of a type (gear.py's max_count_per_model): ARIAC itself
/// fails on more; we leave the rest unnamed and warn.
inline constexpr int kAriacMaxPerType = 30;

struct AriacNames {
  /// One per Trial::bins entry, one name per BinGrid::poses() entry; "" beyond 30 of a type.
  std::vector<std::vector<std::string>> bins;
  /// One per Trial::spawns entry; "" beyond 30 of a type.
  std::vector<std::string> spawns;
  /// `file: ...` for types with more parts than ARIAC can name.
  std::vector<std::string> warnings;
};

/// The names gear.py gives the bin and spawn parts of `t`.
[[nodiscard]] AriacNames ariac_names(const Trial& t);

/// The model ids of ARIAC type `type` ("gear_part", 2020's "gear_part_red") in the order gear.py
/// hands them out: 1..30, or the random_seed permutation's slice; empty for an unknown type and
/// for 2020's coloured types under random_seed (their list is not emulated).
[[nodiscard]] std::vector<long> ariac_ids(const Trial& t, const std::string& type);

}  // namespace raekit::orders
