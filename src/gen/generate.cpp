// Draw, name, write and check one trial (generate.hpp): a draw (builder.hpp) becomes ARIAC
// text, its faulty parts get the names ARIAC's gear.py gives them in that text, and the file is
// parsed back and checked; a draw failing a check is redrawn from the next stream.
#include "raekit/gen/generate.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>

#include "raekit/common/atomic_file.hpp"
#include "raekit/common/error.hpp"
#include "raekit/common/random.hpp"
#include "raekit/gen/builder.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

namespace raekit::gen {

namespace {

using orders::PartInstance;

/// Draws per trial before giving up: a draw fails rarely (a tray too full, a bin too small),
/// so hitting this is a generator bug.
constexpr int kMaxAttempts = 200;

bool debug() {
  static const bool on = [] {
    const char* v = std::getenv("RAEKIT_GEN_DEBUG");
    return v && *v && std::string(v) != "0";
  }();
  return on;
}

std::string describe_order(const DraftOrder& o) {
  std::map<std::string, int> by_type;
  for (const auto& p : o.products) ++by_type[p.type];
  std::vector<std::string> parts;
  for (const auto& [t, n] : by_type) parts.push_back(fmt::format("{} {}", n, t));
  std::string when = o.condition == "time"
                         ? fmt::format("at {} s", o.value)
                         : fmt::format("after {} {} product{}", o.value,
                                       o.condition == "wanted_products" ? "wanted" : "unwanted",
                                       o.value == 1 ? "" : "s");
  std::string what = o.id;
  if (o.id.find("_update_") != std::string::npos)
    what += " (replaces order_0)";
  else if (o.id != "order_0")
    what += " (priority 3 in ARIAC 2019)";
  return fmt::format("{}, announced {}: {} shipment{} to {}; {} product{}{}: {}", what, when,
                     o.shipments, o.shipments == 1 ? "" : "s", fmt::join(o.destinations, ", "),
                     o.products.size(), o.products.size() == 1 ? "" : "s",
                     o.shipments == 1 ? "" : " per shipment", fmt::join(parts, ", "));
}

std::vector<std::string> header(const Profile& p, std::uint64_t seed, const detail::Builder& b,
                                const Draft& d) {
  std::vector<std::string> h = {fmt::format("raekit generate: profile {} seed {}; challenges: {}",
                                            p.name, seed, b.challenges.to_string())};
  for (const auto& o : d.orders) h.push_back("- " + describe_order(o));
  for (const auto& n : b.notes) h.push_back("- " + n);
  if (!d.faulty.empty()) h.push_back(fmt::format("- faulty: {}", fmt::join(d.faulty, ", ")));
  h.push_back(fmt::format("- time limit: {} s", d.time_limit));
  return h;
}

/// The part of the parsed trial that `intent` means.
const PartInstance* find_part(const std::vector<PartInstance>& parts, const Draft& d,
                              const detail::FaultyIntent& intent) {
  for (const auto& p : parts) {
    if (intent.spawn >= 0) {
      if (p.source == PartInstance::Source::Spawn &&
          p.spawn == d.spawns[static_cast<std::size_t>(intent.spawn)].name)
        return &p;
      continue;
    }
    const DraftGrid& g = d.grids[static_cast<std::size_t>(intent.grid)];
    const Eigen::Vector2d at = g.positions()[static_cast<std::size_t>(intent.index)];
    if (p.source == PartInstance::Source::Bin && p.bin == g.bin && p.type == g.type &&
        std::abs(p.pose.xyz.x() - at.x()) < 1e-9 && std::abs(p.pose.xyz.y() - at.y()) < 1e-9)
      return &p;
  }
  return nullptr;
}

/// ARIAC's names of the intended faulty parts in the text `yaml` (whose faulty_products key,
/// if any, already exists: Python 2.7's dict order, hence the names, depends on the keys). A
/// name a belt part also has would mark it too (ARIAC compares names): another part of the
/// same type is taken then, if there is one. Returns in `ids` the raekit ids of every part the
/// names mark.
std::vector<std::string> ariac_faulty_names(const std::string& yaml, const Draft& d,
                                            const detail::Builder& b,
                                            std::vector<std::string>& ids) {
  const orders::Trial t = orders::parse_trial(yaml, "generated");
  const std::vector<PartInstance> parts = orders::nominal_parts(t);
  std::set<std::string> belt_names, taken;
  for (const auto& p : parts)
    if (p.source == PartInstance::Source::Belt) belt_names.insert(p.ariac_name);
  std::vector<std::string> names;
  ids.clear();
  for (std::size_t i = 0; i < b.faulty.size(); ++i) {
    const PartInstance* p = find_part(parts, d, b.faulty[i]);
    if (!p) throw std::logic_error("generate: a faulty part is missing from the parsed trial");
    if (belt_names.count(p->ariac_name) || taken.count(p->name))
      for (const auto& q : parts)
        if (q.type == p->type && q.source != PartInstance::Source::Belt && !q.ariac_name.empty() &&
            !belt_names.count(q.ariac_name) && !taken.count(q.name)) {
          p = &q;
          break;
        }
    taken.insert(p->name);
    names.push_back(p->ariac_name);
  }
  // Where no other part is left (the belt pool names every id up to its size), the belt part
  // is faulty too, as in ARIAC (qual_b_3's gear_part_3); the achievable check then decides.
  const std::set<std::string> listed(names.begin(), names.end());
  for (const auto& p : parts)
    if (listed.count(p.ariac_name)) ids.push_back(p.name);
  return names;
}

/// "" when `yaml` passes every check, else why not.
std::string check(const std::string& yaml, const detail::Builder& b,
                  const std::vector<std::string>& faulty_ids) {
  orders::Trial t;
  try {
    t = orders::parse_trial(yaml, "generated");
  } catch (const InputError& e) {
    return e.what();
  }
  static const std::regex short_warning(
      ".*: orders\\.\\w+ wants \\d+ \\w+ over its shipments but the cell has \\d+");
  for (const auto& w : t.warnings)
    if (!(b.short_in_cell && std::regex_match(w, short_warning))) return "warning: " + w;
  const auto fr = orders::resolve_faulty(t);
  if (std::set<std::string>(fr.names.begin(), fr.names.end()) !=
      std::set<std::string>(faulty_ids.begin(), faulty_ids.end()))
    return fmt::format("faulty parts {} instead of {}", fmt::join(fr.names, ","),
                       fmt::join(faulty_ids, ","));
  std::vector<PartInstance> parts = orders::plan_parts(t, 0);
  const metrics::Achievable a = metrics::achievable_score(t, parts);
  if (b.challenges.has(Challenge::TooFew) ? a.score >= a.max : a.score != a.max)
    return fmt::format("achievable {} of {}", a.score, a.max);
  const ChallengeSet found = detect_challenges(t);
  if (!(found == b.challenges))
    return fmt::format("holds {} instead of {}", found.to_string(), b.challenges.to_string());
  return "";
}

}  // namespace

std::string trial_file_name(const Profile& p, std::uint64_t seed) {
  return fmt::format("gen_{}_{}.yaml", p.name, seed);
}

GeneratedTrial generate_trial(const Profile& profile, std::uint64_t seed) {
  // The stream of a trial depends on its profile and seed only (docs/generate.md, "Seeds").
  const std::uint64_t base = derive_seed(seed, fnv1a(profile.name));
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    Rng rng(splitmix64(base + static_cast<std::uint64_t>(attempt)));
    detail::Builder b(profile, rng);
    if (!b.draw()) {
      if (debug())
        std::cerr << fmt::format("generate: {} seed {} draw {}: incomplete at {}\n", profile.name,
                                 seed, attempt, b.why);
      continue;
    }
    Draft d = b.draft;
    std::vector<std::string> ids;
    if (!b.faulty.empty()) {
      // Placeholders first: the key must exist when the names are read (see ariac_faulty_names).
      d.faulty.clear();
      for (std::size_t i = 0; i < b.faulty.size(); ++i)
        d.faulty.push_back(fmt::format("{}_{}", b.faulty_types[i], 900 + i));
      d.faulty = ariac_faulty_names(emit_yaml(d), d, b, ids);
    }
    d.header = header(profile, seed, b, d);
    std::string yaml = emit_yaml(d);
    const std::string why = check(yaml, b, ids);
    if (!why.empty()) {
      if (debug())
        std::cerr << fmt::format("generate: {} seed {} draw {}: {}\n", profile.name, seed, attempt,
                                 why);
      continue;
    }
    GeneratedTrial g;
    g.profile = profile.name;
    g.seed = seed;
    g.file_name = trial_file_name(profile, seed);
    g.yaml = std::move(yaml);
    g.challenges = b.challenges;
    g.attempts = attempt + 1;
    return g;
  }
  throw std::logic_error(fmt::format("generate: no valid draw for profile {} seed {} in {} tries",
                                     profile.name, seed, kMaxAttempts));
}

void GenerateOptions::validate() const {
  if (!find_profile(profile)) {
    std::vector<std::string> names;
    for (const auto& p : profiles()) names.push_back(p.name);
    throw InputError(
        "generate", 0,
        fmt::format("unknown profile '{}' (known: {})", profile, fmt::join(names, ", ")));
  }
  if (count < 1 || count > kMaxCount)
    throw InputError("generate", 0, fmt::format("--count {} must be in 1..{}", count, kMaxCount));
  if (count - 1 > std::numeric_limits<std::uint64_t>::max() - seed)
    throw InputError("generate", 0,
                     fmt::format("--seed {} with --count {} passes 2^64 - 1", seed, count));
}

void generate_files(const GenerateOptions& o,
                    const std::function<void(const GeneratedTrial&)>& done) {
  o.validate();
  const Profile& p = *find_profile(o.profile);
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec)
      throw InputError(
          "generate", 0,
          fmt::format("-o {}: cannot create the directory: {}", o.out_dir.string(), ec.message()));
    if (!std::filesystem::is_directory(o.out_dir))
      throw InputError("generate", 0, fmt::format("-o {}: not a directory", o.out_dir.string()));
  }
  for (std::uint64_t i = 0; i < o.count; ++i) {
    const GeneratedTrial g = generate_trial(p, o.seed + i);
    if (!o.out_dir.empty()) write_file_atomic(o.out_dir / g.file_name, g.yaml);
    if (done) done(g);
  }
}

}  // namespace raekit::gen
