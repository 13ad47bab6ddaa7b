#pragma once
/// Inside `raekit generate`: one draw of a trial (generate.hpp runs it and checks the result).
/// A draw decides, in this order: the challenges; the orders' structure (shipments, AGVs); the
/// roles of part types (hand-off, belt-only, too-few, flipped); the products and their targets
/// on the tray; the announcements; the supply (bin grids, belt, loose parts, distractors); the
/// hazards (faulty parts, drop regions, blackout). A draw that cannot be completed returns
/// false and is redrawn from the next stream.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "raekit/gen/challenges.hpp"
#include "raekit/gen/draft.hpp"
#include "raekit/gen/profiles.hpp"
#include "raekit/gen/rng.hpp"
#include "raekit/sim/footprint.hpp"

namespace raekit::gen::detail {

// Footprints are the cell's (sim/footprint.hpp): the agent lays out hand-off spots with them too.
using sim::Footprint;
using sim::footprint;
using sim::half_extents;
using sim::inside;
using sim::overlap;
using sim::Placed;

/// The tray is 0.5 x 0.7 m (sim/layout.hpp); targets keep kTrayEdge to its rim and kTargetGap
/// between each other.
inline constexpr double kTrayEdge = 0.01, kTargetGap = 0.02;
/// Bin grids keep kBinWall from the bin walls (and from the other half of a split bin) and
/// kGridGap between neighbours; loose parts kLooseGap from everything.
inline constexpr double kBinWall = 0.015, kGridGap = 0.015, kLooseGap = 0.02;
/// ARIAC names at most 30 parts of a type in bins and models_to_spawn (orders/ariac_names.hpp).
inline constexpr int kMaxPerType = 30;

/// A part the draw wants marked faulty: position `index` of grid `grid`, or spawn `spawn`.
struct FaultyIntent {
  int grid = -1;
  int index = -1;
  int spawn = -1;
};

/// One order as drawn, with what the draw needs to know of it.
struct OrderDraw {
  DraftOrder order;
  std::string side = "any";           ///< any, agv1, agv2, both (opposite AGVs)
  bool all_on_side = false;           ///< every shipment to `side` (none `any`)
  std::vector<std::string> required;  ///< types it must want (roles)
  std::vector<std::string> types;     ///< the types it wants
};

/// A rectangle of a bin (bin frame) that one grid may fill: the whole bin (part 0) or, for bins
/// 2 to 5, one of its halves (parts 1 and 2). A whole bin and its halves exclude each other.
struct Region {
  int bin = 1;
  int part = 0;
  double x0 = 0, x1 = 0.6, y0 = 0, y1 = 0.6;
  bool used = false;
};

class Builder {
 public:
  Builder(const Profile& p, Rng& rng) : p_(p), rng_(rng) {}
  /// One draw. false: this stream cannot complete it.
  bool draw();

  Draft draft;
  ChallengeSet challenges;
  std::vector<FaultyIntent> faulty;       ///< parts to mark (named once the text exists)
  std::vector<std::string> faulty_types;  ///< the type of each faulty intent
  /// Descriptions of what the draw did, for the file's header comment.
  std::vector<std::string> notes;
  /// Whether the draw's too-few shortage leaves an order wanting more parts than the cell has
  /// (the parser warns, as for ARIAC's sample_not_enough_products).
  bool short_in_cell = false;
  /// Where the draw gave up ("draw_belt:120"), for RAEKIT_GEN_DEBUG.
  std::string why;

 private:
  // ---- orders (builder_orders.cpp) ----
  void draw_challenges();
  void draw_structure();
  void draw_destinations(OrderDraw& o);
  void choose_handoffs();
  void assign_roles();
  bool draw_products(OrderDraw& o, const OrderDraw* base);
  [[nodiscard]] int cap_per_shipment(const std::string& type) const;
  int draw_product_count(const OrderDraw* base, std::size_t required);
  std::vector<std::string> draw_type_set(const OrderDraw* base,
                                         const std::vector<std::string>& required, int n,
                                         const std::vector<std::string>& others);
  std::vector<std::string> draw_type_multiset(std::vector<std::string>& types, int n,
                                              const std::vector<std::string>& others);
  std::size_t reuse_targets(OrderDraw& o, const OrderDraw* base,
                            const std::vector<std::string>& multiset);
  bool lay_out(OrderDraw& o, std::size_t fixed);
  bool try_lay_out(std::vector<DraftProduct>& products, std::size_t fixed,
                   const std::vector<std::size_t>& todo, bool rim_first);
  void mark_flipped();
  void draw_announcement(OrderDraw& next, const OrderDraw& prev);
  Angle draw_yaw();
  // ---- supply (builder_supply.cpp) ----
  bool draw_supply();
  bool plan_counts();
  [[nodiscard]] int too_few_faulty() const;
  bool draw_belt();
  bool place_handoff_types();
  bool place_shared_types();
  bool place_type(const std::string& type, int count, std::vector<Region*> regions, bool exact);
  bool fill_region(const std::string& type, Region& r, int count, bool exact, int& placed);
  std::optional<DraftGrid> try_grid(const std::string& type, const Region& r, int count, bool exact,
                                    const Angle& yaw, std::string& tried);
  bool add_loose(const std::string& type, const std::vector<int>& bins);
  void draw_stragglers();
  void draw_distractors();
  // ---- hazards (builder_hazards.cpp) ----
  void draw_faulty();
  void draw_drops();
  void draw_misc();
  // ---- helpers ----
  /// Give up the draw, noting where (every `return false` of a step that gives up).
  bool fail(const char* where, int line) {
    why = std::string(where) + ":" + std::to_string(line);
    return false;
  }
  [[nodiscard]] std::vector<Placed> parts_in_bin(int bin) const;
  [[nodiscard]] bool reach_ok(int bin, const std::string& type, double x, double y) const;
  [[nodiscard]] int demand(const std::string& type) const;        ///< max(order, update) + order_1
  [[nodiscard]] int final_demand(const std::string& type) const;  ///< latest versions only
  [[nodiscard]] int in_cell(const std::string& type) const;       ///< bins + spawns
  [[nodiscard]] std::vector<std::string> wanted_types() const;
  /// A hand-off, belt-only or too-few type: its parts are only where its role puts them.
  [[nodiscard]] bool special(const std::string& type) const;
  [[nodiscard]] int handoff_bin(const std::string& type) const;  ///< 1, 6 or 0
  Region& region(int bin, int part);
  [[nodiscard]] bool is_free(int bin, int part);
  void take(Region& r);
  [[nodiscard]] int capacity_in(const std::string& type, const Region& r) const;

  const Profile& p_;
  Rng& rng_;
  std::vector<OrderDraw> orders_;  ///< order_0, [order_0_update_0], [order_1]
  int update_ = -1, second_ = -1;  ///< indices in orders_, -1 none
  /// handoff_to_[agv]: the type wanted on agvN that only the other arm's outer bin holds.
  std::array<std::string, 3> handoff_to_;
  std::array<int, 3> handoff_order_{-1, -1, -1};  ///< which order wants it on that AGV
  std::string belt_only_, too_few_;
  int too_few_order_ = -1, belt_only_order_ = -1, flipped_order_ = -1;
  int short_by_ = 0;
  bool too_few_both_ = false;            ///< the too-few type is short over both orders only
  std::map<std::string, int> total_;     ///< parts of each type to put in the cell
  std::map<std::string, int> faulty_n_;  ///< how many of them are faulty
  std::map<std::string, int> belt_n_;    ///< belt arrivals per type (all cycles)
  std::vector<Region> regions_;
};

}  // namespace raekit::gen::detail
