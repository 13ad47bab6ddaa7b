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
  std::string name;  ///< "<type>_<k>", k counting from 0 per type (see plan_parts)
  std::string type;
  enum class Source { Bin, Belt, Spawn } source = Source::Bin;
  int bin = 0;        ///< 1..6 for Source::Bin, else 0
  std::string frame;  ///< "bin3", "belt", or a models_to_spawn frame
  /// In `frame`: bin frame = layout::bin_corner(bin); belt frame = layout::belt_origin().
  Pose pose;
  double spawn_time = 0;  ///< seconds; belt: the (jittered) arrival time, others 0
  bool faulty = false;
};

/// All parts, in naming order: bins bin1..bin6 (within a bin grids in file order, x index outer,
/// y inner), then models_to_spawn in file order, then belt arrivals by nominal time over all
/// cycles (cycle c arrives at time + c * belt_cycle_period(t)). Faulty: Trial::faulty resolved
/// by resolve_faulty(), plus each part faulty with probability raekit.faulty_fraction; belt
/// times get N(0, raekit.belt_jitter) noise (clamped >= 0). Random draws come from
/// std::mt19937_64 streams seeded from `run_seed` with portable sampling, so the result is the
/// same on every platform and standard library. Names never depend on `run_seed`.
[[nodiscard]] std::vector<PartInstance> plan_parts(const Trial& t, std::uint64_t run_seed);

/// The result of mapping Trial::faulty onto existing instances.
struct FaultyResolution {
  std::vector<std::string> names;     ///< existing instance names, no duplicates
  std::vector<std::string> warnings;  ///< `file:line: ...` for remapped/duplicate names
};

/// Map each Trial::faulty name onto an existing instance: names that exist are taken as they
/// are; a name `<type>_<n>` whose n does not exist becomes `<type>_<n mod count>`, or the next
/// unused index of that type (wrapping) on a collision, with a warning. Throws InputError when
/// the name is malformed or its type has no instance in the trial.
[[nodiscard]] FaultyResolution resolve_faulty(const Trial& t);

/// All parts in naming order as the file describes them: no faults beyond none, no jitter
/// (plan_parts starts from this; resolve_faulty counts instances of each type in it).
[[nodiscard]] std::vector<PartInstance> nominal_parts(const Trial& t);

/// Uniform double in [0, 1) from the top 53 bits of one mt19937_64 output (portable, unlike
/// std::uniform_real_distribution whose algorithm differs across standard libraries).
[[nodiscard]] double u01(std::uint64_t raw);

}  // namespace raekit::orders
