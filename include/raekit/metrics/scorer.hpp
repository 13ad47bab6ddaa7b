#pragma once
/// The ARIAC kitting scorer: what was delivered on a tray -> points per shipment, order, and
/// trial, by the rules of ARIAC 2019 (default), 2017, 2018 or 2020 (ScoreOptions::rules). The
/// rules, read from ARIAC's source with line numbers: ../shared/ariac/scoring/README.md.
///
/// Per shipment (ARIAC 2019, AriacScorer::GetShipmentScore):
/// - Faulty parts never earn points and cost the all-products bonus.
/// - presence: sum over product kinds (type, and colour when set) of min(wanted, delivered
///   non-faulty)                                                         (max: products count)
/// - all-products bonus: = products count when nothing is missing, nothing is unwanted (an extra
///   part of a wanted kind, or a part of an unwanted kind) and no faulty part was on the tray;
///   otherwise 0                                                         (max: products count)
/// - pose: +1 per wanted product paired with a delivered one of its kind where the distance in the
///   tray xy plane is <= `xy_tolerance`, |q_wanted . q_delivered| >= `min_quaternion_dot` and the
///   Euler yaws (ignition's Yaw() of each quaternion) differ by < `yaw_tolerance` (or by 2 pi
///   within it). The pairing is the best over all assignments per kind (ARIAC tries every
///   permutation; we find the same maximum by bipartite matching). A flipped target has no rule of
///   its own: the quaternion test refuses an upright part for it, and the reverse.
/// - wrong AGV: a shipment for "agv1"/"agv2" delivered elsewhere, or whose destination is neither
///   of those nor "any", scores 0 (ShipmentScore::total() in ARIAC.hh).
/// - Never delivered: 0 points, full maximum.
/// Per game (AriacScorer::GetGameScore, score_game()):
/// - An order's priority is 1 for the first order started and 3 for every later one; an update
///   keeps its order's priority. Order total = priority x its shipments' points.
/// - An update restarts its order's clock: for each wanted shipment type, the first submission at
///   or after the latest update's (else the order's) announcement time counts; earlier, later and
///   unknown-type submissions are ignored (reported in TrialScore::warnings).
/// - An arm-arm collision zeroes the game (details kept, maximum unchanged).
/// 2017 and 2018 (AriacScorer::ScoreTray / ScoreShippingBox): the same presence; the bonus needs
/// nothing missing and as many objects on the tray (faulty ones included) as wanted; pose points
/// by greedy matching in message order (yaw difference <= tolerance, gazebo::math's yaw); no
/// priority, no AGV check, no arm-collision rule (one arm). A submission counts for the first
/// order in progress having its shipment type, scored against that order's version at the time;
/// a resubmission is ignored.
/// 2020: 2019 plus a colour-blind type-presence point per wanted product (sum over base types of
/// min(wanted, delivered non-faulty)), so a perfect product is worth 4.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "raekit/common/pose.hpp"
#include "raekit/orders/trial.hpp"

namespace raekit::metrics {

/// Which year's ARIAC scorer scores a trial.
enum class ScoreRules { Ariac2017, Ariac2018, Ariac2019, Ariac2020 };
/// "ariac2017" .. "ariac2020" (the result JSON's `scoring_rules`).
[[nodiscard]] std::string to_string(ScoreRules r);
/// "2017" or "ariac2017" (.. 2020). Throws std::invalid_argument naming the accepted values.
[[nodiscard]] ScoreRules parse_score_rules(const std::string& s);
/// 2017 and 2018: greedy pose matching, no priority, no AGV check.
[[nodiscard]] bool is_greedy_year(ScoreRules r);

/// One part actually on a delivered tray (ground truth from the world simulation).
struct TrayPart {
  std::string type;     ///< one of orders::part_types() (the base type: no colour suffix)
  Pose pose;            ///< in the tray frame
  bool faulty = false;  ///< ground truth: the part is faulty
  std::string colour = {};  ///< "" = none; 2020's coloured parts ("red"), same meaning as the order's
};

/// One delivered tray (ARIAC: one submitted shipment).
struct Delivery {
  /// 1 or 2; 0 = a destination that is neither AGV's tray (wrong for "agv1"/"agv2" shipments).
  int agv = 1;
  std::vector<TrayPart> parts;  ///< in the order the tray reports them (2017/2018 greedy order)
  double time = 0.0;   ///< sim time of the submission (s): when deliver was called
  std::string shipment_type;  ///< score_game: ARIAC's shipment_type ("order_0_shipment_0")
};

/// Scoring tolerances and weights (ARIAC defaults).
struct ScoreOptions {
  double xy_tolerance = 0.03;         ///< m, distance in the tray's xy plane
  double yaw_tolerance = 0.1;         ///< rad, difference of the Euler yaws
  double min_quaternion_dot = 0.95;   ///< |q_wanted . q_delivered| at least this
  int first_order_weight = 1;    ///< priority of the first order started (2019/2020 rules)
  int later_order_weight = 3;    ///< priority of every later-started order (2019/2020 rules)
  ScoreRules rules = ScoreRules::Ariac2019;
  /// Throws std::invalid_argument on a non-positive tolerance or weight, a dot outside (0, 1],
  /// or a rules value outside the enum.
  void validate() const;
};

/// A target left unmatched by the pose matching while a part of its kind was on the tray: the
/// nearest such part (in the tray xy plane) that no other target took, and how far off it is.
struct PoseMiss {
  std::string type;                                  ///< the target's part type
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< target position (tray frame)
  Eigen::Vector3d part = Eigen::Vector3d::Zero();    ///< the nearest part's position (tray frame)
  double xy_error = 0.0;    ///< m, distance in the tray xy plane
  double yaw_error = 0.0;   ///< rad, Euler-yaw difference, part - target, wrapped to (-pi, pi]
  double tilt_error = 0.0;  ///< rad, angle between the z axes (for the reader; not a rule)
  double dot = 1.0;         ///< |q_target . q_part| (the rule: >= min_quaternion_dot)
};

/// The score of one shipment (raw, before the order weight).
struct ShipmentScore {
  std::string order_id;
  int shipment_index = 0;
  std::string shipment_type;  ///< ARIAC's name ("order_0_shipment_0", 2017: "order_0_kit_0")
  std::string destination;   ///< "agv1", "agv2", "any" (anything else: always wrong)
  bool delivered = false;
  int agv = 0;               ///< the AGV it was delivered on (0: not delivered / unknown tray)
  double delivery_time = 0.0;
  int presence = 0, presence_max = 0;
  int bonus = 0, bonus_max = 0;
  int pose = 0, pose_max = 0;
  int type_presence = 0, type_presence_max = 0;  ///< 2020's colour-blind point (else 0)
  bool wrong_agv = false;
  int faulty_removed = 0;    ///< faulty parts removed from the tray before scoring
  int missing = 0;           ///< wanted parts not on the tray (after faulty removal)
  int unwanted = 0;          ///< non-faulty parts on the tray beyond what was wanted
  std::map<std::string, int> missing_by_type, unwanted_by_type, faulty_by_type;
  int misplaced = 0;         ///< parts of a wanted kind present but not matched to a pose
  std::vector<PoseMiss> pose_misses;  ///< what each unmatched target's nearest part got wrong
  [[nodiscard]] int total() const { return presence + bonus + pose + type_presence; }
  [[nodiscard]] int max() const {
    return presence_max + bonus_max + pose_max + type_presence_max;
  }
  /// Delivered and every point earned.
  [[nodiscard]] bool complete() const { return delivered && total() == max(); }
};

/// The score of one order: its shipments, raw and weighted.
struct OrderScore {
  std::string id;
  int weight = 1;                ///< ARIAC's priority
  double start_time = 0.0;       ///< score_game: the (latest update's) announcement time
  /// score_game: last counted submission - start_time once every shipment is submitted, else -1.
  double time_taken = -1.0;
  std::vector<ShipmentScore> shipments;
  [[nodiscard]] int raw() const;
  [[nodiscard]] int raw_max() const;
  [[nodiscard]] int weighted() const { return weight * raw(); }
  [[nodiscard]] int weighted_max() const { return weight * raw_max(); }
  /// Every shipment submitted (ARIAC's OrderScore::isComplete; not "every point earned").
  [[nodiscard]] bool all_submitted() const;
};

/// The score of a whole trial.
struct TrialScore {
  std::vector<OrderScore> orders;
  bool arm_collision = false;
  int total = 0;   ///< sum of weighted order scores; 0 after an arm-arm collision (2019/2020)
  int max = 0;     ///< sum of weighted order maxima
  ScoreRules rules = ScoreRules::Ariac2019;  ///< which rules scored it
  std::vector<std::string> warnings;  ///< ignored deliveries, etc.
  /// Every shipment of every order delivered with full score, and no collision.
  [[nodiscard]] bool complete() const;
};

/// One shipment an order wants, as ARIAC's order message carries it.
struct WantedShipment {
  std::string type;         ///< shipment type ("order_0_shipment_0")
  std::string destination;  ///< "agv1", "agv2", "any"; anything else scores the shipment 0
  std::vector<orders::Product> products;
};

/// An order as ARIAC's scorer sees it: shipments with their own products. (orders::Order gives
/// every shipment the same products; ARIAC's own unit tests do not.)
struct ScoredOrder {
  std::string id;        ///< "order_0", "order_0_update_0"
  std::string replaces;  ///< "" for a new order, else the id of the order this updates
  std::vector<WantedShipment> shipments;
};

/// The order an id belongs to: "order_0_update_1" -> "order_0" (ARIAC's naming of updates).
[[nodiscard]] std::string base_order_id(const std::string& id);

/// ARIAC's name of shipment `k` of `order`: `<base>_shipment_<k>` (2017: `<base>_kit_<k>`), where
/// the base is the order an update replaces (updates keep the base names).
[[nodiscard]] std::string shipment_type_name(const orders::Order& order, int k, ScoreRules rules);
/// `order` with one WantedShipment per shipment (destinations missing in the file: "any").
[[nodiscard]] ScoredOrder scored_order(const orders::Order& order, ScoreRules rules);

/// One order announcement: a new order (`order.replaces` empty) or an update.
struct OrderEvent {
  double time = 0.0;
  ScoredOrder order;
};

/// Number of target products matched to tray parts (same kind, within tolerance), maximised over
/// all assignments (exact maximum bipartite matching). Faulty parts are not skipped here.
[[nodiscard]] int max_pose_matches(const std::vector<orders::Product>& targets,
                                   const std::vector<TrayPart>& parts,
                                   const ScoreOptions& opt = {});

/// ARIAC's quaternion of a pose given as rpy (ignition's Quaterniond(roll, pitch, yaw)).
[[nodiscard]] Eigen::Quaterniond ariac_quaternion(const Pose& p);
/// The Euler yaw ARIAC's scorer takes of `q`: ignition's Yaw() (2019/2020: 0 at exact gimbal
/// lock) or gazebo::math's GetYaw() (2017/2018).
[[nodiscard]] double ariac_yaw(const Eigen::Quaterniond& q, ScoreRules rules);

/// The errors of `part` against `target` (type ignored): xy distance, wrapped Euler-yaw
/// difference, |quaternion dot| and tilt, as pose_matches() measures them.
[[nodiscard]] PoseMiss pose_error(const Pose& target, const Pose& part,
                                  ScoreRules rules = ScoreRules::Ariac2019);

/// Does `part` sit on `target` (type ignored) within the tolerances and by the rules of `opt`?
[[nodiscard]] bool pose_matches(const Pose& target, const Pose& part, const ScoreOptions& opt = {});

/// Score one wanted shipment from what was delivered (order_id, index: for the report).
/// Throws std::invalid_argument on an AGV number outside 0..2.
[[nodiscard]] ShipmentScore score_wanted(const WantedShipment& wanted, const std::string& order_id,
                                         int shipment_index, const Delivery& delivery,
                                         const ScoreOptions& opt = {});
/// Score shipment `shipment_index` of `order` from what was delivered.
/// Throws std::invalid_argument on a bad index or an AGV number outside 0..2.
[[nodiscard]] ShipmentScore score_shipment(const orders::Order& order, int shipment_index,
                                           const Delivery& delivery, const ScoreOptions& opt = {});

/// The score of a shipment that was never delivered (0 points, full maximum).
[[nodiscard]] ShipmentScore undelivered_shipment(const orders::Order& order, int shipment_index,
                                                 const ScoreOptions& opt = {});
[[nodiscard]] ShipmentScore undelivered_wanted(const WantedShipment& wanted,
                                               const std::string& order_id, int shipment_index,
                                               const ScoreOptions& opt = {});

/// Score a game as ARIAC's scorer does (see the top of this file): the order announcements in the
/// order they happened, the submissions in the order they were made (each names its
/// `shipment_type`), and whether the arms collided.
[[nodiscard]] TrialScore score_game(const std::vector<OrderEvent>& orders,
                                    const std::vector<Delivery>& submissions, bool arm_collision,
                                    const ScoreOptions& opt = {});

/// JSON of the scores (every field above, plus total/max/complete).
[[nodiscard]] nlohmann::json to_json(const ShipmentScore& s);
/// The inverse of to_json(ShipmentScore) for what the points need (ids, the point fields,
/// delivered, agv, wrong_agv, faulty_removed, missing, unwanted, misplaced and the by-type maps;
/// pose_misses are not read back). Missing keys keep their defaults (older results lack
/// type_presence); throws std::invalid_argument on a mistyped value.
[[nodiscard]] ShipmentScore shipment_score_from_json(const nlohmann::json& j);
[[nodiscard]] nlohmann::json to_json(const OrderScore& s);
[[nodiscard]] nlohmann::json to_json(const TrialScore& s);

}  // namespace raekit::metrics
