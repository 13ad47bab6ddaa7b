// The supply of a draw: how many parts of each type, the belt, the bin grids (each bin one grid,
// or two half-bin grids), loose parts (models_to_spawn) and distractors (builder.hpp).
//
// Reach (domain/reach.hpp, scanned over the bins): bin1 only arm2 reaches, bin6 only arm1, bins 2
// to 5 both arms (but for a corner of bins 2 and 5, which every grid is checked against). So a
// type wanted on agv1 that only bin1 holds must be handed from arm2 to arm1, and the reverse for
// bin6; every other wanted type is supplied from bins 2 to 5 or the belt, which both arms reach,
// so that no other hand-off is ever needed.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "raekit/domain/reach.hpp"
#include "raekit/gen/builder.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::gen::detail {

namespace {

namespace L = sim::layout;
using C = Challenge;

constexpr int kSharedBins[] = {2, 3, 4, 5};
/// Grid coordinates are multiples of 5 mm (ARIAC's files use centimetres).
constexpr double kUnit = 0.005, kPerMetre = 200.0;  // k / kPerMetre: the nearest double

/// The yaws a grid may have: ARIAC's bins hold parts at 0, pi/2 or +-pi/4.
std::vector<Angle> grid_yaws(const std::string& type) {
  std::vector<Angle> v = {Angle{}, Angle::pi_fraction(1, 4), Angle::pi_fraction(-1, 4)};
  if (!footprint(type).disc()) v.push_back(Angle::pi_fraction(1, 2));
  return v;
}

/// How many parts of half size h fit along one axis of a region `span` metres long, at most 10
/// (the parser's bound on a grid side). Counted in kUnit steps as grid_axis lays them out.
int fit(double span, double h) {
  const int first = static_cast<int>(std::ceil((kBinWall + h) / kUnit - 1e-9));
  const int last = static_cast<int>(std::floor((span - kBinWall - h) / kUnit + 1e-9));
  const int step = static_cast<int>(std::ceil((2 * h + kGridGap) / kUnit - 1e-9));
  if (last < first) return 0;
  return std::min(10, 1 + (last - first) / step);
}

/// The most parts of `type` one grid puts in a w x h region, over the allowed yaws.
int capacity(const std::string& type, double w, double h) {
  int best = 0;
  for (double yaw : {0.0, std::numbers::pi / 2, std::numbers::pi / 4}) {
    const Eigen::Vector2d e = half_extents(footprint(type), yaw);
    best = std::max(best, fit(w, e.x()) * fit(h, e.y()));
  }
  return best;
}

/// A grid side: the number of parts n, the step and start in units of kUnit, within [lo, hi]
/// (the span of the part centres). false when n parts do not fit.
bool grid_axis(Rng& rng, int n, double half, double lo, double hi, int& start, int& step) {
  const int first = static_cast<int>(std::ceil(lo / kUnit - 1e-9));
  const int last = static_cast<int>(std::floor(hi / kUnit + 1e-9));
  if (first > last) return false;
  step = 0;
  if (n > 1) {
    const int min_step = static_cast<int>(std::ceil((2 * half + kGridGap) / kUnit - 1e-9));
    const int max_step = std::min((last - first) / (n - 1), min_step + 16);
    if (min_step > max_step) return false;
    step = rng.integer(min_step, max_step);
  }
  const int top = last - (n - 1) * step;
  if (top < first) return false;
  start = rng.integer(first, top);
  return true;
}

/// The grid shapes (nx, ny) for `count` parts where mx x my fit and `room` more of the type may
/// be: near the fewest >= count (up to 2 spare), squarest first, as ARIAC's 2x2 and 3x3 grids;
/// the most <= count when `exact` (a too-few type: the rest go loose); all that fit when fewer
/// do. `room`: ARIAC names at most 30 parts of a type.
std::vector<std::pair<int, int>> grid_shapes(int mx, int my, int count, int room, bool exact) {
  const int need = std::min(count, mx * my);
  auto allowed = [&](int n) { return n <= room && (exact ? n <= count : n >= need); };
  int target = exact ? 0 : 1 << 20;
  for (int a = 1; a <= mx; ++a)
    for (int b = 1; b <= my; ++b)
      if (allowed(a * b)) target = exact ? std::max(target, a * b) : std::min(target, a * b);
  std::vector<std::pair<int, int>> shapes;
  int squarest = 1 << 20;
  for (int a = 1; a <= mx; ++a)
    for (int b = 1; b <= my; ++b) {
      const int n = a * b;
      if (!allowed(n) || (exact ? n != target : n > target + 2)) continue;
      if (std::abs(a - b) > squarest) continue;
      if (std::abs(a - b) < squarest) shapes.clear(), squarest = std::abs(a - b);
      shapes.emplace_back(a, b);
    }
  return shapes;
}

int per_shipment(const DraftOrder& o, const std::string& type) {
  return static_cast<int>(std::count_if(o.products.begin(), o.products.end(),
                                        [&](const DraftProduct& p) { return p.type == type; }));
}

}  // namespace

// ---- counts ----

int Builder::demand(const std::string& type) const {
  auto d = [&](int i) {
    if (i < 0) return 0;
    const auto& o = orders_[static_cast<std::size_t>(i)].order;
    return per_shipment(o, type) * o.shipments;
  };
  return std::max(d(0), d(update_)) + d(second_);
}

int Builder::final_demand(const std::string& type) const {
  auto d = [&](int i) {
    if (i < 0) return 0;
    const auto& o = orders_[static_cast<std::size_t>(i)].order;
    return per_shipment(o, type) * o.shipments;
  };
  return d(update_ >= 0 ? update_ : 0) + d(second_);
}

int Builder::in_cell(const std::string& type) const {
  int n = 0;
  for (const auto& g : draft.grids)
    if (g.type == type) n += g.nx * g.ny;
  for (const auto& s : draft.spawns) n += s.type == type;
  return n;
}

std::vector<std::string> Builder::wanted_types() const {
  std::vector<std::string> v;
  for (const auto& t : orders::part_types())
    for (const auto& o : orders_)
      if (per_shipment(o.order, t) > 0) {
        v.push_back(t);
        break;
      }
  return v;
}

bool Builder::special(const std::string& type) const {
  return type == handoff_to_[1] || type == handoff_to_[2] || type == belt_only_ || type == too_few_;
}

int Builder::handoff_bin(const std::string& type) const {
  if (!type.empty() && type == handoff_to_[1]) return 1;  // wanted on agv1, arm2's outer bin
  if (!type.empty() && type == handoff_to_[2]) return 6;
  return 0;
}

int Builder::too_few_faulty() const {
  // Enough faulty parts that the cell holds what every order version wants (no parse warning,
  // as in ARIAC's qual_b_3), while the good ones stay short_by_ below the latest versions' need.
  int most = 0;
  for (const auto& o : orders_)
    most = std::max(most, per_shipment(o.order, too_few_) * o.order.shipments);
  return std::max(short_by_, most - (final_demand(too_few_) - short_by_));
}

bool Builder::plan_counts() {
  const auto wanted = wanted_types();
  if (challenges.has(C::TooFew)) {
    // Short by 1 or 2, leaving some when more than one is wanted.
    auto d = [&](int i) {
      const auto& o = orders_[static_cast<std::size_t>(i)].order;
      return per_shipment(o, too_few_) * o.shipments;
    };
    const int need = final_demand(too_few_);
    const int most =
        too_few_both_ ? std::min(d(update_ >= 0 ? update_ : 0), d(second_)) : std::max(1, need - 1);
    short_by_ = rng_.integer(1, std::min(2, most));
  }
  if (challenges.has(C::Faulty)) {
    std::vector<std::string> cand;
    for (const auto& t : wanted)
      if (t != belt_only_) cand.push_back(t);
    rng_.shuffle(cand);
    // With too few products the shortage is made of faulty parts, as in ARIAC's
    // sample_not_enough_products and qual_b_3: the cell has the parts, not enough good ones.
    if (!too_few_.empty()) {
      std::erase(cand, too_few_);
      cand.insert(cand.begin(), too_few_);
    }
    if (cand.empty()) return fail(__func__, __LINE__);  // only a belt-only type is wanted
    const int types = rng_.integer(1, std::min<int>(2, static_cast<int>(cand.size())));
    for (int i = 0; i < types; ++i) {
      const std::string& t = cand[static_cast<std::size_t>(i)];
      faulty_n_[t] = t == too_few_ ? too_few_faulty() + rng_.integer(0, 1) : rng_.integer(1, 2);
    }
  }
  for (const auto& t : wanted) {
    const int spare = rng_.integer(0, 2);
    if (t == belt_only_) {
      belt_n_[t] = demand(t) + spare;
      total_[t] = 0;
    } else if (t == too_few_) {
      total_[t] = final_demand(t) - short_by_ + faulty_n_[t];
    } else {
      total_[t] = demand(t) + spare + faulty_n_[t];
    }
  }
  if (!too_few_.empty())
    for (const auto& o : orders_)
      if (per_shipment(o.order, too_few_) * o.order.shipments > total_[too_few_])
        short_in_cell = true;
  return true;
}

// ---- belt ----

bool Builder::draw_belt() {
  if (!belt_only_.empty() || rng_.chance(p_.belt)) {
  } else {
    return true;
  }
  std::vector<std::string> extra;
  for (const auto& t : orders::part_types())
    if (!special(t)) extra.push_back(t);
  rng_.shuffle(extra);
  int n_extra = (rng_.chance(0.6) ? 1 : 0) + (rng_.chance(0.2) ? 1 : 0);
  if (belt_only_.empty()) n_extra = std::max(n_extra, 1);
  n_extra = std::min<int>(n_extra, static_cast<int>(extra.size()));
  // A belt-only type arrives a_b times per cycle, enough over at least 8 cycles.
  const int need = belt_only_.empty() ? 0 : belt_n_[belt_only_];
  const int a_b = belt_only_.empty() ? 0 : std::max(1, (need + 7) / 8);
  if (a_b > 4) return fail(__func__, __LINE__);
  std::vector<std::string> kinds(static_cast<std::size_t>(a_b), belt_only_);
  kinds.insert(kinds.end(), extra.begin(), extra.begin() + n_extra);
  if (kinds.empty()) return true;
  rng_.shuffle(kinds);
  // Distinct times 3 s apart at least (0.6 m of belt): parts arrive at the same spot.
  std::vector<int> slots;
  for (int s = 3; s <= 39; s += 3) slots.push_back(s);
  rng_.shuffle(slots);
  slots.resize(kinds.size());
  std::sort(slots.begin(), slots.end());
  const int period = slots.back();
  // Every cycle's parts arrive before 340 s, so that the last can still be used.
  const int c_max = std::min(10, 340 / period);
  const int c_min = belt_only_.empty() ? 3 : std::max(3, (need + a_b - 1) / a_b);
  if (c_min > c_max) return fail(__func__, __LINE__);
  draft.belt_cycles = rng_.integer(c_min, c_max);
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    draft.belt.push_back({kinds[i], static_cast<double>(slots[i]), draw_yaw()});
    belt_n_[kinds[i]] = 0;
  }
  for (const auto& a : draft.belt) belt_n_[a.type] += draft.belt_cycles;
  if (!belt_only_.empty())
    notes.push_back(fmt::format("belt-only type: {} ({} per cycle, {} cycles; none in the bins)",
                                belt_only_, a_b, draft.belt_cycles));
  return true;
}

// ---- bins ----

std::vector<Placed> Builder::parts_in_bin(int bin) const {
  std::vector<Placed> v;
  for (const auto& g : draft.grids)
    if (g.bin == bin)
      for (const auto& p : g.positions())
        v.push_back({footprint(g.type), p.x(), p.y(), g.yaw.value});
  for (const auto& s : draft.spawns)
    if (s.bin == bin) v.push_back({footprint(s.type), s.x, s.y, s.yaw.value});
  return v;
}

bool Builder::reach_ok(int bin, const std::string& type, double x, double y) const {
  Eigen::Vector3d at = L::bin_corner(bin) + Eigen::Vector3d(x, y, L::part_height(type));
  const bool a1 = domain::can_reach(1, at), a2 = domain::can_reach(2, at);
  if (bin == 1) return a2 && !a1;
  if (bin == 6) return a1 && !a2;
  return a1 && a2;
}

bool Builder::fill_region(const std::string& type, Region& r, int count, bool exact, int& placed) {
  placed = 0;
  if (count <= 0) return true;
  // A bin's models are a mapping by type: one grid per type and bin.
  if (std::any_of(draft.grids.begin(), draft.grids.end(),
                  [&](const DraftGrid& g) { return g.bin == r.bin && g.type == type; }))
    return fail(__func__, __LINE__);
  // The yaws at which the region holds the count (or as many as any yaw holds).
  std::vector<Angle> yaws;
  int most = 0;
  for (const Angle& a : grid_yaws(type)) {
    const Eigen::Vector2d h = half_extents(footprint(type), a.value);
    const int n = std::min(count, fit(r.x1 - r.x0, h.x()) * fit(r.y1 - r.y0, h.y()));
    if (n > most) yaws.clear(), most = n;
    if (n == most && n > 0) yaws.push_back(a);
  }
  if (yaws.empty()) return fail(__func__, __LINE__);
  std::string tried;  // why each layout failed, for RAEKIT_GEN_DEBUG
  for (int attempt = 0; attempt < 12; ++attempt) {
    const std::optional<DraftGrid> g = try_grid(type, r, count, exact, rng_.pick(yaws), tried);
    if (!g) continue;
    placed = g->nx * g->ny;
    draft.grids.push_back(*g);
    r.used = true;
    return true;
  }
  fail(__func__, __LINE__);
  why += fmt::format(" bin{} part{} {} x{}: {}", r.bin, r.part, type, count, tried);
  return false;
}

std::optional<DraftGrid> Builder::try_grid(const std::string& type, const Region& r, int count,
                                           bool exact, const Angle& yaw, std::string& tried) {
  DraftGrid g;
  g.bin = r.bin;
  g.type = type;
  g.yaw = yaw;
  const Eigen::Vector2d h = half_extents(footprint(type), yaw.value);
  const auto shapes = grid_shapes(fit(r.x1 - r.x0, h.x()), fit(r.y1 - r.y0, h.y()), count,
                                  kMaxPerType - in_cell(type), exact);
  if (shapes.empty()) return tried += "shape ", std::nullopt;
  std::tie(g.nx, g.ny) = rng_.pick(shapes);
  int sx = 0, kx = 0, sy = 0, ky = 0;
  if (!grid_axis(rng_, g.nx, h.x(), r.x0 + kBinWall + h.x(), r.x1 - kBinWall - h.x(), sx, kx) ||
      !grid_axis(rng_, g.ny, h.y(), r.y0 + kBinWall + h.y(), r.y1 - kBinWall - h.y(), sy, ky))
    return tried += "room ", std::nullopt;
  g.start = {sx / kPerMetre, sy / kPerMetre};
  g.end = {(sx + (g.nx - 1) * kx) / kPerMetre, (sy + (g.ny - 1) * ky) / kPerMetre};
  const auto others = parts_in_bin(r.bin);
  for (const auto& p : g.positions()) {
    if (!reach_ok(r.bin, type, p.x(), p.y())) return tried += "reach ", std::nullopt;
    const Placed c{footprint(type), p.x(), p.y(), yaw.value};
    if (std::any_of(others.begin(), others.end(),
                    [&](const Placed& q) { return overlap(c, q, kGridGap); }))
      return tried += "overlap ", std::nullopt;
  }
  return g;
}

bool Builder::add_loose(const std::string& type, const std::vector<int>& bins) {
  for (int attempt = 0; attempt < 200; ++attempt) {
    DraftSpawn s;
    s.type = type;
    s.bin = rng_.pick(bins);
    s.yaw = draw_yaw();
    const Placed c0{footprint(type), 0, 0, s.yaw.value};
    const Eigen::Vector2d h = half_extents(c0.f, c0.yaw);
    const double lo = kBinWall + h.x(), hi = L::kBinSize - kBinWall - h.x();
    const double ylo = kBinWall + h.y(), yhi = L::kBinSize - kBinWall - h.y();
    if (hi < lo || yhi < ylo) continue;
    s.x = std::round(rng_.uniform(lo, hi) * kPerMetre) / kPerMetre;
    s.y = std::round(rng_.uniform(ylo, yhi) * kPerMetre) / kPerMetre;
    const Placed c{c0.f, s.x, s.y, c0.yaw};
    if (!inside(c, 0, L::kBinSize, 0, L::kBinSize, kBinWall - 1e-6)) continue;
    const auto others = parts_in_bin(s.bin);
    if (std::any_of(others.begin(), others.end(),
                    [&](const Placed& q) { return overlap(c, q, kLooseGap); }))
      continue;
    if (!reach_ok(s.bin, type, s.x, s.y)) continue;
    s.name = fmt::format("extra_part_{}", draft.spawns.size());
    draft.spawns.push_back(s);
    return true;
  }
  return fail(__func__, __LINE__);
}

bool Builder::place_type(const std::string& type, int count, std::vector<Region*> regions,
                         bool exact) {
  int left = count;
  for (Region* r : regions) {
    if (left <= 0) break;
    int placed = 0;
    if (!fill_region(type, *r, left, exact, placed)) return false;
    left -= placed;
  }
  if (left <= 0) return true;
  // What the grids leave (a too-few type's exact count): loose parts beside them.
  std::vector<int> bins;
  for (Region* r : regions) bins.push_back(r->bin);
  for (; left > 0; --left)
    if (!add_loose(type, bins)) return fail(__func__, __LINE__);
  return true;
}

Region& Builder::region(int bin, int part) {
  for (auto& r : regions_)
    if (r.bin == bin && r.part == part) return r;
  throw std::logic_error("generate: no such bin region");
}

bool Builder::is_free(int bin, int part) {
  if (region(bin, part).used) return false;
  if (bin == 1 || bin == 6) return true;
  if (part == 0) return !region(bin, 1).used && !region(bin, 2).used;
  return !region(bin, 0).used;
}

void Builder::take(Region& r) { r.used = true; }

int Builder::capacity_in(const std::string& type, const Region& r) const {
  return capacity(type, r.x1 - r.x0, r.y1 - r.y0);
}

bool Builder::place_handoff_types() {
  for (int n : {1, 2}) {
    const std::string& t = handoff_to_[static_cast<std::size_t>(n)];
    if (t.empty()) continue;
    const int bin = handoff_bin(t);
    Region& outer = region(bin, 0);
    take(outer);
    if (!place_type(t, total_[t], {&outer}, false)) return false;
    notes.push_back(
        fmt::format("hand-off: {} is only in bin{}, which only arm{} reaches; agv{} "
                    "wants it",
                    t, bin, 3 - n, n));
  }
  return true;
}

bool Builder::place_shared_types() {
  std::vector<std::string> types;
  for (const auto& t : wanted_types())
    if (t != belt_only_ && !handoff_bin(t) && total_[t] > 0) types.push_back(t);
  rng_.shuffle(types);
  // The hardest first: most parts per bin.
  std::stable_sort(types.begin(), types.end(), [&](const auto& a, const auto& b) {
    return total_[a] * capacity(b, 0.6, 0.6) > total_[b] * capacity(a, 0.6, 0.6);
  });
  for (std::size_t i = 0; i < types.size(); ++i) {
    const std::string& t = types[i];
    const int count = total_[t];
    std::vector<Region*> whole, halves_alone, halves;  // free whole bins; halves beside a used one
    for (int b : kSharedBins) {
      if (is_free(b, 0)) whole.push_back(&region(b, 0));
      for (int k : {1, 2})
        if (is_free(b, k) && capacity_in(t, region(b, k)) >= count)
          (is_free(b, 0) ? halves : halves_alone).push_back(&region(b, k));
    }
    rng_.shuffle(whole);
    // One grid per bin, as ARIAC's files have, while bins are left for the other types; else a
    // half bin (the half beside another grid first).
    const int types_left = static_cast<int>(types.size() - i);
    std::vector<Region*> regions;
    if (!halves_alone.empty()) {
      regions.push_back(rng_.pick(halves_alone));
    } else if (!halves.empty() && static_cast<int>(whole.size()) < types_left + 1) {
      regions.push_back(rng_.pick(halves));
    } else {
      int cap = 0;  // whole bins, then free halves, until they hold the count
      for (Region* r : whole)
        if (cap < count) regions.push_back(r), cap += capacity_in(t, *r);
      for (int b : kSharedBins)
        for (int k : {1, 2})
          if (cap < count && is_free(b, k) && !is_free(b, 0))
            regions.push_back(&region(b, k)), cap += capacity_in(t, region(b, k));
      if (cap < count) return fail(__func__, __LINE__);
    }
    for (Region* r : regions) take(*r);
    if (!place_type(t, count, regions, t == too_few_)) return false;
  }
  return true;
}

void Builder::draw_stragglers() {
  if (!rng_.chance(p_.stragglers)) return;
  const int n = rng_.integer(1, 3);
  std::vector<std::string> types;
  for (const auto& t : orders::part_types())
    if (t != belt_only_ && t != too_few_) types.push_back(t);
  for (int i = 0; i < n; ++i) {
    const std::string& t = rng_.pick(types);
    if (in_cell(t) >= kMaxPerType) continue;
    // A hand-off type stays in its outer bin; the others go where both arms reach.
    const int hb = handoff_bin(t);
    const std::vector<int> bins = hb ? std::vector<int>{hb} : std::vector<int>{2, 3, 4, 5};
    (void)add_loose(t, bins);
  }
}

void Builder::draw_distractors() {
  std::vector<std::string> types;
  for (const auto& t : orders::part_types())
    if (!special(t)) types.push_back(t);
  if (types.empty()) return;
  for (int b = 1; b <= 6; ++b) {
    std::vector<int> parts;
    if (is_free(b, 0) && (b == 1 || b == 6 || rng_.chance(0.7)))
      parts = {0};
    else
      for (int k : {1, 2})
        if (b != 1 && b != 6 && is_free(b, k)) parts.push_back(k);
    for (int k : parts) {
      if (!rng_.chance(p_.distractors)) continue;
      Region& r = region(b, k);
      const std::string& t = rng_.pick(types);
      const int cap = std::min(capacity_in(t, r), kMaxPerType - in_cell(t));
      if (cap < 2) continue;
      take(r);
      int placed = 0;
      (void)fill_region(t, r, rng_.integer(2, cap), false, placed);
    }
  }
}

bool Builder::draw_supply() {
  // Bins 2 and 5 leave out the corner the far arm does not reach (a triangle x + y < 0.34 m
  // from bin2's outer corner; domain::can_reach), so that both arms reach every part there.
  regions_.clear();
  for (int b = 1; b <= 6; ++b) {
    const double lo = b == 2 ? 0.2 : 0.0, hi = b == 5 ? 0.4 : L::kBinSize;
    regions_.push_back({b, 0, 0.0, L::kBinSize, lo, hi, false});
    if (b == 1 || b == 6) continue;
    regions_.push_back({b, 1, b == 2 ? 0.26 : 0.0, L::kBinSize, 0.0, 0.3, false});
    regions_.push_back({b, 2, b == 5 ? 0.26 : 0.0, L::kBinSize, 0.3, L::kBinSize, false});
  }
  if (!plan_counts()) return false;
  for (const auto& [t, n] : total_)
    if (n > kMaxPerType) return fail(__func__, __LINE__);
  if (!draw_belt()) return false;
  if (!place_handoff_types()) return false;
  if (!place_shared_types()) return false;
  draw_stragglers();
  draw_distractors();
  for (const auto& [t, n] : total_)
    if (in_cell(t) > kMaxPerType) return fail(__func__, __LINE__);
  // The too-few type has exactly its count; the others at least theirs.
  for (const auto& [t, n] : total_)
    if (t == too_few_ ? in_cell(t) != n : in_cell(t) < n) return fail(__func__, __LINE__);
  for (int b = 1; b <= 6; ++b)
    if (std::any_of(draft.grids.begin(), draft.grids.end(),
                    [&](const auto& g) { return g.bin == b; }))
      draft.bin_order.push_back(b);
  if (rng_.chance(0.3)) rng_.shuffle(draft.bin_order);  // ARIAC's final_01 lists 1, 2, 3, 6, 5, 4
  return true;
}

}  // namespace raekit::gen::detail
