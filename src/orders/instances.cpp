#include "raekit/orders/instances.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "raekit/common/error.hpp"
#include "raekit/common/random.hpp"
#include "raekit/orders/ariac_names.hpp"

namespace raekit::orders {
namespace {

// Stream tags of derive_seed: the faulty draws and the belt jitter are independent streams of
// the same run seed.
constexpr std::uint64_t kFaultyStream = 0x6661756c7479ULL;  // "faulty"
constexpr std::uint64_t kJitterStream = 0x6a6974746572ULL;  // "jitter"

/// Standard normal by Box-Muller from two u01 draws (hand-rolled for portability, see u01).
double normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - u01(rng());  // (0, 1]: log is finite
  const double u2 = u01(rng());
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

struct Name {
  std::string type;
  long index = -1;
};

/// "<prefix>_<n>" with the prefix resolved through the trial's aliases.
Name split_name(const Trial& t, const std::string& s) {
  const auto us = s.rfind('_');
  if (us == std::string::npos || us + 1 == s.size()) return {};
  const std::string digits = s.substr(us + 1);
  if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return {};
  Name n;
  n.type = s.substr(0, us);
  if (n.type.size() > 6 && n.type.ends_with("_clone")) n.type.resize(n.type.size() - 6);  // 2017 belt
  if (auto it = t.aliases.find(n.type); it != t.aliases.end()) n.type = it->second;
  n.index = std::stol(digits);
  return n;
}

}  // namespace

double u01(std::uint64_t raw) { return to_unit(raw); }

std::vector<PartInstance> nominal_parts(const Trial& t) {
  std::vector<PartInstance> out;
  std::map<std::string, int> next;  // per-type counter
  auto add = [&](PartInstance p) {
    p.name = fmt::format("{}_{}", p.type, next[p.type]++);
    out.push_back(std::move(p));
  };
  const AriacNames ariac = ariac_names(t);
  if (t.insert_models_over_bins) {
    for (int bin = 1; bin <= 6; ++bin)
      for (std::size_t gi = 0; gi < t.bins.size(); ++gi) {
        const BinGrid& g = t.bins[gi];
        if (g.bin != bin) continue;
        const std::vector<Pose> poses = g.poses();
        for (std::size_t k = 0; k < poses.size(); ++k) {
          PartInstance p;
          p.type = g.type;
          p.colour = g.colour;
          p.source = PartInstance::Source::Bin;
          p.bin = bin;
          p.frame = fmt::format("bin{}", bin);
          p.pose = poses[k];
          p.grid_x = static_cast<int>(k) / std::max(1, g.num_y);  // poses(): x outer, y inner
          p.grid_y = static_cast<int>(k) % std::max(1, g.num_y);
          p.ariac_name = ariac.bins[gi][k];
          add(std::move(p));
        }
      }
  }
  for (std::size_t si = 0; si < t.spawns.size(); ++si) {
    const SpawnModel& s = t.spawns[si];
    PartInstance p;
    p.type = s.type;
    p.colour = s.colour;
    p.source = PartInstance::Source::Spawn;
    // Where the cell puts it (an ARIAC model's frame read as ours), and the frame as written.
    const bool mapped = !s.cell_frame.empty();
    p.frame = mapped ? s.cell_frame : s.frame;
    p.pose = mapped ? s.cell_pose : s.pose;
    p.spawn_frame = s.frame;
    p.spawn = s.name;
    p.ariac_name = ariac.spawns[si];
    add(std::move(p));
  }
  // Belt: cycle c repeats the sequence shifted by c periods; sorted by nominal time, ties in
  // file order (cycle-major, then the stable-sorted Trial::belt).
  struct Arrival {
    double time;
    std::size_t order;
    const BeltArrival* a;
  };
  std::vector<Arrival> arr;
  const double period = belt_cycle_period(t);
  for (int c = 0; c < t.belt_cycles; ++c)
    for (const auto& a : t.belt) arr.push_back({a.time + c * period, arr.size(), &a});
  std::stable_sort(arr.begin(), arr.end(),
                   [](const Arrival& x, const Arrival& y) { return x.time < y.time; });
  std::map<std::string, int> belt_next;  // ARIAC's belt pool objects, per type from 0
  for (const auto& a : arr) {
    PartInstance p;
    p.type = a.a->type;
    p.colour = a.a->colour;
    p.source = PartInstance::Source::Belt;
    p.frame = "belt";
    p.pose = a.a->pose;
    p.spawn_time = a.time;
    const std::string ariac = ariac_type(p.type, p.colour);
    p.belt_index = belt_next[ariac]++;
    // 2017's population plugin cloned belt parts as `<type>_clone_<n>` (scoring/README.md); n is
    // taken per type from 0 like the later pools (no golden case pins it).
    p.ariac_name = t.year == 2017 ? fmt::format("{}_clone_{}", ariac, p.belt_index)
                                  : fmt::format("{}_{}", ariac, p.belt_index);
    add(std::move(p));
  }
  return out;
}

FaultyResolution resolve_faulty(const Trial& t) {
  FaultyResolution r;
  if (t.faulty.empty()) return r;
  const std::vector<PartInstance> parts = nominal_parts(t);
  std::map<std::string, long> count;
  std::map<std::string, std::vector<const PartInstance*>> by_ariac;
  for (const auto& p : parts) {
    ++count[ariac_type(p.type, p.colour)];
    if (!p.ariac_name.empty()) by_ariac[p.ariac_name].push_back(&p);
  }
  auto line_at = [&](std::size_t i) {
    return i < t.faulty_locs.size() ? t.faulty_locs[i].line : 0;
  };
  auto warn = [&](std::size_t i, const std::string& msg) {
    const int l = line_at(i);
    r.warnings.push_back(l > 0 ? fmt::format("{}:{}: {}", t.file, l, msg)
                               : fmt::format("{}: {}", t.file, msg));
  };
  std::set<std::string> listed, marked;
  for (std::size_t i = 0; i < t.faulty.size(); ++i) {
    const std::string& f = t.faulty[i];
    const Name n = split_name(t, f);
    if (n.index < 0)
      throw InputError(t.file, line_at(i),
                       fmt::format("faulty part '{}' is not a name like gear_part_3", f));
    if (!listed.insert(f).second) {
      warn(i, fmt::format("faulty part '{}' is listed twice; counted once", f));
      continue;
    }
    const auto it = by_ariac.find(f);
    if (it == by_ariac.end() && count[n.type] == 0) {
      // ARIAC accepts it (its 2020 qual_a_2 lists a gasket it has none of) and marks nothing.
      warn(i, fmt::format("faulty part '{}' marks no part: the trial has no {}", f, n.type));
      continue;
    }
    if (it == by_ariac.end()) {
      std::string known;
      for (const auto& p : parts)
        if (ariac_type(p.type, p.colour) == n.type && p.source != PartInstance::Source::Belt &&
            !p.ariac_name.empty())
          known += (known.empty() ? "" : ", ") + p.ariac_name;
      warn(i, fmt::format("faulty part '{}' marks no part: ARIAC names this trial's {}s {}{}", f,
                          n.type, known.empty() ? "(none in bins or spawns)" : known,
                          t.random_seed ? fmt::format(" (random_seed {})", *t.random_seed) : ""));
      continue;
    }
    for (const PartInstance* p : it->second)
      if (marked.insert(p->name).second) r.names.push_back(p->name);
  }
  return r;
}

std::vector<PartInstance> plan_parts(const Trial& t, std::uint64_t run_seed) {
  std::vector<PartInstance> parts = nominal_parts(t);
  const FaultyResolution fr = resolve_faulty(t);
  const std::set<std::string> listed(fr.names.begin(), fr.names.end());
  std::mt19937_64 frng(derive_seed(run_seed, kFaultyStream));
  std::mt19937_64 jrng(derive_seed(run_seed, kJitterStream));
  const double f = t.raekit.faulty_fraction, jitter = t.raekit.belt_jitter;
  for (auto& p : parts) {
    // One draw per part whatever the outcome, so part k's draw never depends on earlier ones.
    const bool extra = u01(frng()) < f;
    p.faulty = listed.count(p.name) > 0 || extra;
    if (p.source == PartInstance::Source::Belt) {
      const double z = normal(jrng);
      if (jitter > 0) p.spawn_time = std::max(0.0, p.spawn_time + jitter * z);
    }
  }
  return parts;
}

}  // namespace raekit::orders
