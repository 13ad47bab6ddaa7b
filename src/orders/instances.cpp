#include "raekit/orders/instances.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "raekit/common/error.hpp"

namespace raekit::orders {
namespace {

// splitmix64 (Steele et al.): turns run_seed and a stream tag into well-mixed 64-bit seeds, so
// the faulty draws and the belt jitter are independent streams of the same run seed.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}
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
  if (auto it = t.aliases.find(n.type); it != t.aliases.end()) n.type = it->second;
  n.index = std::stol(digits);
  return n;
}

}  // namespace

double u01(std::uint64_t raw) { return static_cast<double>(raw >> 11) * 0x1.0p-53; }

std::vector<PartInstance> nominal_parts(const Trial& t) {
  std::vector<PartInstance> out;
  std::map<std::string, int> next;  // per-type counter
  auto add = [&](PartInstance p) {
    p.name = fmt::format("{}_{}", p.type, next[p.type]++);
    out.push_back(std::move(p));
  };
  if (t.insert_models_over_bins) {
    for (int bin = 1; bin <= 6; ++bin)
      for (const auto& g : t.bins) {
        if (g.bin != bin) continue;
        for (const Pose& pose : g.poses()) {
          PartInstance p;
          p.type = g.type;
          p.source = PartInstance::Source::Bin;
          p.bin = bin;
          p.frame = fmt::format("bin{}", bin);
          p.pose = pose;
          add(std::move(p));
        }
      }
  }
  for (const auto& s : t.spawns) {
    PartInstance p;
    p.type = s.type;
    p.source = PartInstance::Source::Spawn;
    p.frame = s.frame;
    p.pose = s.pose;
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
  for (const auto& a : arr) {
    PartInstance p;
    p.type = a.a->type;
    p.source = PartInstance::Source::Belt;
    p.frame = "belt";
    p.pose = a.a->pose;
    p.spawn_time = a.time;
    add(std::move(p));
  }
  return out;
}

FaultyResolution resolve_faulty(const Trial& t) {
  FaultyResolution r;
  if (t.faulty.empty()) return r;
  std::map<std::string, long> count;
  for (const auto& p : nominal_parts(t)) ++count[p.type];
  auto line_at = [&](std::size_t i) {
    return i < t.faulty_locs.size() ? t.faulty_locs[i].line : 0;
  };
  auto warn = [&](std::size_t i, const std::string& msg) {
    const int l = line_at(i);
    r.warnings.push_back(l > 0 ? fmt::format("{}:{}: {}", t.file, l, msg)
                               : fmt::format("{}: {}", t.file, msg));
  };
  std::vector<Name> names(t.faulty.size());
  for (std::size_t i = 0; i < t.faulty.size(); ++i) {
    names[i] = split_name(t, t.faulty[i]);
    if (names[i].index < 0)
      throw InputError(t.file, line_at(i),
                       fmt::format("faulty part '{}' is not a name like gear_part_3", t.faulty[i]));
    if (count[names[i].type] == 0)
      throw InputError(t.file, line_at(i),
                       fmt::format("faulty part '{}': the trial has no {} (nothing to make faulty)",
                                   t.faulty[i], names[i].type));
  }
  std::set<std::string> used;
  // Pass 1: names that exist claim themselves, so a remapped name never steals them.
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].index >= count[names[i].type]) continue;
    const std::string n = fmt::format("{}_{}", names[i].type, names[i].index);
    if (!used.insert(n).second) {
      warn(i, fmt::format("faulty part '{}' is listed twice; counted once", t.faulty[i]));
      continue;
    }
    r.names.push_back(n);
  }
  // Pass 2: ARIAC randomises ids when random_seed is set; map them to index mod count, then the
  // next unused index of the type (wrapping).
  for (std::size_t i = 0; i < names.size(); ++i) {
    const long c = count[names[i].type];
    if (names[i].index < c) continue;
    const long k0 = names[i].index % c;
    bool placed = false;
    for (long d = 0; d < c && !placed; ++d) {
      const std::string n = fmt::format("{}_{}", names[i].type, (k0 + d) % c);
      if (used.count(n)) continue;
      used.insert(n);
      r.names.push_back(n);
      warn(i, fmt::format("faulty part '{}' does not exist (only {} {}); using '{}'", t.faulty[i],
                          c, names[i].type, n));
      placed = true;
    }
    if (!placed)
      warn(i, fmt::format("faulty part '{}': every {} is already faulty; ignored", t.faulty[i],
                          names[i].type));
  }
  return r;
}

std::vector<PartInstance> plan_parts(const Trial& t, std::uint64_t run_seed) {
  std::vector<PartInstance> parts = nominal_parts(t);
  const FaultyResolution fr = resolve_faulty(t);
  const std::set<std::string> listed(fr.names.begin(), fr.names.end());
  std::mt19937_64 frng(splitmix64(run_seed ^ kFaultyStream));
  std::mt19937_64 jrng(splitmix64(run_seed ^ kJitterStream));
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
