#pragma once
/// The kitting agent's belief: what it knows about the cell, built ONLY from sensor reports
/// (logical cameras, quality-control sensors, the break beam), the robots' proprioception (vacuum
/// sensor, joint state), its own actions (what it placed where) and public information (announced
/// orders, the cell layout, the belt speed of the trial's settings). It never reads ground truth.
///
/// Parts have belief ids (never ground-truth names). Data association: a detection of the same
/// type within `same_part_radius` of a believed part's predicted position is that part; belt parts
/// are predicted forward at the belt speed; a part inside a reporting camera's view that is not
/// re-detected for `forget_after` seconds is removed. No reports (sensor blackout) = no deletions.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "raekit/acting/state.hpp"
#include "raekit/common/pose.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/sensors.hpp"

namespace raekit::domain {

/// Belief update parameters.
struct BeliefOptions {
  double same_part_radius = 0.03;  ///< m: same type this close -> the same part
  double belt_radius = 0.06;       ///< m: association radius for parts on the moving belt
  double forget_after = 1.0;       ///< s unseen inside a reporting camera's view -> removed
  double belt_speed = 0.2;         ///< m/s toward -y (the trial's raekit.belt_speed)
  double qc_radius = 0.04;         ///< m: a QC detection this close to a tray part marks it faulty
  double surface_tolerance = 0.04; ///< m: detections farther than this above a surface are ignored
  /// s: the belt prior's floor on an arrival's standard deviation (a fit to few sightings
  /// underestimates the jitter; belt_prior()).
  double arrival_sd_min = 1.0;
  double drop_radius = 0.15;  ///< m: a carry this close to a drop spot refutes a region there
  /// An update restarts its order's clock, so shipments submitted before it count for nothing
  /// and are built again (ARIAC 2019 and 2020: GetGameScore ignores earlier submissions). Off
  /// for 2017/2018 rules, where a submission counts for the order as it was then.
  bool updates_restart_orders = true;
  /// Throws std::invalid_argument on non-positive values.
  void validate() const;
};

/// Where a believed part is.
enum class Where { Bin, Belt, Tray, Held, Unknown };
[[nodiscard]] const char* to_string(Where w);

/// One believed part.
struct BeliefPart {
  int id = 0;              ///< belief id (from 1), never a ground-truth name
  std::string type;
  Pose pose;               ///< world pose at `seen_at` (for belt parts: at that instant)
  Where where = Where::Unknown;
  int bin = 0;             ///< 1..6 when where == Bin
  int agv = 0;             ///< 1..2 when where == Tray
  int arm = 0;             ///< 1..2 when where == Held
  double seen_at = 0.0;    ///< sim time of the last detection (or of our own placement)
  bool faulty = false;     ///< a QC sensor reported it faulty
  bool reserved = false;   ///< a method is fetching it
  int reserved_by = 0;     ///< the arm whose pick reserved it (0: unknown)
  bool ours = false;       ///< placed on a tray by us (we know which slot it fills)
  int discard_tries = 0;   ///< m_throw_away started on it
  bool left = false;       ///< a tray part we could not remove (discard failed): left there
  int pick_tries = 0;      ///< picks of it started since it was last held (pick_steps)
  /// A tray part taken from its kit's slot for another kit's (m_reclaim): no longer that kit's,
  /// and not one for it to discard (unwanted_on_tray). Cleared when an arm grips it.
  bool promised = false;
};

/// What an arm knows about itself (proprioception) and what it holds (our own actions).
struct ArmBelief {
  bool gripping = false;   ///< the vacuum sensor
  int held = 0;            ///< belief id of the held part, 0 = none known
  bool releasing = false;  ///< a release (suction off) is in progress: losing the grip is expected
  Eigen::Vector3d tcp = Eigen::Vector3d::Zero();  ///< cup position (forward kinematics)
  std::array<double, 7> q{};
  int drops = 0;           ///< grips lost unexpectedly
  Eigen::Vector3d drop_at = Eigen::Vector3d::Zero();  ///< cup position at the last drop
  std::string drop_type;   ///< type of the part lost at the last drop
  /// Where the held part sits under the cup, in the cup's yaw frame (xy), and its world yaw with
  /// the cup at `grip_yaw`, as last seen by a camera while held (measured against the cup's yaw at
  /// that instant); `offset_seen` false until then (then assumed centred).
  Eigen::Vector2d held_offset = Eigen::Vector2d::Zero();
  double held_yaw = 0.0;
  double grip_yaw = 0.0;   ///< the cup yaw when it gripped (our own command)
  bool offset_seen = false;
  /// The held part is held by its underside: put down with the cup pointing down, it lies upside
  /// down (a part picked lying upside down, or taken over from the other arm's cup: m_flip).
  bool held_flipped = false;
  /// Our own planned target point: the belt intercept, or the relay's hand-off spot.
  Eigen::Vector3d belt_target = Eigen::Vector3d::Zero();
  /// Bin spots this arm could not reach above with a part in hand (every IK solution in
  /// collision): stock_spot skips them and their neighbours. Targets chosen again since the last
  /// release began (release_steps' retarget), -1 when there was none left.
  std::vector<Eigen::Vector3d> unreachable_spots;
  int retargets = 0;
  /// A discard throws the held part while the arm moves (docs/domain.md): Armed during the
  /// transit over the discard area, Fired once the let-go (suction off) was posted.
  enum class Throw { None, Armed, Fired };
  Throw throw_state = Throw::None;
  double throw_fired_at = 0.0;  ///< sim time the let-go was posted
  double await_since = 0.0;     ///< sim time m_await_belt started waiting for a belt part
  /// Who holds the arm (our own claim, arm_owner()): the kit whose method uses it; "" = free.
  /// Taken when a transfer or a discard starts, released when it ends, however it ends.
  std::string owner;
  int conflict_waits = 0;       ///< waits of the current motion refused for the other arm
  /// The y of the spot the arm works at (claim_spot: a part it picks, a place it puts one);
  /// none when it is done there (after a place's retreat, or when its transfer ended).
  std::optional<double> work_y;
  /// Sim time the arm started waiting for a work spot (claim_spot), for the wait's deadline.
  double spot_wait_since = 0.0;
};

/// A belt part seen for the first time: when it was on the belt's start (its sighting moved back at
/// the belt speed), and where across the belt. The belt prior learns from these.
struct BeltSighting {
  std::string type;
  double arrival = 0.0;  ///< s: estimated time it came onto the belt (y = layout::kBeltYStart)
  Pose pose;             ///< in the belt frame (origin on the belt top at its start)
};

/// A future belt arrival the belt prior expects: a normal distribution of its arrival time.
struct ExpectedArrival {
  std::string type;
  double mean = 0.0;  ///< s (sim time)
  double sd = 0.0;    ///< s
  Pose pose;          ///< in the belt frame: the type's last sighting's
};

/// A grip lost unexpectedly (a slip or a drop region: the agent cannot tell which).
struct DropSighting {
  std::string type;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();  ///< the cup position
  double time = 0.0;
  /// A part of the type was carried through the spot since (within `drop_radius`) and not lost:
  /// no drop region there (or a spent one).
  bool refuted = false;
};

/// One product slot of a kit.
enum class SlotState { Pending, Placed, Lost };
struct Slot {
  orders::Product product;
  SlotState state = SlotState::Pending;
  int part = 0;             ///< belief id of the part placed (Placed)
  std::string reason;       ///< why it was lost (Lost)
  int attempts = 0;         ///< transfers started
  int transfers = 0;        ///< transfers that ended with the part placed
  int failures = 0;         ///< transfers that failed (accounted when a fill method starts)
  bool waited = false;      ///< m_fill_wait already waited for a part
  double wait_since = 0.0;  ///< when m_fill_wait started waiting
  bool checked = false;     ///< a QC sense ran after its placement
  int flips = 0;            ///< m_flip started on it (an upside-down target)
  bool upside_down = false; ///< the part placed (Placed) was believed upside down then
};

/// One shipment being built.
struct Kit {
  std::string order;        ///< the order id (an update's id once it replaced the original)
  std::string root;         ///< the root order id (what the announcer and scorer key on)
  int shipment = 0;
  std::string destination;  ///< "agv1", "agv2", "any"
  int agv = 0;              ///< 0 until build_kit binds it
  std::vector<Slot> slots;
  bool delivered = false;
  bool finished = false;    ///< build_kit ended (delivered, or given up)
  bool cancelled = false;   ///< replaced by an update
  /// The part being put into a bin for another order before this kit leaves (part_to_unload).
  int unloading = 0;

  /// Some slot is filled (Placed): the kit has something to deliver.
  [[nodiscard]] bool holds_placed() const {
    for (const Slot& s : slots)
      if (s.state == SlotState::Placed) return true;
    return false;
  }
  /// A kit of order `id` (its id, not its root) still to build: neither replaced nor ended.
  [[nodiscard]] bool live_for(const std::string& id) const {
    return order == id && !cancelled && !finished;
  }
};

/// A delivery we asked for (our own action), in order, recorded as the deliver command starts
/// (`time`: then, the World's submission time when it happened).
struct DeliveryRecord {
  std::string order, root;
  int shipment = 0;
  int agv = 0;
  double time = 0.0;
};

/// The belief state ξ of the kitting domain.
class Belief : public acting::CloneableState<Belief> {
 public:
  /// Throws std::invalid_argument when `options` is invalid.
  explicit Belief(BeliefOptions options = {});

  // ---- inputs ----
  void set_time(double t) { time_ = t; }
  void set_blackout(bool b) { blackout_ = b; }
  /// Proprioception of arm 1..2: the vacuum sensor, the joint state and the cup position. A grip
  /// lost while holding a part and not releasing it is a drop: the part is forgotten (cameras will
  /// find it where it fell) and ArmBelief::drops counts it. Returns true on a drop.
  bool set_arm(int arm, bool gripping, const std::array<double, 7>& q,
               const Eigen::Vector3d& tcp);
  /// Feeds sensor reports (call once per tick with what the world gave).
  void observe(const std::vector<sim::SensorReport>& reports);
  /// An announced order: adds a kit per shipment. An update (`replaces` set) cancels the kits of
  /// the order it replaces and takes over their AGV and tray contents (rework).
  void announce(const orders::Order& order);

  // ---- queries ----
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] bool blackout() const { return blackout_; }
  [[nodiscard]] const BeliefOptions& options() const { return options_; }
  [[nodiscard]] const std::vector<BeliefPart>& parts() const { return parts_; }
  [[nodiscard]] const BeliefPart* find(int id) const;
  [[nodiscard]] BeliefPart* find(int id);
  /// The part's position now (belt parts moved forward at the belt speed).
  [[nodiscard]] Eigen::Vector3d predicted(const BeliefPart& p) const { return predicted(p, time_); }
  [[nodiscard]] Eigen::Vector3d predicted(const BeliefPart& p, double t) const;
  /// Parts available to fetch: type `type`, in a bin or on the belt, not faulty, not reserved.
  [[nodiscard]] std::vector<int> available(const std::string& type) const;
  [[nodiscard]] const ArmBelief& arm(int a) const { return arms_.at(a - 1); }
  [[nodiscard]] ArmBelief& arm(int a) { return arms_.at(a - 1); }
  /// Parts on tray `agv`.
  [[nodiscard]] std::vector<int> on_tray(int agv) const;
  /// Whether the break beam is broken now (a belt part is passing it).
  [[nodiscard]] bool beam_broken() const { return beam_; }
  /// Every belt part's first sighting, in sighting order (a part re-seen after being forgotten
  /// is not counted twice: same type, arrival within 1 s).
  [[nodiscard]] const std::vector<BeltSighting>& belt_sightings() const { return sightings_; }
  /// Every unexpected drop, in time order; `refuted` once a part of its type was carried through
  /// its spot without a drop (set_arm).
  [[nodiscard]] const std::vector<DropSighting>& drop_sightings() const { return drop_seen_; }
  /// The belt prior: the arrivals it expects with mean in [from, until], in time order. Learned
  /// from the sightings only: per type with at least two sightings, arrivals are taken as periodic
  /// (a least-squares line through the sightings' arrival times against their index); the next
  /// ones follow that line with the fit's residual standard deviation (two sightings: a quarter of
  /// the period), at least BeliefOptions::arrival_sd_min. An arrival expected since the last
  /// sighting but not yet seen is included while its mean is at most 2 sd before `from`.
  [[nodiscard]] std::vector<ExpectedArrival> belt_prior(double from, double until) const;

  // ---- the agent's own actions ----
  /// Adds a part (tests, and a part we put down somewhere); returns its id.
  int add_part(const std::string& type, const Pose& pose, Where where, int index = 0);
  /// Classifies a world position: Bin (with bin), Belt, Tray (with agv) or Unknown.
  [[nodiscard]] static Where locate(const Eigen::Vector3d& p, int* index);
  void remove_part(int id);
  /// Clears `reserved` on every part not held.
  void clear_reservations();
  /// Clears `reserved` on the parts not held that arm 1..2's pick reserved (the other arm's
  /// reservation stands: it may be fetching it for another kit).
  void clear_reservations(int arm);
  /// The arm grips part `id`.
  void mark_held(int arm, int id);
  /// The arm released its part at `pose` (we put it there): located by locate(). `pose` is the
  /// target of an upright part (origin on the surface, rpy (0, 0, yaw)); a part held by its
  /// underside (ArmBelief::held_flipped) is believed upside down there.
  void mark_released(int arm, const Pose& pose);
  /// Arm `giver`'s part is now held by arm `receiver`, whose cup took it on its opposite face
  /// (m_hand_over). Where it sits under the receiver's cup follows from where it sat under the
  /// giver's and the two cups' poses (forward kinematics of the measured joints).
  void mark_handed_over(int giver, int receiver);
  /// The arm let go of its part somewhere unknown (thrown away): forgotten, and the arm's throw
  /// (ArmBelief::throw_state) spent.
  void mark_discarded(int arm);

  // ---- orders and kits ----
  std::vector<orders::Order> orders;     ///< announced, in announcement order
  std::vector<Kit> kits;                 ///< one per shipment of each announced order
  std::vector<DeliveryRecord> deliveries;
  std::vector<std::string> completed;    ///< order ids whose fulfilment ended
  std::vector<std::string> notes;        ///< what was lost and why (for the result's `lost`)
  /// Orders asked to pause for a higher-priority order (our own decision, run.cpp): their
  /// methods stop at the next safe point (after the current transfer and its check).
  std::vector<std::string> paused;
  double time_limit = -1.0;              ///< the trial's public time limit (-1: none)
  /// The kit for (order id or root id, shipment), not cancelled; nullptr when none.
  [[nodiscard]] Kit* kit(const std::string& order, int shipment);
  [[nodiscard]] const Kit* kit(const std::string& order, int shipment) const;
  /// Whether order `order` has a kit still to build (Kit::live_for).
  [[nodiscard]] bool has_live_kit(const std::string& order) const;
  /// Whether order `order` (id or root id) was asked to pause.
  [[nodiscard]] bool pausing(const std::string& order) const;

  [[nodiscard]] std::string describe() const override;

 private:
  void observe_camera(const sim::SensorReport& r);
  void observe_quality(const sim::SensorReport& r);
  void note_belt_sighting(const std::string& type, const Pose& world, double t);

  BeliefOptions options_;
  double time_ = 0.0;
  bool blackout_ = false;
  bool beam_ = false;
  std::vector<BeliefPart> parts_;
  std::array<ArmBelief, 2> arms_{};
  int next_id_ = 1;
  std::vector<BeltSighting> sightings_;
  std::vector<DropSighting> drop_seen_;
};

}  // namespace raekit::domain
