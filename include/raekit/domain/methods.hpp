#pragma once
/// The kitting operational models: RAE methods over the Belief, triggering the commands of
/// exec/commands.hpp. Task tree (docs/domain.md):
///
///   fulfil_order(order)            m_fulfil
///   build_kit(order, shipment)     m_on_agv(agv)                       agv1/agv2/any rule
///   fill_slot(order, s, k)         m_fill | m_fill_again | m_fill_wait | m_out_of_reach |
///                                  m_give_up            (a flipped target: placed upright)
///   transfer(order, s, k)          m_direct(arm) | m_relay(from, to, x, y)   (direct: also when
///                                  the arm can wait for an expected belt part)
///   get_part(arm, type)            m_await_belt | m_from_bin(part) | m_from_belt(part) |
///                                  m_from_tray(part)
///   pick_from(arm, part)           m_pick_bin (the relay's hand-off) | m_pick_belt
///   place_part(arm, order, s, k)   m_place | m_place_again | m_recover  (after a drop)
///   recover_part(arm, type)        m_repick_dropped(part) | m_fetch_another
///   check_part(order, s, k)        m_qc_sense | m_qc_deferred           (blackout)
///   discard(agv, part)             m_throw_away(arm) | m_leave_on_tray  (faulty, unwanted)
///   let_go(arm)                    m_let_go           (event: a discard transit over the area)
///   clear_hands()                  m_release_here | m_clear | m_back_out   (straight up first)
///   deliver_kit(order, s)          m_deliver
///
/// Methods read only the Belief. Arms and AGVs are 1 or 2. One source file per family in
/// src/domain/methods/ (families.hpp); their preconditions are named in preconditions.hpp.
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "raekit/acting/method.hpp"
#include "raekit/domain/belief.hpp"

namespace raekit::domain {

/// Tunables of the methods.
struct MethodOptions {
  double pregrasp = 0.10;        ///< m above a part's top before the approach
  double approach_extra = 0.015;  ///< m the approach may go below the believed top face
  double lift = 0.2;             ///< m of retreat after a grasp or a release (bin walls)
  double tray_lift = 0.1;        ///< m of retreat at a tray (the edge of the arms' reach)
  double place_above = 0.12;     ///< m above the target before descending
  double place_gap = 0.006;      ///< m between the held part's bottom and the tray at release
  /// Transfers per slot before giving up: a cap against endless loops. A part the QC sensor
  /// rejects counts, so the cap allows a long unlucky run of faulty parts (with 4 it gave up on
  /// uncertain_faulty with good parts left); failed transfers give up after 2 (m_give_up).
  int max_attempts = 12;
  double wait_for_part = 60.0;   ///< s m_fill_wait waits for a part to appear (belt arrivals)
  double time_reserve = 45.0;    ///< s before the time limit: stop filling and deliver
  /// m in y kept between the spots where the two arms work at once (claim_spot): closer, the
  /// links and the held parts of arms picking side by side in the middle bins touch.
  double arm_spacing = 0.8;
  /// s an arm waits at most for the other arm to leave a work spot near the one it needs
  /// (claim_spot); then the method fails (Retry) instead of waiting for the time limit. A
  /// backstop: the waits the protocol allows last a transfer (about 30 s) or a belt part's wait.
  double spot_wait_max = 120.0;
  /// An order's kits on both AGVs are built at once, each by the arm on its side (concurrent
  /// build_kit stacks); false: one kit after the other.
  bool kits_at_once = true;
  double belt_lead = 6.0;        ///< s ahead of a belt part where the arm waits for it
  double belt_descend = 0.45;    ///< s from starting the approach to touching a belt part
  double belt_hover = 0.015;     ///< m above a belt part's top where the cup waits for it
  /// s: m_await_belt applies when the belt prior (Belief::belt_prior) expects a part of the type
  /// this soon and none on the belt is in the arm's reach.
  double await_belt_within = 30.0;
  double await_belt_max = 45.0;  ///< s m_await_belt waits at most for a belt part in reach
  /// s: a kit fills next a slot whose type only the belt brings (no part left for it anywhere
  /// else) when the belt prior expects one this soon, before slots whose parts wait in the bins.
  double belt_first_within = 15.0;
  /// The conveyor as a source (m_stock): an arm free for stock_idle s stores a passing belt part
  /// in a bin when the bins hold fewer than stock_spare good parts of a type no live kit wants
  /// (a belt part passes once; a later order may want it). 0: never.
  int stock_spare = 2;
  double stock_idle = 1.0;
  /// An upside-down target (roll or pitch pi) is filled by a two-arm flip (m_flip) this many
  /// times at most before a part is placed upright (presence and bonus kept). 0: never flip.
  int flip_tries = 1;
  /// A slot with no part left anywhere (and none the belt prior expects) takes a good part from
  /// another undelivered kit's tray when the points it gains outweigh those the other kit loses
  /// (m_reclaim, reclaim_worth). false: never.
  bool reclaim = true;
  /// The weight of every order announced after the first (ARIAC 2019/2020: 3, the first 1): what
  /// reclaim_worth weighs a slot's points by, as the scorer does.
  int later_order_weight = 3;
  /// s a slot takes to fill, for the time-aware choices (yields_agv_when_paused): a bin
  /// transfer's median (18-20 s, scripts/bench_transfer) with its check and a share of relays
  /// (ARIAC 2019 qual_b_3 seed 2: 5 slots in 127 s on one AGV).
  double slot_time = 25.0;
  /// Throws std::invalid_argument for non-positive values (stock_spare and stock_idle: negative).
  void validate() const;
};

/// The name of the discard method that throws a tray part away (discard.cpp). The run loop
/// posts let_go by the armed throw of any move_above (run.cpp), not by this name.
inline constexpr std::string_view kThrowAwayMethod = "m_throw_away";

/// The operational models, registered in a fresh library.
[[nodiscard]] acting::MethodLibrary make_library(const MethodOptions& options = {});
/// Registers the operational models in `lib`.
void register_methods(acting::MethodLibrary& lib, const MethodOptions& options = {});

// ---- helpers used by the methods (public for tests) ----

/// World target (origin of the part) and yaw of slot `k` of `kit` on its AGV.
[[nodiscard]] Eigen::Vector3d slot_target(const Kit& kit, int k);
/// At the time limit: a note "out of time" for every pending slot of a kit that has not ended
/// (neither finished nor replaced), the note a kit's own end would have written. Without it a
/// kit whose delivery was still under way when the clock ran out left its missing parts
/// unexplained (ARIAC qual_b_3 seed 1: 33 points "missing (no reason noted)").
void note_unfinished_kits(Belief& b);
/// Why build_kit left a placed part unchecked: it checks every part it places unless the
/// sensors are out.
inline constexpr const char* kUncheckedInBlackout = "not quality-checked (sensor blackout)";
/// The notes at the end of kit `k` (build_kit's end, or a delivery at the deadline): slots left
/// pending (`pending_why`), flipped targets placed upright, placed parts no QC sensor saw
/// (`unchecked_why`).
void note_kit_end(Belief& b, const Kit& k, const std::string& unchecked_why = kUncheckedInBlackout,
                  const std::string& pending_why = "out of time");
/// Whether arm 1..2 reaches believed part `part` now (its top, from above).
[[nodiscard]] bool arm_reaches_part(const Belief& b, int arm, const BeliefPart& part,
                                    const MethodOptions& o = {});
/// Whether arm 1..2 reaches slot `k` of `kit` on AGV `agv`.
[[nodiscard]] bool arm_reaches_slot(int arm, int agv, const Kit& kit, int k);
/// Available parts of `type` that arm 1..2 can fetch now (bins, belt, stray tray parts).
[[nodiscard]] std::vector<int> fetchable(const Belief& b, int arm, const std::string& type,
                                         const MethodOptions& o = {});
/// The fetchable parts (fetchable()) that are on the belt.
[[nodiscard]] std::vector<int> belt_fetchable(const Belief& b, int arm, const std::string& type,
                                              const MethodOptions& o = {});
/// The y where arm 1..2 catches belt part `p` (pick_steps waits there): o.belt_lead s ahead of
/// it, at most 0.1 m inside the far end of the arm's belt reach (there the arm reaches forward,
/// its links downstream of the cup and clear of the parts coming).
[[nodiscard]] double belt_intercept_y(const Belief& b, int arm, const BeliefPart& p,
                                      const MethodOptions& o = {});
/// Whether the belt prior expects a part of `type` within `o.await_belt_within`.
[[nodiscard]] bool belt_expects(const Belief& b, const std::string& type,
                                const MethodOptions& o = {});
/// Whether the belt prior expects a part of `type` within `within` s from now.
[[nodiscard]] bool belt_expects_within(const Belief& b, const std::string& type, double within);
/// Whether arm 1..2 could wait for a belt part of `type` (m_await_belt, and m_direct through it):
/// it reaches the belt, no believed belt part of the type is in its reach, and the belt prior
/// expects one within `o.await_belt_within`.
[[nodiscard]] bool belt_awaitable(const Belief& b, int arm, const std::string& type,
                                  const MethodOptions& o = {});
/// A spot in bin 4 or 3, reachable by both arms, where a part of `type` can be put down (a
/// relay's hand-off, a re-grasp): its footprint, turned any way, 8 cm inside the bin's walls,
/// with the widest gap to the footprints of the believed parts not held (5 cm or more counts
/// the same; then bin 4 first, nearest the bin's centre); none when the best overlaps a part by
/// more than 2.5 cm.
[[nodiscard]] bool handoff_spot(const Belief& b, const std::string& type, Eigen::Vector3d* spot);
/// The part of `type` a relay put down at `spot`: the nearest one in a bin within 0.10 m, or 0.
/// The spot keeps a gap to other parts, and the part lands off it by its offset under the cup,
/// which is unknown (up to the cup radius) after a belt grasp that no camera saw.
[[nodiscard]] int handoff_part(const Belief& b, const Eigen::Vector3d& spot,
                               const std::string& type);
/// AGVs 1..2 allowed by a destination ("agv1", "agv2", "any").
[[nodiscard]] std::vector<int> allowed_agvs(const std::string& destination);
/// Whether AGV `agv` is free for `kit` (no other live kit bound to it).
[[nodiscard]] bool agv_free(const Belief& b, int agv, const Kit& kit);
/// Where a discard transit of arm 1..2 ends: beyond the discard area, the floor between the
/// bins and the arm's AGV (from the layout).
[[nodiscard]] Eigen::Vector3d discard_transit_end(int arm);
/// Whether cup position `tcp` of arm 1..2 is over its discard area, where a part let go falls
/// to the floor off every tray and bin.
[[nodiscard]] bool over_discard_area(int arm, const Eigen::Vector3d& tcp);
/// Tray parts of the kit's AGV that fill no placed slot of it, or are faulty (to remove).
[[nodiscard]] std::vector<int> unwanted_on_tray(const Belief& b, const Kit& kit);

}  // namespace raekit::domain
