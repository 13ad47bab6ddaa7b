#include "raekit/metrics/lost.hpp"

#include <algorithm>
#include <cmath>
#include <regex>

namespace raekit::metrics {

namespace {

/// One thing that went wrong in a shipment and its nominal worth (points before the weight).
struct Unit {
  std::string cause;
  double worth = 0.0;
};

/// Split `gap` over `units` in proportion to their worth, largest remainder first (ties: the
/// earlier unit), into `out`.
void split(int gap, const std::vector<Unit>& units, std::map<std::string, int>& out) {
  double total = 0.0;
  for (const auto& u : units) total += u.worth;
  if (units.empty() || total <= 0.0) return;
  std::vector<int> share(units.size());
  std::vector<std::pair<double, std::size_t>> rest;
  int given = 0;
  for (std::size_t i = 0; i < units.size(); ++i) {
    const double exact = gap * units[i].worth / total;
    share[i] = static_cast<int>(std::floor(exact));
    given += share[i];
    rest.push_back({exact - share[i], i});
  }
  std::stable_sort(rest.begin(), rest.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t j = 0; given < gap; ++j, ++given) ++share[rest[j % rest.size()].second];
  for (std::size_t i = 0; i < units.size(); ++i)
    if (share[i] > 0) out[units[i].cause] += share[i];
}

const ShipmentScore* find_shipment(const TrialScore& t, const std::string& root, int k,
                                   int* weight) {
  for (const auto& o : t.orders)
    if (base_order_id(o.id) == root)
      for (const auto& s : o.shipments)
        if (s.shipment_index == k) {
          *weight = o.weight;
          return &s;
        }
  return nullptr;
}

}  // namespace

std::string cause_of_reason(const std::string& reason) {
  auto has = [&](const char* s) { return reason.find(s) != std::string::npos; };
  if (has("out of time")) return "out of time";
  if (has("no good part")) return "no good part";
  if (has("flipping") || has("flipped")) return "flipping";
  if (has("gave up after") || has("could not transfer") || has("every method failed"))
    return "transfer failed";
  if (has("quality-checked") || has("blackout")) return "sensor blackout";
  return "other";
}

bool parse_product_note(const std::string& note, ProductNote& out) {
  static const std::regex re(R"(^(\S+) shipment (\d+) \S+ \(([a-z_]+)\): (.*)$)");
  std::smatch m;
  if (!std::regex_match(note, m, re)) return false;
  out.root = base_order_id(m[1].str());
  out.shipment = std::stoi(m[2].str());
  out.type = m[3].str();
  out.cause = cause_of_reason(m[4].str());
  return true;
}

std::map<std::string, int> lost_by_cause(const TrialScore& actual, const TrialScore& perfect,
                                         const std::vector<std::string>& notes, bool unstable) {
  std::map<std::string, int> out;
  if (actual.arm_collision) {
    if (perfect.total > 0) out["arm collision"] = perfect.total;
    return out;
  }
  std::vector<ProductNote> product_notes;
  std::map<std::string, bool> abandoned;  // order root -> its fulfilment failed
  for (const auto& n : notes) {
    ProductNote p;
    if (parse_product_note(n, p)) {
      product_notes.push_back(p);
    } else if (const auto at = n.find(": fulfilment failed"); at != std::string::npos) {
      abandoned[base_order_id(n.substr(0, at))] = true;
    }
  }
  std::vector<bool> used(product_notes.size(), false);
  const int point_worth = actual.rules == ScoreRules::Ariac2020 ? 3 : 2;

  for (const auto& po : perfect.orders) {
    const std::string root = base_order_id(po.id);
    for (const auto& ps : po.shipments) {
      int w = po.weight;
      const ShipmentScore* as = find_shipment(actual, root, ps.shipment_index, &w);
      const int have = as ? as->total() * w : 0;
      const int gap = ps.total() * po.weight - have;
      if (gap <= 0) continue;
      const std::string fallback = abandoned.count(root) ? "order abandoned"
                                   : unstable            ? "unstable physics"
                                   : (!as || !as->delivered) ? "not delivered"
                                                             : "missing (no reason noted)";
      if (!as) {  // the run never saw this order
        out[abandoned.count(root) || !unstable ? "order never announced" : "unstable physics"] +=
            gap;
        continue;
      }
      if (as->delivered && as->wrong_agv) {
        out["wrong AGV"] += gap;
        continue;
      }
      // The cause of the first unused note of this shipment that `fits` (and marks it used),
      // else `otherwise`.
      auto take_cause = [&](auto fits, const std::string& otherwise) {
        for (std::size_t j = 0; j < product_notes.size(); ++j) {
          const auto& pn = product_notes[j];
          if (used[j] || pn.root != root || pn.shipment != ps.shipment_index || !fits(pn))
            continue;
          used[j] = true;
          return pn.cause;
        }
        return otherwise;
      };
      std::vector<Unit> units;
      // Products the perfect agent placed and the run did not, per kind, with the agent's notes.
      for (const auto& [kind, n_run] : as->missing_by_type) {
        int n = n_run;
        if (auto it = ps.missing_by_type.find(kind); it != ps.missing_by_type.end())
          n -= it->second;
        // A named reference: clang 14 cannot capture a structured binding in a lambda.
        const std::string& k = kind;
        for (int i = 0; i < n; ++i) {
          const auto of_kind = [&](const ProductNote& pn) { return k.rfind(pn.type, 0) == 0; };
          units.push_back({take_cause(of_kind, fallback), double(point_worth)});
        }
      }
      if (as->delivered) {
        // A pose point lost to a flipped target placed upright is the flip's (its note says so).
        const auto flip = [](const ProductNote& pn) { return pn.cause == "flipping"; };
        for (int i = 0; i < as->misplaced - ps.misplaced; ++i)
          units.push_back({take_cause(flip, "pose miss"), 1.0});
        const double bonus = std::max(0, ps.bonus - as->bonus);
        if (bonus > 0 && units.empty()) {
          // The bonus alone was lost: to a faulty or an unwanted part on the tray.
          units.push_back({as->faulty_removed > 0 ? "faulty part delivered" : "unwanted part",
                           bonus});
        } else if (bonus > 0) {
          // Lost with the missing products: shared among their causes by worth.
          for (auto& u : units) u.worth += bonus / double(units.size());
        }
      }
      if (units.empty()) units.push_back({fallback, 1.0});
      split(gap, units, out);
    }
  }
  return out;
}

std::optional<std::map<std::string, int>> lost_by_cause_of_result(const RunResult& r,
                                                                   const TrialScore& perfect) {
  TrialScore actual;
  actual.rules = perfect.rules;
  actual.arm_collision = r.arm_collision;
  for (const auto& j : r.shipments) {
    ShipmentScore s = shipment_score_from_json(j);
    auto it = std::find_if(actual.orders.begin(), actual.orders.end(),
                           [&](const OrderScore& o) { return o.id == s.order_id; });
    if (it == actual.orders.end()) {
      const auto po = std::find_if(
          perfect.orders.begin(), perfect.orders.end(),
          [&](const OrderScore& p) { return base_order_id(p.id) == base_order_id(s.order_id); });
      if (po == perfect.orders.end()) return std::nullopt;
      OrderScore o;
      o.id = s.order_id;
      o.weight = po->weight;
      actual.orders.push_back(std::move(o));
      it = std::prev(actual.orders.end());
    }
    it->shipments.push_back(std::move(s));
  }
  int total = 0;
  for (const auto& o : actual.orders) total += o.weighted();
  if (actual.arm_collision) total = 0;
  if (total != r.score) return std::nullopt;
  actual.total = total;
  bool unstable = false;
  for (const auto& l : r.lost) unstable = unstable || l.find("became unstable") != std::string::npos;
  return lost_by_cause(actual, perfect, r.lost, unstable);
}

}  // namespace raekit::metrics
