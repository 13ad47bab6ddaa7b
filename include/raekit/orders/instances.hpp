#pragma once
/// Deterministic part instances of a trial: which parts exist, their names, where they start, and
/// which are faulty. Naming and seeding rules: docs/orders.md ("Part instances").
#include <cstdint>
#include <string>
#include <vector>

#include "raekit/common/pose.hpp"
#include "raekit/orders/trial.hpp"

namespace raekit::orders {

/// One part of the cell.
struct PartInstance {
  /// raekit's id: "<type>_<k>", k counting from 0 per type (see plan_parts); the MuJoCo body
  /// name, unique in the cell. Not ARIAC's name (`ariac_name`).
  std::string name;
  std::string type;
  std::string colour;  ///< ARIAC 2020's colour ("red"), "" = none
  enum class Source { Bin, Belt, Spawn } source = Source::Bin;
  int bin = 0;        ///< 1..6 for Source::Bin, else 0
  std::string frame;  ///< "bin3", "belt", or a models_to_spawn frame
  /// ARIAC's model name, which `faulty_products` names (orders/ariac_names.hpp): bins and spawns
  /// `<type>_<id>` as gear.py numbers them, belt `<type>_<belt_index>`; "" when ARIAC has none.
  /// Not unique: a bin part and a belt part can share it.
  std::string ariac_name;
  int grid_x = -1, grid_y = -1;  ///< Source::Bin: gear.py's grid loop indices (idx_x, idx_y)
  int belt_index = -1;           ///< Source::Belt: 0-based per type, in arrival order
  std::string spawn;             ///< Source::Spawn: the models_to_spawn key ("part_3")
  std::string spawn_frame;       ///< Source::Spawn: its reference frame as written (`frame` is
                                 ///< the cell's: "bin2::link" is read as "bin2")
  /// In `frame`: bin frame = layout::bin_corner(bin); belt frame = layout::belt_origin().
  Pose pose;
  double spawn_time = 0;  ///< seconds; belt: the (jittered) arrival time, others 0
  bool faulty = false;
};

/// All parts, in naming order: bins bin1..bin6 (within a bin grids in file order, x index outer,
/// y inner), then models_to_spawn in file order, then belt arrivals by nominal time over all
/// cycles (the belt_index order) (cycle c arrives at time + c * belt_cycle_period(t)). Faulty: Trial::faulty resolved
/// by resolve_faulty(), plus each part faulty with probability raekit.faulty_fraction; belt
/// times get N(0, raekit.belt_jitter) noise (clamped >= 0). Random draws come from
/// std::mt19937_64 streams seeded from `run_seed` with portable sampling, so the result is the
/// same on every platform and standard library. Names never depend on `run_seed`.
[[nodiscard]] std::vector<PartInstance> plan_parts(const Trial& t, std::uint64_t run_seed);

/// The result of mapping Trial::faulty onto existing instances.
struct FaultyResolution {
  std::vector<std::string> names;     ///< instance names (PartInstance::name), no duplicates
  std::vector<std::string> warnings;  ///< `file:line: ...` for names marking nothing, duplicates
};

/// Mark what ARIAC marks: every instance whose `ariac_name` equals a Trial::faulty name (as
/// ARIAC's tray plugin compares model names; a name can mark a bin part and a belt part). A name
/// that marks nothing (also: its type has no part in the trial, which ARIAC accepts), or is
/// listed twice, is a warning. Throws InputError when a name is not `<type>_<n>`.
[[nodiscard]] FaultyResolution resolve_faulty(const Trial& t);

/// All parts in naming order as the file describes them: no faults beyond none, no jitter
/// (plan_parts starts from this; resolve_faulty counts instances of each type in it).
[[nodiscard]] std::vector<PartInstance> nominal_parts(const Trial& t);

/// Uniform double in [0, 1) from the top 53 bits of one mt19937_64 output (portable, unlike
/// std::uniform_real_distribution whose algorithm differs across standard libraries).
[[nodiscard]] double u01(std::uint64_t raw);

}  // namespace raekit::orders
