// The hazards of a draw (faulty parts, drop regions, sensor blackout), the file's other
// settings, and the draw itself (builder.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "raekit/gen/builder.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::gen::detail {

namespace {

namespace L = sim::layout;
using C = Challenge;

double cm(double v) { return std::round(v * 100.0) / 100.0; }
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

}  // namespace

void Builder::draw_faulty() {
  for (const auto& [type, n] : faulty_n_) {
    std::vector<FaultyIntent> cand;
    for (std::size_t g = 0; g < draft.grids.size(); ++g)
      if (draft.grids[g].type == type)
        for (int k = 0; k < draft.grids[g].nx * draft.grids[g].ny; ++k)
          cand.push_back({static_cast<int>(g), k, -1});
    for (std::size_t s = 0; s < draft.spawns.size(); ++s)
      if (draft.spawns[s].type == type) cand.push_back({-1, -1, static_cast<int>(s)});
    rng_.shuffle(cand);
    for (int i = 0; i < n && i < static_cast<int>(cand.size()); ++i) {
      faulty.push_back(cand[static_cast<std::size_t>(i)]);
      faulty_types.push_back(type);
    }
  }
}

void Builder::draw_drops() {
  if (!challenges.has(C::Drops)) return;
  const auto wanted = wanted_types();
  const int n = rng_.integer(1, 2);
  for (int i = 0; i < n; ++i) {
    DraftDrop d;
    d.type = rng_.pick(wanted);
    d.destination_yaw = Angle::decimal(rng_.uniform(-0.5, 0.5));
    // Over a bin that holds the type (sample_dropped_products' bin3_reachable): the part falls
    // back into the bin; else over a tray the type goes to (the quals): it lands on the tray.
    std::vector<int> bins;
    for (const auto& g : draft.grids)
      if (g.type == d.type && g.bin >= 2 && g.bin <= 5) bins.push_back(g.bin);
    if (!bins.empty() && rng_.chance(0.3)) {
      const int b = rng_.pick(bins);
      const double y = L::kBinY[static_cast<std::size_t>(b - 1)];
      d.name = fmt::format("over_bin{}", b);
      d.frame = "world";
      // The bin's box from above its floor; the part lands within 0.1 m of the bin's centre,
      // where both arms reach it (bins 2 and 5 have a corner only one arm reaches).
      d.min = {mm(L::kBinX - L::kBinSize / 2), mm(y - L::kBinSize / 2), 0.8};
      d.max = {mm(L::kBinX + L::kBinSize / 2), mm(y + L::kBinSize / 2), 1.1};
      d.destination = {cm(L::kBinX + rng_.uniform(-0.1, 0.1)), cm(y + rng_.uniform(-0.1, 0.1)),
                       L::kBinFloorZ + 0.04};
      notes.push_back(fmt::format("drop: {} held over bin{} falls back into it", d.type, b));
    } else {
      std::vector<int> agvs;
      for (const auto& o : orders_)
        for (const auto& p : o.order.products)
          if (p.type == d.type)
            for (const auto& dest : o.order.destinations)
              for (int a : {1, 2})
                if (dest == fmt::format("agv{}", a) && !std::count(agvs.begin(), agvs.end(), a))
                  agvs.push_back(a);
      const int a = agvs.empty() ? rng_.integer(1, 2) : rng_.pick(agvs);
      d.name = fmt::format("above_agv_{}", a);
      d.frame = fmt::format("agv{}::kit_tray_{}", a, a);
      const double hx = rng_.chance(0.5) ? 0.3 : 0.4, hy = rng_.chance(0.5) ? 0.3 : 0.4;
      d.min = {-hx, -hy, 0.0};
      d.max = {hx, hy, 0.5};
      d.destination = {cm(rng_.uniform(-0.15, 0.15)), cm(rng_.uniform(-0.25, 0.25)), 0.15};
      notes.push_back(fmt::format("drop: {} held over agv{}'s tray falls onto it", d.type, a));
    }
    for (const auto& other : draft.drops)
      if (other.name == d.name) d.name += "_b";
    draft.drops.push_back(d);
  }
}

void Builder::draw_misc() {
  if (challenges.has(C::Blackout)) {
    const auto& o0 = orders_[0].order;
    const int most = std::min<int>(3, static_cast<int>(o0.products.size()) * o0.shipments);
    draft.blackout = std::make_pair(rng_.integer(1, most), 5.0 * rng_.integer(4, 20));
    notes.push_back(fmt::format("sensor blackout after {} products for {} s", draft.blackout->first,
                                draft.blackout->second));
  }
  if (rng_.chance(p_.random_seed)) draft.random_seed = rng_.integer(1, 999);
  if (rng_.chance(p_.aliases)) {
    // The quals name ordered types order_part1.. (bins and belt keep the real names).
    std::vector<std::string> t = wanted_types();
    rng_.shuffle(t);
    for (std::size_t i = 0; i < t.size(); ++i)
      draft.alias_of[t[i]] = fmt::format("order_part{}", i + 1);
  }
  draft.spawn_extra_models = !draft.spawns.empty() || rng_.chance(0.5);
  if (!too_few_.empty())
    notes.push_back(fmt::format("too few: {} good {} for {} wanted",
                                total_[too_few_] - faulty_n_[too_few_], too_few_,
                                final_demand(too_few_)));
}

bool Builder::draw() {
  draw_challenges();
  draw_structure();
  assign_roles();
  if (!draw_products(orders_[0], nullptr)) return false;
  if (update_ >= 0 && !draw_products(orders_[static_cast<std::size_t>(update_)], &orders_[0]))
    return false;
  if (second_ >= 0 && !draw_products(orders_[static_cast<std::size_t>(second_)], nullptr))
    return false;
  mark_flipped();
  if (update_ >= 0) draw_announcement(orders_[static_cast<std::size_t>(update_)], orders_[0]);
  if (second_ >= 0)
    draw_announcement(orders_[static_cast<std::size_t>(second_)],
                      orders_[static_cast<std::size_t>(update_ >= 0 ? update_ : 0)]);
  for (const auto& o : orders_) draft.orders.push_back(o.order);
  if (!draw_supply()) return false;
  draw_faulty();
  draw_drops();
  draw_misc();
  return true;
}

}  // namespace raekit::gen::detail
