#pragma once
/// The ARIAC 2019 kitting scorer: what was delivered on a tray -> points per shipment, order, and
/// trial.
///
/// Semantics (ARIAC 2019 rules, with the choices documented where the rules leave room):
/// - Per shipment, faulty parts are removed from the tray first (they never earn points) and the
///   removal costs the all-products bonus.
/// - presence: sum over part types of min(wanted, delivered)            (max: products count)
/// - all-products bonus: = products count when nothing is missing, nothing is unwanted (an extra
///   part of a wanted type, or a part of an unwanted type) and no faulty part was on the tray;
///   otherwise 0                                                        (max: products count)
/// - pose: +1 per part matched to a target of its type within `xy_tolerance` (distance in the tray
///   xy plane) and `yaw_tolerance` (twist about the target's z axis, wrapped), and with its z axis
///   within `tilt_tolerance` of the target's z axis (so a flipped target needs a flipped part and
///   vice versa). The matching is a maximum bipartite matching (exact, not greedy) (max: products
///   count).
/// - A shipment delivered on the wrong AGV (destination "agv1"/"agv2", delivered on the other)
///   scores 0; "any" accepts both AGVs.
/// - A shipment never delivered scores 0 but counts in the maximum.
/// - Order priority (weight): the first order of the trial has weight 1, every later-announced
///   order weight 3 (ARIAC 2019's priority multiplier for orders announced during the trial). An
///   update (`Order::replaces` non-empty) replaces the order it updates and inherits its weight:
///   the weight is decided by the order's root id (`replaces`, else `id`).
/// - An arm-arm collision zeroes the trial (total 0; the per-order details are still reported,
///   the maximum is unchanged).
/// - Which delivery is which shipment: a delivery with `shipment >= 0` claims that shipment
///   (ARIAC's shipment_type); the others take, in time order (ties: vector order), the lowest
///   shipment index not claimed yet. Only the first delivery of a shipment counts; extra
///   deliveries are ignored and reported in `TrialScore::warnings`.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "raekit/common/pose.hpp"
#include "raekit/orders/trial.hpp"

namespace raekit::metrics {

/// One part actually on a delivered tray (ground truth from the world simulation).
struct TrayPart {
  std::string type;     ///< one of orders::part_types()
  Pose pose;            ///< in the tray frame
  bool faulty = false;  ///< ground truth: the part is faulty
};

/// One delivered tray.
struct Delivery {
  int agv = 1;         ///< 1 or 2
  std::vector<TrayPart> parts;
  double time = 0.0;   ///< sim time of the delivery (s)
  int shipment = -1;   ///< which shipment of the order this claims; -1: the next one (see above)
};

/// Scoring tolerances and weights (ARIAC 2019 defaults).
struct ScoreOptions {
  double xy_tolerance = 0.03;    ///< m, distance in the tray's xy plane
  double yaw_tolerance = 0.1;    ///< rad, twist about the target's z axis
  double tilt_tolerance = 0.3;   ///< rad, angle between the part's and the target's z axes
  int first_order_weight = 1;    ///< priority of the trial's first order (and its updates)
  int later_order_weight = 3;    ///< priority of every later-announced order (and its updates)
  /// Throws std::invalid_argument on a non-positive tolerance/weight or tilt >= pi/2.
  void validate() const;
};

/// A target left unmatched by the pose matching while a part of its type was on the tray: the
/// nearest such part (in the tray xy plane) that no other target took, and how far off it is.
struct PoseMiss {
  std::string type;                                  ///< the target's part type
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< target position (tray frame)
  Eigen::Vector3d part = Eigen::Vector3d::Zero();    ///< the nearest part's position (tray frame)
  double xy_error = 0.0;    ///< m, distance in the tray xy plane
  double yaw_error = 0.0;   ///< rad, twist about the target's z axis (wrapped, signed)
  double tilt_error = 0.0;  ///< rad, angle between the z axes
};

/// The score of one shipment (raw, before the order weight).
struct ShipmentScore {
  std::string order_id;
  int shipment_index = 0;
  std::string destination;   ///< "agv1", "agv2", "any"
  bool delivered = false;
  int agv = 0;               ///< the AGV it was delivered on (0: not delivered)
  double delivery_time = 0.0;
  int presence = 0, presence_max = 0;
  int bonus = 0, bonus_max = 0;
  int pose = 0, pose_max = 0;
  bool wrong_agv = false;
  int faulty_removed = 0;    ///< faulty parts removed from the tray before scoring
  int missing = 0;           ///< wanted parts not on the tray (after faulty removal)
  int unwanted = 0;          ///< non-faulty parts on the tray beyond what was wanted
  std::map<std::string, int> missing_by_type, unwanted_by_type, faulty_by_type;
  int misplaced = 0;         ///< parts of a wanted type present but not matched to a pose
  std::vector<PoseMiss> pose_misses;  ///< what each unmatched target's nearest part got wrong
  [[nodiscard]] int total() const { return presence + bonus + pose; }
  [[nodiscard]] int max() const { return presence_max + bonus_max + pose_max; }
  /// Delivered and every point earned.
  [[nodiscard]] bool complete() const { return delivered && total() == max(); }
};

/// The score of one order: its shipments, raw and weighted.
struct OrderScore {
  std::string id;
  int weight = 1;
  std::vector<ShipmentScore> shipments;
  [[nodiscard]] int raw() const;
  [[nodiscard]] int raw_max() const;
  [[nodiscard]] int weighted() const { return weight * raw(); }
  [[nodiscard]] int weighted_max() const { return weight * raw_max(); }
};

/// The score of a whole trial.
struct TrialScore {
  std::vector<OrderScore> orders;
  bool arm_collision = false;
  int total = 0;   ///< sum of weighted order scores; 0 after an arm-arm collision
  int max = 0;     ///< sum of weighted order maxima
  std::vector<std::string> warnings;  ///< ignored deliveries, etc.
  /// Every shipment of every order delivered with full score, and no collision.
  [[nodiscard]] bool complete() const;
};

/// Number of target products matched to tray parts (same type, within tolerance), maximised over
/// all assignments (exact maximum bipartite matching). Faulty parts are not skipped here.
[[nodiscard]] int max_pose_matches(const std::vector<orders::Product>& targets,
                                   const std::vector<TrayPart>& parts,
                                   const ScoreOptions& opt = {});

/// The errors of `part` against `target` (type ignored): xy distance, signed wrapped yaw twist and
/// tilt, as pose_matches() measures them.
[[nodiscard]] PoseMiss pose_error(const Pose& target, const Pose& part);

/// Does `part` sit on `target` (type ignored) within the tolerances of `opt`?
[[nodiscard]] bool pose_matches(const Pose& target, const Pose& part, const ScoreOptions& opt = {});

/// Score shipment `shipment_index` of `order` from what was delivered.
/// Throws std::invalid_argument on a bad index, AGV number or destination string.
[[nodiscard]] ShipmentScore score_shipment(const orders::Order& order, int shipment_index,
                                           const Delivery& delivery, const ScoreOptions& opt = {});

/// The score of a shipment that was never delivered (0 points, full maximum).
[[nodiscard]] ShipmentScore undelivered_shipment(const orders::Order& order, int shipment_index);

/// The weight of each active order (see the priority rule above), aligned with `active_orders`.
[[nodiscard]] std::vector<int> order_weights(const std::vector<orders::Order>& active_orders,
                                             const ScoreOptions& opt = {});

/// Apply updates: each order whose `replaces` names an earlier order takes that order's place
/// (announcement order in, active orders out).
[[nodiscard]] std::vector<orders::Order> apply_updates(const std::vector<orders::Order>& announced);

/// Score a trial. `deliveries_per_order[i]` are the trays delivered for `active_orders[i]` (a
/// shorter vector means no deliveries for the remaining orders). Throws std::invalid_argument when
/// `deliveries_per_order` is longer than `active_orders` or two active orders share a root id.
[[nodiscard]] TrialScore score_trial(const std::vector<orders::Order>& active_orders,
                                     const std::vector<std::vector<Delivery>>& deliveries_per_order,
                                     bool arm_collision, const ScoreOptions& opt = {});

/// JSON of the scores (every field above, plus total/max/complete).
[[nodiscard]] nlohmann::json to_json(const ShipmentScore& s);
[[nodiscard]] nlohmann::json to_json(const OrderScore& s);
[[nodiscard]] nlohmann::json to_json(const TrialScore& s);

}  // namespace raekit::metrics
