#pragma once
/// The kitting cell's dynamics: MuJoCo physics plus the belt, AGVs, vacuum grippers, computed-
/// torque arm tracking, order announcements, drop regions, sensor blackout, sensors and the time
/// limit. One World = one mjData over a shared, never-mutated mjModel (many Worlds may share a
/// model across threads).
///
/// What the agent may read: time, arm_state, gripping (the vacuum sensor), agv_phase,
/// announcements, take_sensor_reports, sensors_blacked_out, time_up. The hidden state (part
/// identities, poses, faulty flags, deliveries) is only in ground_truth(), for the scorer and
/// tests.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "raekit/common/pose.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/events.hpp"
#include "raekit/sim/mujoco.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/sensors.hpp"

namespace raekit::sim {

/// Joint-space vector of one arm: rail, shoulder_pan, shoulder_lift, elbow, wrist_1..3.
using ArmVector = std::array<double, 7>;

/// Options of a World.
struct WorldOptions {
  std::uint64_t seed = 1;        ///< the world's PRNG (grip slip) and the sensors' noise
  double control_period = 0.01;  ///< s per step(); a multiple of the model timestep
  double kp = 1600.0;            ///< computed-torque position gain (1/s^2)
  double kd = 80.0;              ///< computed-torque velocity gain (1/s)
  /// Initial (and default reference) configuration of both arms.
  ArmVector home = {0.0, 0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
  /// When set, the arms start here (qpos and tracker reference) instead of at `home`, at rest:
  /// a belief world starts from the measured configurations without settling time.
  std::optional<std::array<ArmVector, 2>> initial_arms;
  bool sensors = true;           ///< run the SensorSuite each step
  /// Vacuum pull on a held part as a multiple of its weight (the adhesion actuator's ctrl is
  /// scaled per part: a soft contact pulled much harder than needed sinks the part into the cup).
  double suction_hold_g = 20.0;
  /// Let parts at rest sleep (docs/physics.md, "Sleeping parts"): a part still for
  /// kSleepAfter periods with nothing moving near it stops colliding and is held where it rests;
  /// it wakes when an arm, a moving AGV tray or a moving part comes within a margin of it, or
  /// when it is teleported (belt arrival, park, drop region). Off: every part is integrated.
  bool sleep = false;
  /// When MuJoCo finds a bad (NaN/huge) velocity or acceleration of a part's dof, restore the substep's
  /// start and re-seat that part at rest where it was, with a warning, and go on (at most
  /// kMaxRecoveries in a row; then, or for a dof that is not a part's, the World is unstable).
  /// Off: the first bad acceleration makes the World unstable (StepStatus::Unstable).
  bool recover = false;
  /// Kinematic transits, a rollout's cheap fidelity (docs/rae_plan.md, "Rollout physics"): a
  /// period in which nothing but the arms can move is advanced without integrating it. Quiet
  /// means: every part not held is parked, asleep or at rest for kQuietAfter periods; no AGV
  /// drives; every arm either follows a motion marked kinematic (set_arm_kinematic) or is at
  /// rest; no part lies within the wake margin of a moving arm or of the part it holds; no grip
  /// slip is due. Then the marked arms follow their reference exactly (no tracking control),
  /// each held part moves rigidly with its cup, the belt carrier advances, and no contact is
  /// computed; the period's events (belt arrivals, drop regions, sensors) run as usual. Off (the
  /// run's cell, and full-physics rollouts): every period is integrated and the marks are
  /// ignored.
  bool kinematic = false;
  /// Throws std::invalid_argument on a non-positive period or gains.
  void validate() const;
};

/// Result of one step().
enum class StepStatus {
  Ok,         ///< advanced normally
  TimeLimit,  ///< advanced; the trial's time limit has expired
  Unstable,   ///< MuJoCo reported NaN/inf (bad qpos/qvel/qacc): the simulation is invalid
};

/// Measured joint state of one arm.
struct ArmState {
  ArmVector q{}, qd{};
};

enum class AgvPhase { AtStation, Departing, Returning };

/// One part in a delivered tray, as the scorer sees it.
struct DeliveredPart {
  std::string name, type;
  Pose pose;  ///< in the kit tray frame (agvN::kit_tray_N) at delivery
  bool faulty = false;
};

/// One AGV delivery: the tray contents when deliver() was called (ARIAC reads the tray and
/// time-stamps the submission at the deliver call, ROSAriacTaskManagerPlugin.cc:1117, 1136).
struct Delivery {
  int agv = 0;  ///< 1..2
  double time = 0.0;  ///< sim time of the deliver() call
  /// Parts touching the tray (MuJoCo contacts of part geoms with the tray's geoms), plus parts
  /// locked to it by a delivery under way, in part-registry order. A part resting only on another
  /// part does not count (ARIAC's tray plugin counts contacts with the tray link).
  std::vector<DeliveredPart> parts;
};

/// Hidden state: for the scorer and tests only, never for the agent.
struct GroundTruth {
  std::vector<PartState> parts;       ///< every part in the cell (parked ones excluded)
  std::vector<Delivery> deliveries;
  std::array<std::string, 2> held{};  ///< name of the part each arm's vacuum holds, or ""
};

class World {
 public:
  /// Throws std::invalid_argument when the options are invalid or the model lacks an element of
  /// the cell (std::out_of_range from id_of names it).
  World(ModelPtr model, PartRegistry parts, const orders::Trial& trial, WorldOptions opts = {});
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Back to the state a freshly built World(model, parts, trial, opts) has, reusing this
  /// World's mjData (mj_resetData instead of mj_makeData, which page-faults in a buffer of
  /// hundreds of MB): afterwards every step gives bit-identical results to the fresh World's.
  /// `parts` must name the same bodies in the same order as the registry this World was built
  /// with (flags, spawn times and poses may differ). Throws std::invalid_argument otherwise or
  /// when `opts` is invalid; the World is then unchanged.
  void reset(PartRegistry parts, const orders::Trial& trial, WorldOptions opts);

  /// Advance one control period.
  StepStatus step();
  /// Step until `seconds` more have passed (or instability). Returns the last status.
  StepStatus run_for(double seconds);
  [[nodiscard]] double time() const { return d_->time; }

  // ---- arms (0 = arm1, 1 = arm2) ----
  /// Reference of the computed-torque tracker, valid from now: within the period it is
  /// extrapolated with constant qdd.
  void set_arm_reference(int arm, const ArmVector& q, const ArmVector& qd, const ArmVector& qdd);
  [[nodiscard]] ArmState arm_state(int arm) const;
  /// Marks the arm's current motion as one whose outcome its plan decides (a planned transit,
  /// not a motion that stops at a contact): with WorldOptions::kinematic its quiet periods are
  /// followed kinematically. Cleared by the caller when the motion ends; ignored otherwise.
  void set_arm_kinematic(int arm, bool on) { arms_.at(arm).kinematic = on; }
  /// Periods advanced kinematically so far (WorldOptions::kinematic), and all periods.
  [[nodiscard]] long kinematic_periods() const { return kinematic_periods_; }
  [[nodiscard]] long periods() const { return periods_; }
  /// Suction on/off. On: the cup grips a part it touches within 18 deg of the part's surface
  /// normal. Off releases.
  void set_suction(int arm, bool on);
  [[nodiscard]] bool suction_commanded(int arm) const { return arms_.at(arm).suction; }
  /// The vacuum sensor: whether the cup holds a part now.
  [[nodiscard]] bool gripping(int arm) const { return arms_.at(arm).held >= 0; }
  /// The cup face (site armN_tcp) in the world.
  [[nodiscard]] Pose tcp_pose(int arm) const;

  // ---- AGVs (1..2) ----
  /// Send the AGV off with its tray; false (nothing happens) when it is not at its station.
  /// The tray is read now (read_tray) and
  /// recorded as a delivery time-stamped now; those parts are locked to the tray for the trip.
  /// At the end of the drive-off the locked parts and anything else on the tray are removed.
  bool deliver(int agv);
  /// What a delivery of `agv` would read now: the parts touching its tray in the contacts of the
  /// current state (evaluated on a copy of the mjData, so the simulation is untouched), plus the
  /// parts locked to it by a delivery under way (ARIAC's tray
  /// plugin: contacting models plus locked models), poses in the tray frame. The scorer's view;
  /// never the agent's.
  [[nodiscard]] Delivery read_tray(int agv) const;
  [[nodiscard]] AgvPhase agv_phase(int agv) const { return agvs_.at(agv - 1).phase; }
  /// Deliveries made so far, counted at the deliver() call (contents: ground_truth(), scorer
  /// only).
  [[nodiscard]] std::size_t delivery_count() const { return deliveries_.size(); }
  /// The kit tray frame's current world pose.
  [[nodiscard]] Pose tray_pose(int agv) const;

  // ---- trial events ----
  [[nodiscard]] const std::vector<Announcement>& announcements() const {
    return announcer_.announced();
  }
  /// Mark an order completed (it stops being in progress for the announcer).
  bool mark_order_completed(const std::string& id) { return announcer_.mark_completed(id); }
  /// Sensor reports since the last call (empty during blackout).
  [[nodiscard]] std::vector<SensorReport> take_sensor_reports();
  [[nodiscard]] bool sensors_blacked_out() const { return blackout_.active(); }
  [[nodiscard]] bool time_up() const { return time_limit_.expired(time()); }
  /// MuJoCo warnings seen so far ("t=1.23: contact buffer full ..."), each also logged.
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

  // ---- hidden state ----
  [[nodiscard]] GroundTruth ground_truth() const;
  [[nodiscard]] Pose part_pose(const std::string& name) const;  ///< ground truth, world
  /// Test only: set a part's linear velocity (a NaN forces the instability recover handles).
  void debug_set_part_velocity(const std::string& name, const Eigen::Vector3d& v);
  /// Test/debug only: put a part at a world pose at rest (not used by the simulation itself).
  void debug_place_part(const std::string& name, const Pose& world);
  /// Test/belief-world only: put a part in its staging spot, not spawned (it appears at its
  /// registry spawn_time, as a belt arrival does).
  void debug_park_part(const std::string& name);

  // ---- for renderers and tools (read-only) ----
  [[nodiscard]] const mjModel* model() const { return model_.get(); }
  [[nodiscard]] const mjData* data() const { return d_.get(); }
  [[nodiscard]] const PartRegistry& registry() const { return parts_; }
  /// Re-seatings after a bad acceleration so far (WorldOptions::recover).
  [[nodiscard]] int recoveries() const { return recoveries_; }
  /// Parts asleep now (always 0 without WorldOptions::sleep).
  [[nodiscard]] int asleep_count() const;
  /// Whether the part `name` is asleep now.
  [[nodiscard]] bool asleep(const std::string& name) const;

 private:
  struct Arm {
    std::array<int, 7> qadr{}, dadr{}, act{};
    int suction_act = -1, cup_body = -1, cup_geom = -1, tcp_site = -1;
    ArmVector q_ref{}, qd_ref{}, qdd_ref{};
    double ref_time = 0.0;
    bool suction = false;
    bool blocked = false;  ///< slipped or dropped: no grip until suction is commanded again
    int held = -1;         ///< part index
    /// A slip drawn at the grip (raekit.grip_slip_prob): the vacuum lets go once the cup has
    /// travelled this far (m) with the part. By distance, not time: where a part falls then does
    /// not depend on how fast the arm moves.
    std::optional<double> slip_after;
    double travel = 0.0;                 ///< m the cup moved since the grip that drew slip_after
    std::array<double, 3> travel_from{};  ///< the cup's position at the last update
    std::optional<double> lost_since;  ///< held part out of contact since
    bool kinematic = false;  ///< set_arm_kinematic
  };
  struct Agv {
    int qadr = -1, dadr = -1, act = -1, site = -1;
    AgvPhase phase = AgvPhase::AtStation;
    double phase_start = 0.0;
    double dir = 1.0;  ///< +1 drives toward +y
    std::vector<int> locked;  ///< parts read at deliver(): they count until the tray is cleared
  };
  struct Part {
    int body = -1, qadr = -1, dadr = -1;
    double mass = 0.0;
    std::vector<int> geoms;
    bool parked = false, spawned = false;
    double radius = 0.0;  ///< bounding sphere about the body origin (every geom inside)
    bool asleep = false;
    int still = 0;        ///< consecutive periods at rest (sleep candidates need kSleepAfter)
    std::array<mjtNum, 7> rest_qpos{};  ///< where an asleep part is held
    int quiet = 0;  ///< consecutive periods at rest (WorldOptions::kinematic)
  };

  /// Everything but the model lookups: the state a fresh World starts in (ctor and reset).
  void init_state(const orders::Trial& trial);
  void substep_control();
  void update_suction(int arm);
  [[nodiscard]] double suction_ctrl(int part) const;
  /// The geom touching the cup body in `con`, or -1 when the contact does not involve the cup.
  [[nodiscard]] int cup_other(const Arm& A, const mjContact& con) const;
  void after_period();
  /// Sleeping parts: wake those a mover nears, put to sleep those at rest with nothing near.
  void update_sleep();
  /// Hold asleep parts where they rest (after each substep's integration).
  void hold_sleepers();
  void wake(int part);
  /// WorldOptions::kinematic: whether the coming period is quiet (see there).
  [[nodiscard]] bool quiet_period() const;
  /// Advance one quiet period kinematically (arms on their reference, held parts with their cup).
  void kinematic_period();
  /// The at-rest counters of the parts (WorldOptions::kinematic), after each period.
  void update_quiet();
  /// The part index of MuJoCo body `body`, or -1.
  [[nodiscard]] int body_part(int body) const;
  /// The distance from `p` to the surface of the moving geom `g` (capsule/cylinder: its axis
  /// segment less the radius; other types: the bounding sphere), 0 inside.
  [[nodiscard]] double mover_distance(int g, const Eigen::Vector3d& p) const;
  /// MuJoCo's contact filter while sleep is on (mjcb_contactfilter replaces the built-in
  /// contype/conaffinity test, so it does that test too): also drops pairs with an asleep part
  /// of the World stepping on this thread.
  static int contact_filter(const mjModel* m, mjData* d, int g1, int g2);
  void park(int part);
  void set_part_state(int part, const Pose& world, const Eigen::Vector3d& v);
  [[nodiscard]] bool on_tray(int part, int agv, Pose* in_tray) const;
  /// A contact of one of `part`'s geoms with one of `agv`'s tray geoms in `d`'s contacts.
  [[nodiscard]] bool touches_tray(const mjData& d, int part, int agv) const;
  [[nodiscard]] Pose in_tray_frame(int part, int agv) const;
  [[nodiscard]] std::vector<TrayContents> tray_contents(int* placed) const;
  [[nodiscard]] std::vector<PartState> visible_parts() const;
  [[nodiscard]] Pose body_pose(int body) const;

  ModelPtr model_;
  DataPtr d_;
  /// read_tray's copy of d_, made once and reused: a fresh mj_makeData per delivery page-faults
  /// through the whole arena (measured: 4% of a RAE run of final_01 with sleep on).
  mutable DataPtr scratch_;
  PartRegistry parts_;
  WorldOptions opts_;
  double belt_speed_ = 0.2;
  double grip_slip_prob_ = 0.0;
  int nsub_ = 5;
  std::array<Arm, 2> arms_{};
  std::array<Agv, 2> agvs_{};
  std::vector<Part> part_;
  std::vector<int> geom_part_;  ///< geom id -> part index or -1
  std::vector<int> geom_tray_;  ///< geom id -> AGV (1..2) whose tray it is part of, or 0
  std::vector<int> arm_geoms_;  ///< colliding geoms of both arms (movers for sleeping parts)
  std::array<std::vector<int>, 2> arm_geoms_of_;  ///< the same, per arm
  std::array<std::vector<int>, 2> tray_geoms_;  ///< each AGV's tray geoms (movers while it drives)
  int n_asleep_ = 0;
  int belt_qadr_ = -1, belt_dadr_ = -1, belt_act_ = -1;
  std::vector<double> vec_, res_;
  std::mt19937_64 rng_;
  OrderAnnouncer announcer_;
  BlackoutTimer blackout_;
  TimeLimit time_limit_;
  std::vector<orders::DropRegion> drops_;
  std::vector<bool> drop_done_;
  std::optional<SensorSuite> sensors_;
  std::vector<SensorReport> reports_;
  std::vector<Delivery> deliveries_;
  std::vector<std::string> warnings_;
  bool unstable_ = false;
  int recoveries_ = 0;
  long periods_ = 0, kinematic_periods_ = 0;
  bool kinematic_last_ = false;  ///< the last period was kinematic: body poses match qpos
  /// The state at the start of the current substep (WorldOptions::recover).
  std::vector<mjtNum> saved_qpos_, saved_qvel_, saved_act_, saved_warm_;
};

}  // namespace raekit::sim
