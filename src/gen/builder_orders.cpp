// The orders of a draw: challenges, structure, roles, products and their tray targets,
// announcements (builder.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "raekit/gen/builder.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::gen::detail {

namespace {

namespace L = sim::layout;
using C = Challenge;

std::string agv(int n) { return fmt::format("agv{}", n); }

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (!contains(v, s)) v.push_back(s);
}

bool has_shipment_to(const OrderDraw& o, int n) { return contains(o.order.destinations, agv(n)); }

/// Products per shipment, weights of 1..8: ARIAC 2019's files want 2 to 6, the finals up to 8.
constexpr double kProductWeights[8] = {1, 2, 3, 4, 4, 3, 2, 2};

}  // namespace

void Builder::draw_challenges() {
  for (Challenge c : all_challenges())
    if (rng_.chance(p_.chance_of(c))) challenges.insert(c);
}

Angle Builder::draw_yaw() {
  // ARIAC's quals write multiples of pi/4, its finals any decimal yaw.
  const double r = rng_.u01();
  if (r < 0.15) return Angle{};
  if (r < 0.5) {
    int k = rng_.integer(-3, 4);
    if (k == 0) k = 2;
    return Angle::pi_fraction(k, 4);
  }
  return Angle::decimal(rng_.uniform(-std::numbers::pi, std::numbers::pi));
}

void Builder::draw_destinations(OrderDraw& o) {
  DraftOrder& d = o.order;
  d.destinations.assign(static_cast<std::size_t>(d.shipments), "any");
  d.write_destinations = true;
  if (o.side == "both") {
    d.destinations = {"agv1", "agv2"};
    if (rng_.chance(0.5)) std::swap(d.destinations[0], d.destinations[1]);
  } else if (o.side == "any") {
    d.write_destinations = rng_.chance(0.6);  // final_01 omits them; the quals write [any]
  } else {
    for (auto& dest : d.destinations)
      if (o.all_on_side || rng_.chance(0.7)) dest = o.side;
    if (!contains(d.destinations, o.side))
      d.destinations[static_cast<std::size_t>(rng_.integer(0, d.shipments - 1))] = o.side;
  }
}

void Builder::draw_structure() {
  OrderDraw o0;
  o0.order.id = "order_0";
  o0.order.shipments = rng_.integer(p_.shipments.lo, p_.shipments.hi);
  o0.side = rng_.chance(p_.fixed_agv) ? agv(rng_.integer(1, 2)) : "any";
  orders_.push_back(o0);
  if (challenges.has(C::Update)) {
    OrderDraw u;
    u.order.id = "order_0_update_0";
    u.order.shipments = o0.order.shipments;
    u.side = o0.side;
    update_ = static_cast<int>(orders_.size());
    orders_.push_back(u);
  }
  if (challenges.has(C::Interruption)) {
    OrderDraw o1;
    o1.order.id = "order_1";
    o1.order.shipments = rng_.integer(p_.shipments.lo, p_.shipments.hi);
    o1.side = rng_.chance(p_.fixed_agv) ? agv(rng_.integer(1, 2)) : "any";
    second_ = static_cast<int>(orders_.size());
    orders_.push_back(o1);
  }
  bool moved = false;
  if (challenges.has(C::OppositeAgvs)) {
    if (update_ >= 0 && rng_.chance(0.3)) {
      // qual_b_2: the order is updated and must then go to the opposite AGV.
      const int x = rng_.integer(1, 2);
      orders_[0].side = agv(x);
      orders_[static_cast<std::size_t>(update_)].side = agv(3 - x);
      orders_[0].all_on_side = orders_[static_cast<std::size_t>(update_)].all_on_side = true;
      moved = true;
    } else {
      // qual_a_2 and qual_b_1: one order's two shipments go to agv1 and agv2.
      const int target = second_ >= 0 && rng_.chance(0.5) ? second_ : 0;
      auto& t = orders_[static_cast<std::size_t>(target)];
      t.side = "both";
      t.order.shipments = 2;
      if (target == 0 && update_ >= 0)
        orders_[static_cast<std::size_t>(update_)].order.shipments = 2;
    }
  }
  for (auto& o : orders_) draw_destinations(o);
  if (update_ >= 0 && !moved) {
    auto& u = orders_[static_cast<std::size_t>(update_)];
    u.side = orders_[0].side;
    u.order.destinations = orders_[0].order.destinations;
    u.order.write_destinations = orders_[0].order.write_destinations;
  }
  choose_handoffs();
}

void Builder::choose_handoffs() {
  if (!challenges.has(C::Handoff)) return;
  auto candidates = [&] {
    std::vector<int> c;
    for (int n : {1, 2})
      for (const auto& o : orders_)
        if (has_shipment_to(o, n) && !std::count(c.begin(), c.end(), n)) c.push_back(n);
    return c;
  };
  if (candidates().empty()) {
    // A hand-off needs a shipment bound to an AGV: bind one order to an AGV.
    std::vector<int> free_orders;
    for (int i : {0, second_})
      if (i >= 0 && orders_[static_cast<std::size_t>(i)].side == "any") free_orders.push_back(i);
    const int i = rng_.pick(free_orders);
    auto& o = orders_[static_cast<std::size_t>(i)];
    o.side = agv(rng_.integer(1, 2));
    draw_destinations(o);
    if (i == 0 && update_ >= 0) {
      auto& u = orders_[static_cast<std::size_t>(update_)];
      u.side = o.side;
      u.order.destinations = o.order.destinations;
      u.order.write_destinations = true;
    }
  }
  std::vector<int> dirs = candidates();
  if (dirs.size() == 2 && rng_.chance(0.5))
    rng_.shuffle(dirs);
  else
    dirs = {rng_.pick(dirs)};
  for (int n : dirs) {
    std::vector<int> wanting;
    for (std::size_t i = 0; i < orders_.size(); ++i)
      if (has_shipment_to(orders_[i], n)) wanting.push_back(static_cast<int>(i));
    handoff_order_[static_cast<std::size_t>(n)] = rng_.pick(wanting);
  }
}

void Builder::assign_roles() {
  std::vector<std::string> pool = orders::part_types();
  rng_.shuffle(pool);
  std::vector<std::string> taken;
  auto take = [&](bool small_only) {
    for (const auto& t : pool) {
      if (contains(taken, t)) continue;
      // A hand-off type fills one outer bin alone: only the types 10 or more of fit in one.
      if (small_only && (t == "pulley_part" || t == "gasket_part")) continue;
      taken.push_back(t);
      return t;
    }
    return std::string();
  };
  auto require = [&](int order, const std::string& type) {
    add_unique(orders_[static_cast<std::size_t>(order)].required, type);
  };
  for (int n : {1, 2})
    if (handoff_order_[static_cast<std::size_t>(n)] >= 0) {
      handoff_to_[static_cast<std::size_t>(n)] = take(true);
      require(handoff_order_[static_cast<std::size_t>(n)],
              handoff_to_[static_cast<std::size_t>(n)]);
    }
  std::vector<int> distinct = {0};
  if (second_ >= 0) distinct.push_back(second_);
  if (challenges.has(C::BeltOnlyType)) {
    belt_only_ = take(false);
    belt_only_order_ = rng_.pick(distinct);
    require(belt_only_order_, belt_only_);
  }
  if (challenges.has(C::TooFew)) {
    // The shortage must be in an order's latest version, which the achievable score counts.
    too_few_ = take(false);
    const int latest0 = update_ >= 0 ? update_ : 0;
    if (second_ >= 0 && !challenges.has(C::Faulty)) {
      // Without faulty parts, as qual_b_3 says: "insufficient parts to complete both orders"
      // (each alone can be, so the file needs no warning).
      require(latest0, too_few_);
      require(second_, too_few_);
      too_few_both_ = true;
    } else {
      too_few_order_ = second_ >= 0 && rng_.chance(0.5) ? second_ : latest0;
      require(too_few_order_, too_few_);
    }
  }
  if (challenges.has(C::Flipped)) {
    std::vector<int> any;
    for (std::size_t i = 0; i < orders_.size(); ++i) any.push_back(static_cast<int>(i));
    flipped_order_ = rng_.pick(any);
    require(flipped_order_, "pulley_part");
  }
}

int Builder::cap_per_shipment(const std::string& type) const {
  // The tray's room (a pulley is 0.225 m across) and the outer bin a hand-off type fills alone.
  if (type == "pulley_part") return 2;
  if (type == "gasket_part") return 3;
  if (type == handoff_to_[1] || type == handoff_to_[2]) return 2;
  return 8;
}

int Builder::draw_product_count(const OrderDraw* base, std::size_t required) {
  int n = 0;
  if (base) {  // an update: about as many as its order
    n = static_cast<int>(base->order.products.size()) + (rng_.chance(0.3) ? 1 : 0) -
        (rng_.chance(0.2) ? 1 : 0);
  } else {
    std::vector<double> w;
    for (int k = p_.products.lo; k <= p_.products.hi; ++k) w.push_back(kProductWeights[k - 1]);
    n = p_.products.lo + static_cast<int>(rng_.weighted(w));
  }
  return std::clamp(n, std::max<int>(1, static_cast<int>(required)), 8);
}

std::vector<std::string> Builder::draw_type_set(const OrderDraw* base,
                                                const std::vector<std::string>& required, int n,
                                                const std::vector<std::string>& others) {
  // The required types, then others up to k; an update: its order's, one swapped half the time.
  std::vector<std::string> types = required;
  if (!base) {
    const int k = std::max<int>(rng_.integer(1, p_.max_types), static_cast<int>(required.size()));
    for (const auto& t : others)
      if (static_cast<int>(types.size()) < std::min(k, n)) add_unique(types, t);
    return types;
  }
  for (const auto& t : base->types) add_unique(types, t);
  if (!rng_.chance(0.5)) return types;
  const auto in = std::find_if(others.begin(), others.end(),
                               [&](const std::string& t) { return !contains(types, t); });
  const auto out = std::find_if(types.begin(), types.end(),
                                [&](const std::string& t) { return !contains(required, t); });
  if (in != others.end() && out != types.end()) *out = *in;
  return types;
}

std::vector<std::string> Builder::draw_type_multiset(std::vector<std::string>& types, int n,
                                                     const std::vector<std::string>& others) {
  // One product of each type, then the rest among the types that have room.
  std::vector<std::string> multiset;
  std::map<std::string, int> count;
  for (const auto& t : types) {
    if (static_cast<int>(multiset.size()) >= n) break;
    multiset.push_back(t);
    ++count[t];
  }
  while (static_cast<int>(multiset.size()) < n) {
    std::vector<std::string> room;
    for (const auto& t : types)
      if (count[t] < cap_per_shipment(t)) room.push_back(t);
    if (room.empty()) {
      // The types drawn are full (a pulley, a gasket and a hand-off type hold 7): another one.
      const auto more = std::find_if(others.begin(), others.end(),
                                     [&](const std::string& t) { return !contains(types, t); });
      if (more == others.end()) break;
      types.push_back(*more);
      continue;
    }
    const std::string& t = rng_.pick(room);
    multiset.push_back(t);
    ++count[t];
  }
  rng_.shuffle(multiset);
  return multiset;
}

std::size_t Builder::reuse_targets(OrderDraw& o, const OrderDraw* base,
                                   const std::vector<std::string>& multiset) {
  // An update keeps some of its order's targets as they were (sample_order_update), and
  // changes a third of them at least (moves them or wants other types there).
  std::vector<DraftProduct> kept;
  std::vector<bool> used(base ? base->order.products.size() : 0, false);
  std::vector<std::string> fresh;
  for (const auto& t : multiset) {
    bool copied = false;
    for (std::size_t i = 0; base && i < base->order.products.size() && !copied; ++i)
      if (!used[i] && base->order.products[i].type == t && rng_.chance(0.45)) {
        used[i] = copied = true;
        kept.push_back(base->order.products[i]);
      }
    if (!copied) fresh.push_back(t);
  }
  while (base && !kept.empty() && 3 * fresh.size() < multiset.size()) {
    fresh.push_back(kept.back().type);
    kept.pop_back();
  }
  o.order.products = kept;
  for (const auto& t : fresh) {
    DraftProduct p;
    p.type = t;
    o.order.products.push_back(p);
  }
  for (std::size_t i = 0; i < o.order.products.size(); ++i)
    o.order.products[i].name = fmt::format("part_{}", i);
  return kept.size();
}

bool Builder::draw_products(OrderDraw& o, const OrderDraw* base) {
  std::vector<std::string> required = o.required;
  if (base)
    for (const auto& t : base->required) add_unique(required, t);
  const int n = draw_product_count(base, required.size());
  std::vector<std::string> others = orders::part_types();
  rng_.shuffle(others);
  o.types = draw_type_set(base, required, n, others);
  const std::vector<std::string> multiset = draw_type_multiset(o.types, n, others);
  for (const auto& t : required)
    if (!contains(multiset, t)) return fail(__func__, __LINE__);  // more roles than products
  return lay_out(o, reuse_targets(o, base, multiset));
}

bool Builder::lay_out(OrderDraw& o, std::size_t fixed) {
  auto& products = o.order.products;
  // The largest footprints first: they are the hardest to fit.
  std::vector<std::size_t> todo;
  for (std::size_t i = fixed; i < products.size(); ++i) todo.push_back(i);
  auto size = [&](std::size_t i) {
    const Footprint f = footprint(products[i].type);
    return f.disc() ? f.radius : std::max(f.hx, f.hy);
  };
  std::stable_sort(todo.begin(), todo.end(), [&](auto a, auto b) { return size(a) > size(b); });
  // A full tray may need another try; after a few, targets go to the rim first, leaving the
  // middle free (how a person packs 8 products on a 0.5 x 0.7 m tray).
  for (int attempt = 0; attempt < 20; ++attempt)
    if (try_lay_out(products, fixed, todo, attempt >= 4)) return true;
  return fail(__func__, __LINE__);
}

bool Builder::try_lay_out(std::vector<DraftProduct>& products, std::size_t fixed,
                          const std::vector<std::size_t>& todo, bool rim_first) {
  constexpr double hx = L::kTraySizeX / 2, hy = L::kTraySizeY / 2;
  std::vector<Placed> placed;
  for (std::size_t i = 0; i < fixed; ++i)
    placed.push_back(
        {footprint(products[i].type), products[i].x, products[i].y, products[i].yaw.value});
  for (std::size_t i : todo) {
    // Every centimetre of the tray where the target fits, at the drawn yaw or else square to
    // the tray; one of them at random.
    const Footprint f = footprint(products[i].type);
    std::vector<std::pair<double, Placed>> room;  // (nearness to the rim, where)
    for (const Angle& yaw : {draw_yaw(), Angle{}, Angle::pi_fraction(1, 2)}) {
      const Eigen::Vector2d h = half_extents(f, yaw.value);
      const double lx = hx - h.x() - kTrayEdge, ly = hy - h.y() - kTrayEdge;
      const int nx = static_cast<int>(std::floor(lx * 100 + 1e-9));
      const int ny = static_cast<int>(std::floor(ly * 100 + 1e-9));
      for (int ix = -nx; ix <= nx; ++ix)
        for (int iy = -ny; iy <= ny; ++iy) {
          const Placed c{f, ix / 100.0, iy / 100.0, yaw.value};
          if (std::none_of(placed.begin(), placed.end(),
                           [&](const Placed& q) { return overlap(c, q, kTargetGap); }))
            room.emplace_back(std::max(std::abs(c.x) - lx, std::abs(c.y) - ly), c);
        }
      if (room.empty()) continue;
      std::size_t pick =
          static_cast<std::size_t>(rng_.integer(0, static_cast<int>(room.size()) - 1));
      if (rim_first) {
        std::stable_sort(room.begin(), room.end(),
                         [](const auto& a, const auto& b) { return a.first > b.first; });
        pick = static_cast<std::size_t>(
            rng_.integer(0, std::max<int>(0, static_cast<int>(room.size()) / 10 - 1)));
      }
      const Placed& c = room[pick].second;
      products[i].x = c.x;
      products[i].y = c.y;
      products[i].yaw = yaw;
      placed.push_back(c);
      break;
    }
    if (room.empty()) return false;
  }
  return true;
}

void Builder::mark_flipped() {
  if (!challenges.has(C::Flipped)) return;
  std::vector<std::pair<std::size_t, std::size_t>> pulleys;
  for (std::size_t i = 0; i < orders_.size(); ++i)
    for (std::size_t k = 0; k < orders_[i].order.products.size(); ++k)
      if (orders_[i].order.products[k].type == "pulley_part") pulleys.emplace_back(i, k);
  if (pulleys.empty()) return;  // cannot happen: a pulley is required
  const auto must = rng_.pick(pulleys);
  for (const auto& [i, k] : pulleys)
    orders_[i].order.products[k].flipped =
        (i == must.first && k == must.second) || rng_.chance(0.4);
}

void Builder::draw_announcement(OrderDraw& next, const OrderDraw& prev) {
  // sim/events.hpp's rule (ARIAC's task manager): a tray's products are matched against the
  // multiset of the next order's types over all its shipments; a tray holds one shipment of
  // `prev`, so at most `matched` wanted and |prev| - matched unwanted products can trigger it.
  std::map<std::string, int> want;
  for (const auto& p : next.order.products) want[p.type] += next.order.shipments;
  int matched = 0;
  for (const auto& p : prev.order.products)
    if (want[p.type] > 0) --want[p.type], ++matched;
  const int size = static_cast<int>(prev.order.products.size());
  const int unmatched = size - matched;
  std::vector<double> w = {1.0, matched > 0 ? 1.0 : 0.0, unmatched > 0 ? 0.7 : 0.0};
  DraftOrder& o = next.order;
  switch (rng_.weighted(w)) {
    case 0:
      o.condition = "time";
      o.value = 5.0 * rng_.integer(3, 24);  // 15 to 120 s
      break;
    // While the tray is being filled, not once it is full (an "inconvenient time").
    case 1:
      o.condition = "wanted_products";
      o.value = rng_.integer(1, std::max(1, std::min(matched, size - 1)));
      break;
    default:
      o.condition = "unwanted_products";
      o.value = rng_.integer(1, std::max(1, std::min(unmatched, size - 1)));
      break;
  }
}

}  // namespace raekit::gen::detail
