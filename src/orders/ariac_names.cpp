#include "raekit/orders/ariac_names.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "raekit/orders/py27.hpp"

namespace raekit::orders {
namespace {

// gear.py's possible_products: the order in which random_seed's permutation is dealt out.
const std::vector<std::string>& possible_products() {
  static const std::vector<std::string> p = {"disk_part", "gasket_part", "gear_part",
                                             "piston_rod_part", "pulley_part"};
  return p;
}

std::string bin_key(const BinGrid& g) { return g.key.empty() ? fmt::format("bin{}", g.bin) : g.key; }

/// Hands out ids per type in gear.py's order; a type past its 30 ids gets "" (and is noted).
class Counter {
 public:
  explicit Counter(const Trial& t) : t_(t) {}
  /// `type` is ARIAC's type name: 2020 counts each colour on its own.
  std::string next(const std::string& type) {
    auto it = ids_.find(type);
    if (it == ids_.end()) it = ids_.emplace(type, ariac_ids(t_, type)).first;
    const int k = count_[type]++;
    if (k >= static_cast<int>(it->second.size())) {
      over_[type] = k + 1;
      return "";
    }
    return fmt::format("{}_{}", type, it->second[static_cast<std::size_t>(k)]);
  }
  [[nodiscard]] const std::map<std::string, int>& over() const { return over_; }

 private:
  const Trial& t_;
  std::map<std::string, std::vector<long>> ids_;
  std::map<std::string, int> count_, over_;
};

}  // namespace

std::vector<long> ariac_ids(const Trial& t, const std::string& type) {
  std::vector<long> ids;
  const auto kind = split_part_type(type);
  if (!kind) return ids;
  if (!t.random_seed) {
    for (long i = 1; i <= kAriacMaxPerType; ++i) ids.push_back(i);
    return ids;
  }
  // 2020's coloured types come from another possible_products list, not emulated (the only 2020
  // file with both random_seed and faulty names is its example_custom_config).
  const auto& pp = possible_products();
  const auto at = std::find(pp.begin(), pp.end(), type);
  if (at == pp.end()) return ids;
  const auto slot = static_cast<std::size_t>(at - pp.begin());
  py27::Random rng(*t.random_seed);
  const long total = kAriacMaxPerType * static_cast<long>(pp.size());
  const std::vector<long> perm = rng.sample_range(total, total);
  const auto begin = perm.begin() + static_cast<long>(slot) * kAriacMaxPerType;
  return {begin, begin + kAriacMaxPerType};
}

AriacNames ariac_names(const Trial& t) {
  AriacNames out;
  out.bins.resize(t.bins.size());
  out.spawns.resize(t.spawns.size());
  Counter ids(t);

  // A trial built in code has no key order: take its bins and spawns as if written in that order.
  std::vector<std::string> top = t.top_keys;
  if (top.empty()) top = {"models_over_bins", "models_to_spawn"};
  std::vector<std::string> bins = t.bin_keys;
  if (bins.empty())
    for (const auto& g : t.bins)
      if (std::find(bins.begin(), bins.end(), bin_key(g)) == bins.end()) bins.push_back(bin_key(g));

  auto name_bins = [&] {
    for (const auto& key : py27::yaml_mapping_order(bins)) {
      // Within a bin the types are keys of one mapping, and each type has its own counter, so
      // their order does not matter.
      for (std::size_t i = 0; i < t.bins.size(); ++i) {
        if (bin_key(t.bins[i]) != key) continue;
        const std::size_t n = t.bins[i].poses().size();
        for (std::size_t k = 0; k < n; ++k)
          out.bins[i].push_back(ids.next(ariac_type(t.bins[i].type, t.bins[i].colour)));
      }
    }
  };
  auto name_spawns = [&] {
    std::vector<std::string> frames;
    for (const auto& s : t.spawns)
      if (std::find(frames.begin(), frames.end(), s.frame) == frames.end()) frames.push_back(s.frame);
    for (const auto& frame : py27::yaml_mapping_order(frames)) {
      std::vector<std::string> models;
      for (const auto& s : t.spawns)
        if (s.frame == frame) models.push_back(s.name);
      for (const auto& model : py27::yaml_mapping_order(models))
        for (std::size_t i = 0; i < t.spawns.size(); ++i)
          if (t.spawns[i].frame == frame && t.spawns[i].name == model)
            out.spawns[i] = ids.next(ariac_type(t.spawns[i].type, t.spawns[i].colour));
    }
  };
  for (const auto& key : py27::yaml_mapping_order(top)) {
    if (key == "models_over_bins") name_bins();
    else if (key == "models_to_spawn") name_spawns();
  }

  for (const auto& [type, n] : ids.over())
    out.warnings.push_back(
        n > kAriacMaxPerType
            ? fmt::format("{}: {} {} in bins and spawns: ARIAC names at most {} (its gear.py "
                          "fails on more); the others have no ARIAC name and cannot be marked "
                          "faulty",
                          t.file, n, type, kAriacMaxPerType)
            : fmt::format("{}: {} with random_seed: ARIAC 2020's ids of coloured types are not "
                          "emulated; these parts have no ARIAC name and cannot be marked faulty",
                          t.file, type));
  return out;
}

}  // namespace raekit::orders
