#include "raekit/sim/world.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "raekit/sim/layout.hpp"

namespace raekit::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAgvPosGain = 5.0;  ///< 1/s: AGV position error -> velocity correction
constexpr double kGripGrace = 0.05;  ///< s without contact before a held part counts as lost

/// Smooth (cosine) move from 0 to `dist` over `duration`: position and velocity at `t`.
std::pair<double, double> cosine_profile(double t, double duration, double dist) {
  if (t <= 0) return {0.0, 0.0};
  if (t >= duration) return {dist, 0.0};
  const double w = kPi / duration;
  return {dist * (1 - std::cos(w * t)) / 2, dist * w * std::sin(w * t) / 2};
}

// Sleeping parts (WorldOptions::sleep). A part is at rest below these speeds (its free joint's
// linear m/s, angular rad/s); it may sleep after kSleepAfter periods at rest (0.5 s). A part
// moving faster than the mover speeds wakes sleepers it nears. Margins are between bounding
// shapes: wide enough for an arm at 2 m/s to be seen two periods before it can touch.
constexpr double kStillV = 0.002, kStillW = 0.02;
constexpr double kMoverV = 0.01, kMoverW = 0.1;
constexpr int kSleepAfter = 50;
constexpr double kWakeMargin = 0.05, kTouchMargin = 0.01;
// Kinematic periods (WorldOptions::kinematic). A part is quiet after kQuietAfter periods at rest
// (the sleep thresholds): a part placed at a believed pose starts at rest but may still fall or
// settle, which the first period of physics shows. An arm that follows no kinematic motion is
// at rest below kArmStill rad/s on every joint (an arm holding after a motion still settles
// under its tracker for a few periods).
constexpr int kQuietAfter = 10;
constexpr double kArmStill = 0.01;
// A moving arm (or the part it carries) this close to a part's bounding sphere is physics' (its
// geoms by their surface, capsules exactly, others by their bounding sphere). The quiet test runs
// every period, so it needs to cover one period of travel: a TCP at the transit limits (half the
// UR10's) moves about 1.5 cm per period.
constexpr double kQuietMargin = 0.025;
/// Re-seatings of one substep before a bad acceleration makes the World unstable.
constexpr int kMaxRecoveries = 3;

/// The World stepping on this thread (set by World::step): the contact filter's context.
thread_local const void* tl_stepping = nullptr;

/// The AGV number (1..2) of a tray frame name ("agv2::kit_tray_2", "kit_tray_2"), or 0.
int tray_of_frame(const std::string& frame) {
  const auto pos = frame.find("kit_tray_");
  if (pos == std::string::npos || pos + 9 >= frame.size()) return 0;
  const char c = frame[pos + 9];
  return (c == '1' || c == '2') ? c - '0' : 0;
}

}  // namespace

void WorldOptions::validate() const {
  if (!(control_period > 0) || control_period > 0.1)
    throw std::invalid_argument(fmt::format("control_period {} outside (0, 0.1]", control_period));
  if (!(kp > 0) || !(kd > 0)) throw std::invalid_argument("kp and kd must be positive");
  if (!(suction_hold_g > 0)) throw std::invalid_argument("suction_hold_g must be positive");
}

World::World(ModelPtr model, PartRegistry parts, const orders::Trial& trial, WorldOptions opts)
    : model_(std::move(model)),
      parts_(std::move(parts)),
      opts_(std::move(opts)),
      announcer_(trial.orders) {
  opts_.validate();
  if (!model_) throw std::invalid_argument("World: null model");
  const mjModel* m = model_.get();
  d_ = make_data(m);
  vec_.assign(m->nv, 0.0);
  res_.assign(m->nv, 0.0);

  for (int a = 0; a < 2; ++a) {
    Arm& A = arms_[a];
    const std::string n = layout::arm_name(a);
    for (int j = 0; j < 7; ++j) {
      const int jid = id_of(m, mjOBJ_JOINT, n + "_" + layout::kJointSuffix[j]);
      A.qadr[j] = m->jnt_qposadr[jid];
      A.dadr[j] = m->jnt_dofadr[jid];
      A.act[j] = id_of(m, mjOBJ_ACTUATOR, n + "_" + layout::kJointSuffix[j] + "_motor");
    }
    A.suction_act = id_of(m, mjOBJ_ACTUATOR, n + "_suction");
    A.cup_body = id_of(m, mjOBJ_BODY, n + "_cup");
    A.cup_geom = id_of(m, mjOBJ_GEOM, n + "_cup");
    A.tcp_site = id_of(m, mjOBJ_SITE, n + "_tcp");
  }
  for (int g = 0; g < 2; ++g) {
    Agv& G = agvs_[g];
    const int jid = id_of(m, mjOBJ_JOINT, fmt::format("agv{}_drive", g + 1));
    G.qadr = m->jnt_qposadr[jid];
    G.dadr = m->jnt_dofadr[jid];
    G.act = id_of(m, mjOBJ_ACTUATOR, fmt::format("agv{}_motor", g + 1));
    G.site = id_of(m, mjOBJ_SITE, fmt::format("kit_tray_{}", g + 1));
    G.dir = layout::kAgvY[g] > 0 ? 1.0 : -1.0;
  }
  belt_qadr_ = m->jnt_qposadr[id_of(m, mjOBJ_JOINT, "belt_drive")];
  belt_dadr_ = m->jnt_dofadr[id_of(m, mjOBJ_JOINT, "belt_drive")];
  belt_act_ = id_of(m, mjOBJ_ACTUATOR, "belt_motor");

  // Tray geoms: the colliding geoms of each AGV body (the tray floor and rims; the chassis and
  // wheels are visual only).
  geom_tray_.assign(m->ngeom, 0);
  for (int g = 0; g < 2; ++g) {
    const int body = id_of(m, mjOBJ_BODY, fmt::format("agv{}", g + 1));
    for (int k = 0; k < m->ngeom; ++k)
      if (m->geom_bodyid[k] == body && (m->geom_contype[k] || m->geom_conaffinity[k]))
        geom_tray_[k] = g + 1;
  }
  for (int k = 0; k < m->ngeom; ++k)
    if (geom_tray_[k]) tray_geoms_[geom_tray_[k] - 1].push_back(k);
  // Arm geoms: every colliding geom of a body named armN... (links, carriage, cup and pads).
  for (int k = 0; k < m->ngeom; ++k) {
    if (!m->geom_contype[k] && !m->geom_conaffinity[k]) continue;
    const char* bn = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[k]);
    const std::string b = bn ? bn : "";
    if (b.rfind("arm1", 0) == 0 || b.rfind("arm2", 0) == 0) arm_geoms_.push_back(k);
    if (b.rfind("arm1", 0) == 0) arm_geoms_of_[0].push_back(k);
    if (b.rfind("arm2", 0) == 0) arm_geoms_of_[1].push_back(k);
  }
  geom_part_.assign(m->ngeom, -1);
  part_.resize(parts_.parts.size());
  for (std::size_t i = 0; i < parts_.parts.size(); ++i) {
    const PartEntry& e = parts_.parts[i];
    Part& p = part_[i];
    p.body = id_of(m, mjOBJ_BODY, e.name);
    const int jid = m->body_jntadr[p.body];
    if (jid < 0 || m->jnt_type[jid] != mjJNT_FREE)
      throw std::invalid_argument(fmt::format("part body '{}' has no free joint", e.name));
    p.qadr = m->jnt_qposadr[jid];
    p.dadr = m->jnt_dofadr[jid];
    p.mass = m->body_subtreemass[p.body];
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == p.body) {
        p.geoms.push_back(g);
        geom_part_[g] = static_cast<int>(i);
        p.radius = std::max(p.radius, mju_norm3(m->geom_pos + 3 * g) + m->geom_rbound[g]);
      }
  }
  init_state(trial);
}

void World::reset(PartRegistry parts, const orders::Trial& trial, WorldOptions opts) {
  opts.validate();
  if (parts.parts.size() != parts_.parts.size())
    throw std::invalid_argument(fmt::format("World::reset: {} parts, the World has {}",
                                            parts.parts.size(), parts_.parts.size()));
  for (std::size_t i = 0; i < parts.parts.size(); ++i)
    if (parts.parts[i].name != parts_.parts[i].name)
      throw std::invalid_argument(fmt::format("World::reset: part {} is '{}', the World's is '{}'",
                                              i, parts.parts[i].name, parts_.parts[i].name));
  const mjModel* m = model_.get();
  if (!(trial.raekit.belt_speed >= 0)) throw std::invalid_argument("belt_speed must be >= 0");
  const double nsub = opts.control_period / m->opt.timestep;
  if (std::lround(nsub) < 1 || std::abs(std::lround(nsub) * m->opt.timestep - opts.control_period) > 1e-9)
    throw std::invalid_argument(fmt::format("control_period {} is not a multiple of timestep {}",
                                            opts.control_period, m->opt.timestep));
  // The same two calls as make_data() (mj_makeData resets the data, then a forward), so the
  // state below is built on the same bits.
  mj_resetData(m, d_.get());
  mj_forward(m, d_.get());
  parts_ = std::move(parts);
  opts_ = std::move(opts);
  init_state(trial);
}

void World::init_state(const orders::Trial& trial) {
  const mjModel* m = model_.get();
  belt_speed_ = trial.raekit.belt_speed;
  grip_slip_prob_ = trial.raekit.grip_slip_prob;
  if (!(belt_speed_ >= 0)) throw std::invalid_argument("belt_speed must be >= 0");
  nsub_ = static_cast<int>(std::lround(opts_.control_period / m->opt.timestep));
  if (nsub_ < 1 || std::abs(nsub_ * m->opt.timestep - opts_.control_period) > 1e-9)
    throw std::invalid_argument(fmt::format("control_period {} is not a multiple of timestep {}",
                                            opts_.control_period, m->opt.timestep));
  rng_.seed(opts_.seed);
  announcer_ = OrderAnnouncer(trial.orders);
  blackout_ = BlackoutTimer(trial.blackout);
  time_limit_ = TimeLimit(trial.time_limit);
  drops_ = trial.drops;
  drop_done_.assign(drops_.size(), false);
  for (int a = 0; a < 2; ++a) {
    Arm& A = arms_[a];
    const ArmVector& q0 = opts_.initial_arms ? (*opts_.initial_arms)[a] : opts_.home;
    for (int j = 0; j < 7; ++j) d_->qpos[A.qadr[j]] = q0[j];
    A.q_ref = q0;
    A.qd_ref = {};
    A.qdd_ref = {};
    A.ref_time = 0.0;
    A.suction = false;
    A.blocked = false;
    A.held = -1;
    A.slip_after.reset();
    A.lost_since.reset();
    A.kinematic = false;
  }
  for (Agv& G : agvs_) {
    G.phase = AgvPhase::AtStation;
    G.phase_start = 0.0;
    G.locked.clear();
  }
  d_->qvel[belt_dadr_] = -belt_speed_;
  for (std::size_t i = 0; i < parts_.parts.size(); ++i) {
    part_[i].parked = parts_.parts[i].starts_parked;
    part_[i].spawned = !parts_.parts[i].starts_parked;
    part_[i].asleep = false;
    part_[i].still = 0;
    part_[i].quiet = 0;
  }
  n_asleep_ = 0;
  recoveries_ = 0;
  periods_ = kinematic_periods_ = 0;
  kinematic_last_ = false;
  if (opts_.sleep) {
    // One filter for the process (a global of MuJoCo's): it applies the built-in test to every
    // World's collisions and drops asleep parts' pairs only for the World stepping on the thread.
    static std::once_flag installed;
    std::call_once(installed, [] { mjcb_contactfilter = &World::contact_filter; });
  }
  sensors_.reset();
  if (opts_.sensors)
    sensors_.emplace(SensorSuiteOptions::from_settings(trial.raekit, opts_.seed));
  reports_.clear();
  deliveries_.clear();
  warnings_.clear();
  unstable_ = false;
  mj_forward(m, d_.get());
}

void World::set_arm_reference(int arm, const ArmVector& q, const ArmVector& qd,
                              const ArmVector& qdd) {
  Arm& A = arms_.at(arm);
  A.q_ref = q;
  A.qd_ref = qd;
  A.qdd_ref = qdd;
  A.ref_time = time();
}

ArmState World::arm_state(int arm) const {
  const Arm& A = arms_.at(arm);
  ArmState s;
  for (int j = 0; j < 7; ++j) {
    s.q[j] = d_->qpos[A.qadr[j]];
    s.qd[j] = d_->qvel[A.dadr[j]];
  }
  return s;
}

void World::set_suction(int arm, bool on) {
  Arm& A = arms_.at(arm);
  if (on && !A.suction) A.slip_after.reset();
  if (!on) A.blocked = false;
  A.suction = on;
}

Pose World::body_pose(int body) const {
  const mjtNum* p = d_->xpos + 3 * body;
  const mjtNum* q = d_->xquat + 4 * body;
  return Pose::from_quaternion({p[0], p[1], p[2]}, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
}

Pose World::tcp_pose(int arm) const {
  const Arm& A = arms_.at(arm);
  const mjtNum* p = d_->site_xpos + 3 * A.tcp_site;
  const mjtNum* R = d_->site_xmat + 9 * A.tcp_site;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R);
  return Pose::from_isometry(T);
}

Pose World::tray_pose(int agv) const {
  const mjtNum* p = d_->site_xpos + 3 * agvs_.at(agv - 1).site;
  Pose t;
  t.xyz = {p[0], p[1], p[2]};
  return t;  // trays stay world-aligned (slide joints only)
}

bool World::deliver(int agv) {
  Agv& G = agvs_.at(agv - 1);
  if (G.phase != AgvPhase::AtStation) return false;
  Delivery del = read_tray(agv);
  G.locked.clear();
  for (const DeliveredPart& p : del.parts) G.locked.push_back(parts_.find(p.name));
  spdlog::info("sim: t={:.2f} agv{} delivers {} parts", del.time, agv, del.parts.size());
  deliveries_.push_back(std::move(del));
  G.phase = AgvPhase::Departing;
  G.phase_start = time();
  return true;
}

bool World::touches_tray(const mjData& d, int part, int agv) const {
  for (int c = 0; c < d.ncon; ++c) {
    const mjContact& con = d.contact[c];
    if (con.exclude != 0) continue;  // in the margin gap: not touching
    const bool a = geom_part_[con.geom1] == part && geom_tray_[con.geom2] == agv;
    const bool b = geom_part_[con.geom2] == part && geom_tray_[con.geom1] == agv;
    if (a || b) return true;
  }
  return false;
}

Pose World::in_tray_frame(int part, int agv) const {
  Pose w = body_pose(part_[part].body);
  w.xyz -= tray_pose(agv).xyz;  // trays are world-aligned: only the origin moves
  return w;
}

Delivery World::read_tray(int agv) const {
  // The contacts in d_ were found at the start of the last substep, before its integration:
  // evaluate those of the current state, on a copy. Not on d_ itself: that changes the steps
  // after it (measured: ARIAC qual_b_1 seed 1 went from 12 to 10 points, sim time 340 -> 420 s).
  if (!scratch_) scratch_ = copy_data(model_.get(), d_.get());
  else mj_copyData(scratch_.get(), model_.get(), d_.get());
  mjData* now = scratch_.get();
  mj_fwdPosition(model_.get(), now);
  const Agv& G = agvs_.at(agv - 1);
  Delivery del;
  del.agv = agv;
  del.time = time();
  for (std::size_t i = 0; i < part_.size(); ++i) {
    const int k = static_cast<int>(i);
    if (part_[i].parked) continue;
    const bool locked = std::find(G.locked.begin(), G.locked.end(), k) != G.locked.end();
    if (!locked && !touches_tray(*now, k, agv)) continue;
    del.parts.push_back(
        {parts_.parts[i].name, parts_.parts[i].type, in_tray_frame(k, agv), parts_.parts[i].faulty});
  }
  return del;
}

int World::cup_other(const Arm& A, const mjContact& con) const {
  const int* bodyid = model_->geom_bodyid;
  if (bodyid[con.geom1] == A.cup_body) return con.geom2;
  if (bodyid[con.geom2] == A.cup_body) return con.geom1;
  return -1;
}

double World::suction_ctrl(int part) const {
  const mjModel* m = model_.get();
  const int act = arms_[0].suction_act;
  const double gain = m->actuator_gainprm[act * mjNGAIN];
  const double g = std::abs(m->opt.gravity[2]);
  return std::clamp(opts_.suction_hold_g * part_[part].mass * g / gain, 0.0, 1.0);
}

void World::update_suction(int arm) {
  mjData* d = d_.get();
  Arm& A = arms_[arm];
  if (A.slip_after && A.held >= 0) {
    const mjtNum* x = d->xpos + 3 * A.cup_body;
    A.travel += std::hypot(x[0] - A.travel_from[0], x[1] - A.travel_from[1], x[2] - A.travel_from[2]);
    A.travel_from = {x[0], x[1], x[2]};
    if (A.travel >= *A.slip_after) {
      A.blocked = true;  // the vacuum lets go mid-transport
      A.slip_after.reset();
    }
  }
  if (!A.suction || A.blocked) {
    d->ctrl[A.suction_act] = 0;
    A.held = -1;
    A.lost_since.reset();
    return;
  }
  // Holding: keep the grip while the cup still touches the held part (a short loss of contact,
  // e.g. while the part settles against the cup, is bridged for kGripGrace).
  if (A.held >= 0) {
    bool touching = false;
    for (int c = 0; c < d->ncon && !touching; ++c) {
      const mjContact& con = d->contact[c];
      const int other = cup_other(A, con);
      touching = other >= 0 && geom_part_[other] == A.held;
    }
    if (touching) A.lost_since.reset();
    else if (!A.lost_since) A.lost_since = d->time;
    if (!A.lost_since || d->time - *A.lost_since < kGripGrace) {
      d->ctrl[A.suction_act] = suction_ctrl(A.held);
      return;
    }
    A.held = -1;  // the part is gone
    A.lost_since.reset();
  }
  // Engaging: the cup touches a part with the cup axis within 18 deg of the contact normal.
  const mjtNum* R = d->xmat + 9 * A.cup_body;
  const Eigen::Vector3d axis(R[2], R[5], R[8]);
  const double cos_max = std::cos(layout::kGripMaxAngleDeg * kPi / 180.0);
  int found = -1;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const int other = cup_other(A, con);
    if (other < 0 || geom_part_[other] < 0) continue;  // contacts exist within the cup margin
    const Eigen::Vector3d n(con.frame[0], con.frame[1], con.frame[2]);
    if (std::abs(n.dot(axis)) >= cos_max) {
      found = geom_part_[other];
      break;
    }
  }
  if (found < 0) {
    d->ctrl[A.suction_act] = 0;
    return;
  }
  d->ctrl[A.suction_act] = suction_ctrl(found);
  if (A.held != found && !A.slip_after && grip_slip_prob_ > 0) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // 3-40 cm: mostly while lifting (the part falls back into its bin), sometimes early in
    // the transit (onto the floor or another bin), as the 0.5-2.5 s after the grip were at
    // the arm's former speeds.
    if (u(rng_) < grip_slip_prob_) {
      A.slip_after = 0.03 + 0.37 * u(rng_);
      A.travel = 0.0;
      const mjtNum* x = d->xpos + 3 * A.cup_body;
      A.travel_from = {x[0], x[1], x[2]};
    }
  }
  A.held = found;
}

void World::substep_control() {
  const mjModel* m = model_.get();
  mjData* d = d_.get();
  // Arms: computed torque tau = M(q)(qdd_ref + Kp e + Kd ed) + bias - passive.
  for (int a = 0; a < 2; ++a) {
    Arm& A = arms_[a];
    const double tau_t = d->time - A.ref_time;
    std::fill(vec_.begin(), vec_.end(), 0.0);
    for (int j = 0; j < 7; ++j) {
      const double qr = A.q_ref[j] + A.qd_ref[j] * tau_t + 0.5 * A.qdd_ref[j] * tau_t * tau_t;
      const double vr = A.qd_ref[j] + A.qdd_ref[j] * tau_t;
      const double e = qr - d->qpos[A.qadr[j]], ed = vr - d->qvel[A.dadr[j]];
      vec_[A.dadr[j]] = A.qdd_ref[j] + opts_.kp * e + opts_.kd * ed;
    }
    mj_mulM(m, d, res_.data(), vec_.data());
    for (int j = 0; j < 7; ++j) {
      const int i = A.dadr[j];
      d->ctrl[A.act[j]] = res_[i] + d->qfrc_bias[i] - d->qfrc_passive[i];
    }
    update_suction(a);
  }
  // Belt and AGVs: velocity actuators.
  d->ctrl[belt_act_] = -belt_speed_;
  for (int g = 0; g < 2; ++g) {
    Agv& G = agvs_[g];
    const double t = d->time - G.phase_start;
    double s = 0, v = 0;
    if (G.phase == AgvPhase::Departing) {
      std::tie(s, v) = cosine_profile(t, layout::kAgvDriveOff, layout::kAgvDriveDistance);
    } else if (G.phase == AgvPhase::Returning) {
      std::tie(s, v) = cosine_profile(t, layout::kAgvReturn, layout::kAgvDriveDistance);
      s = layout::kAgvDriveDistance - s;
      v = -v;
    }
    d->ctrl[G.act] = G.dir * v + kAgvPosGain * (G.dir * s - d->qpos[G.qadr]);
  }
}

StepStatus World::step() {
  const mjModel* m = model_.get();
  mjData* d = d_.get();
  if (unstable_) return StepStatus::Unstable;
  ++periods_;
  if (opts_.kinematic && quiet_period()) {
    kinematic_period();
    ++kinematic_periods_;
    kinematic_last_ = true;
    after_period();
    return time_up() ? StepStatus::TimeLimit : StepStatus::Ok;
  }
  kinematic_last_ = false;
  struct Stepping {  // this World's collisions are the filter's for the period
    const void* prev;
    explicit Stepping(const void* w) : prev(tl_stepping) { tl_stepping = w; }
    ~Stepping() { tl_stepping = prev; }
  } stepping(this);
  int in_a_row = 0;  // re-seatings of this substep
  for (int k = 0; k < nsub_; ++k) {
    const double t_before = d->time;
    if (opts_.recover) {
      saved_qpos_.assign(d->qpos, d->qpos + m->nq);
      saved_qvel_.assign(d->qvel, d->qvel + m->nv);
      saved_act_.assign(d->act, d->act + m->na);
      saved_warm_.assign(d->qacc_warmstart, d->qacc_warmstart + m->nv);
    }
    mj_step1(m, d);
    substep_control();
    mj_step2(m, d);
    if (n_asleep_ > 0) hold_sleepers();
    // A bad velocity or acceleration names its dof (lastinfo); a bad position a qpos index.
    const bool bad_acc = d->warning[mjWARN_BADQACC].number > 0;
    const bool bad_vel = d->warning[mjWARN_BADQVEL].number > 0;
    const int bad_dof = bad_acc   ? d->warning[mjWARN_BADQACC].lastinfo
                        : bad_vel ? d->warning[mjWARN_BADQVEL].lastinfo
                                  : -1;
    const bool bad = d->warning[mjWARN_BADQPOS].number > 0 ||
                     d->warning[mjWARN_BADQVEL].number > 0 || bad_acc ||
                     d->warning[mjWARN_BADCTRL].number;
    const std::string w = take_warnings(d);
    // MuJoCo resets mjData (time 0) before it warns: the time of the event is t_before + dt.
    const double t_bad = t_before + m->opt.timestep;
    const int part = bad_dof >= 0 && bad_dof < m->nv
                         ? body_part(m->dof_bodyid[bad_dof])
                         : -1;
    if (bad && opts_.recover && part >= 0 && !d->warning[mjWARN_BADQPOS].number &&
        in_a_row < kMaxRecoveries) {
      // Back to the substep's start, the offending part at rest where it was; the substep again.
      std::copy(saved_qpos_.begin(), saved_qpos_.end(), d->qpos);
      std::copy(saved_qvel_.begin(), saved_qvel_.end(), d->qvel);
      std::copy(saved_act_.begin(), saved_act_.end(), d->act);
      std::copy(saved_warm_.begin(), saved_warm_.end(), d->qacc_warmstart);
      d->time = t_before;
      std::fill(d->qvel + part_[part].dadr, d->qvel + part_[part].dadr + 6, 0.0);
      mj_forward(m, d);
      ++recoveries_;
      ++in_a_row;
      warnings_.push_back(fmt::format(
          "t={:.3f}: bad {} of {} (dof {}): re-seated at rest where it was", t_bad,
          bad_acc ? "acceleration" : "velocity", parts_.parts[part].name, bad_dof));
      spdlog::warn("sim: {}", warnings_.back());
      --k;
      continue;
    }
    in_a_row = 0;
    if (!w.empty()) {
      const std::string who =
          part >= 0 ? fmt::format(" [dof {}: {}]", bad_dof, parts_.parts[part].name) : "";
      warnings_.push_back(fmt::format("t={:.3f}: {}{}", bad ? t_bad : d->time, w, who));
      spdlog::warn("sim: {}", warnings_.back());
    }
    if (bad) {
      // MuJoCo 2.2 resets mjData (time 0, qpos0) after a bad qpos/qvel/qacc: keep the clock
      // where the simulation broke so the result reports when, not t = 0.
      d->time = t_before + m->opt.timestep;
      unstable_ = true;
      spdlog::error("sim: simulation unstable at t={:.3f}", d->time);
      return StepStatus::Unstable;
    }
  }
  after_period();
  return time_up() ? StepStatus::TimeLimit : StepStatus::Ok;
}

StepStatus World::run_for(double seconds) {
  StepStatus s = StepStatus::Ok;
  const long n = std::lround(seconds / opts_.control_period);
  for (long i = 0; i < n; ++i) {
    s = step();
    if (s == StepStatus::Unstable) break;
  }
  return s;
}

void World::set_part_state(int part, const Pose& world, const Eigen::Vector3d& v) {
  wake(part);  // a teleported part starts awake wherever it lands
  part_[part].quiet = 0;  // and has to show it rests before a period is advanced kinematically
  const Part& p = part_[part];
  const Eigen::Quaterniond q = world.quaternion().normalized();
  mjtNum* qp = d_->qpos + p.qadr;
  qp[0] = world.xyz.x(), qp[1] = world.xyz.y(), qp[2] = world.xyz.z();
  qp[3] = q.w(), qp[4] = q.x(), qp[5] = q.y(), qp[6] = q.z();
  mjtNum* qv = d_->qvel + p.dadr;
  qv[0] = v.x(), qv[1] = v.y(), qv[2] = v.z(), qv[3] = qv[4] = qv[5] = 0;
}

void World::park(int part) {
  set_part_state(part, parts_.parts[part].park_pose, Eigen::Vector3d::Zero());
  part_[part].parked = true;
  for (auto& A : arms_)
    if (A.held == part) A.held = -1, A.blocked = true;
}

void World::debug_park_part(const std::string& name) {
  const int i = parts_.find(name);
  if (i < 0) throw std::out_of_range("no part named " + name);
  park(i);
  part_[i].spawned = false;
  mj_forward(model_.get(), d_.get());
}

void World::debug_set_part_velocity(const std::string& name, const Eigen::Vector3d& v) {
  const int i = parts_.find(name);
  if (i < 0) throw std::out_of_range("no part named " + name);
  wake(i);
  std::copy(v.data(), v.data() + 3, d_->qvel + part_[i].dadr);
}

void World::debug_place_part(const std::string& name, const Pose& world) {
  const int i = parts_.find(name);
  if (i < 0) throw std::out_of_range("no part named " + name);
  set_part_state(i, world, Eigen::Vector3d::Zero());
  part_[i].parked = false;
  part_[i].spawned = true;
  mj_forward(model_.get(), d_.get());
}

bool World::on_tray(int part, int agv, Pose* in_tray) const {
  const Eigen::Vector3d p =
      Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * part_[part].body) - tray_pose(agv).xyz;
  if (std::abs(p.x()) > layout::kTraySizeX / 2 + 0.01 ||
      std::abs(p.y()) > layout::kTraySizeY / 2 + 0.01 || p.z() < -0.02 || p.z() > 0.1)
    return false;
  if (in_tray) {
    Pose w = body_pose(part_[part].body);
    w.xyz = p;
    *in_tray = w;  // trays are world-aligned: only the origin moves
  }
  return true;
}

std::vector<TrayContents> World::tray_contents(int* placed) const {
  std::vector<TrayContents> trays(2);
  int n = 0;
  for (std::size_t i = 0; i < part_.size(); ++i) {
    if (part_[i].parked) continue;
    for (int g = 1; g <= 2; ++g) {
      if (agvs_[g - 1].phase != AgvPhase::AtStation) continue;
      if (on_tray(static_cast<int>(i), g, nullptr)) {
        trays[g - 1].push_back({parts_.parts[i].type, parts_.parts[i].faulty});
        ++n;
      }
    }
  }
  if (placed) *placed = n;
  return trays;
}

std::vector<PartState> World::visible_parts() const {
  std::vector<PartState> out;
  out.reserve(part_.size());
  for (std::size_t i = 0; i < part_.size(); ++i) {
    if (part_[i].parked) continue;
    out.push_back({parts_.parts[i].name, parts_.parts[i].type, body_pose(part_[i].body),
                   parts_.parts[i].faulty, parts_.parts[i].colour});
  }
  return out;
}

void World::after_period() {
  const double t = time();
  bool moved = false;
  // Belt arrivals (the only teleport besides parking and drop regions).
  for (std::size_t i = 0; i < part_.size(); ++i) {
    Part& p = part_[i];
    const PartEntry& e = parts_.parts[i];
    if (!p.spawned && t >= e.spawn_time) {
      set_part_state(static_cast<int>(i), e.spawn_pose,
                     e.from_belt ? Eigen::Vector3d(0, -belt_speed_, 0) : Eigen::Vector3d::Zero());
      p.spawned = true;
      p.parked = false;
      moved = true;
    }
  }
  // Parts past the belt end are removed (parked).
  for (std::size_t i = 0; i < part_.size(); ++i) {
    if (part_[i].parked) continue;
    const mjtNum* x = d_->xpos + 3 * part_[i].body;
    if (x[1] < layout::kBeltYEnd &&
        std::abs(x[0] - layout::kBeltX) < layout::kBeltWidth / 2 + 0.1 &&
        x[2] > layout::kBeltTopZ - 0.1) {
      park(static_cast<int>(i));
      moved = true;
    }
  }
  // Belt carrier wrap (uniform surface: no contact changes).
  if (d_->qpos[belt_qadr_] < -layout::kBeltWrap) {
    d_->qpos[belt_qadr_] += layout::kBeltWrap;
    moved = true;
  }
  // AGVs.
  for (int g = 1; g <= 2; ++g) {
    Agv& G = agvs_[g - 1];
    if (G.phase == AgvPhase::Departing && t - G.phase_start >= layout::kAgvDriveOff) {
      // Off-stage: the tray is cleared (the delivery was recorded at the deliver() call). The
      // locked parts go wherever they are, and so does anything else on the tray (a part
      // resting on another part was not delivered, but it leaves with the tray all the same).
      for (std::size_t i = 0; i < part_.size(); ++i) {
        const int k = static_cast<int>(i);
        if (part_[i].parked) continue;
        const bool locked = std::find(G.locked.begin(), G.locked.end(), k) != G.locked.end();
        if (locked || on_tray(k, g, nullptr)) park(k);
      }
      G.locked.clear();
      G.phase = AgvPhase::Returning;
      G.phase_start = t;
      moved = true;
    } else if (G.phase == AgvPhase::Returning && t - G.phase_start >= layout::kAgvReturn) {
      G.phase = AgvPhase::AtStation;
      G.phase_start = t;
    }
  }
  // Drop regions: a held part of the region's type inside the box is released at the destination.
  for (std::size_t r = 0; r < drops_.size(); ++r) {
    if (drop_done_[r]) continue;
    const orders::DropRegion& reg = drops_[r];
    const int tray = tray_of_frame(reg.frame);
    const Pose frame =
        tray ? tray_pose(tray) : resolve_frame(reg.frame.empty() ? "world" : reg.frame);
    for (auto& A : arms_) {
      if (A.held < 0 || parts_.parts[A.held].type != reg.type) continue;
      const Eigen::Vector3d p =
          Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * part_[A.held].body);
      if (!in_drop_region(reg, frame, p)) continue;
      const int part = A.held;
      A.held = -1;
      A.blocked = true;
      d_->ctrl[A.suction_act] = 0;
      if (!reg.release_in_place)
        set_part_state(part, drop_destination_world(reg, frame), Eigen::Vector3d::Zero());
      drop_done_[r] = true;
      moved = true;
      spdlog::info("sim: t={:.2f} drop region {} moved {}", t, reg.name, parts_.parts[part].name);
      break;
    }
  }
  if (moved) mj_forward(model_.get(), d_.get());
  if (opts_.sleep) update_sleep();
  if (opts_.kinematic) update_quiet();
  // Announcements, blackout, sensors.
  int placed = 0;
  const auto trays = tray_contents(&placed);
  (void)announcer_.tick(t, trays);
  blackout_.update(t, placed);
  if (sensors_) {
    auto reps = sensors_->tick(t, visible_parts(), blackout_.active());
    for (auto& r : reps) reports_.push_back(std::move(r));
  }
}

// ---- sleeping parts ----

int World::contact_filter(const mjModel* m, mjData* d, int g1, int g2) {
  // MuJoCo's own test, which a user filter replaces (engine_collision_driver.c).
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
      !(m->geom_contype[g2] & m->geom_conaffinity[g1]))
    return 1;
  const auto* w = static_cast<const World*>(tl_stepping);
  if (!w || w->n_asleep_ == 0 || w->d_.get() != d) return 0;
  const int p1 = w->geom_part_[g1], p2 = w->geom_part_[g2];
  return (p1 >= 0 && w->part_[p1].asleep) || (p2 >= 0 && w->part_[p2].asleep);
}

void World::hold_sleepers() {
  for (const Part& p : part_) {
    if (!p.asleep) continue;
    std::copy(p.rest_qpos.begin(), p.rest_qpos.end(), d_->qpos + p.qadr);
    std::fill(d_->qvel + p.dadr, d_->qvel + p.dadr + 6, 0.0);
  }
}

void World::wake(int part) {
  Part& p = part_[part];
  p.still = 0;
  if (!p.asleep) return;
  p.asleep = false;
  --n_asleep_;
}

double World::mover_distance(int g, const Eigen::Vector3d& p) const {
  const mjModel* m = model_.get();
  const Eigen::Map<const Eigen::Vector3d> x(d_->geom_xpos + 3 * g);
  const int type = m->geom_type[g];
  if (type == mjGEOM_CAPSULE || type == mjGEOM_CYLINDER) {
    const mjtNum* R = d_->geom_xmat + 9 * g;
    const Eigen::Vector3d axis(R[2], R[5], R[8]);
    const double half = m->geom_size[3 * g + 1];
    const double t = std::clamp((p - x).dot(axis), -half, half);
    return std::max(0.0, (p - (x + t * axis)).norm() - m->geom_size[3 * g]);
  }
  return std::max(0.0, (p - x).norm() - m->geom_rbound[g]);
}

void World::update_sleep() {
  const std::size_t n = part_.size();
  std::vector<char> moving(n, 0), held(n, 0), cand(n, 0);
  for (const Arm& A : arms_)
    if (A.held >= 0) held[static_cast<std::size_t>(A.held)] = 1;
  auto centre = [&](std::size_t i) {
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * part_[i].body));
  };
  std::vector<Eigen::Vector3d> c(n);
  for (std::size_t i = 0; i < n; ++i) {
    c[i] = centre(i);
    Part& p = part_[i];
    if (p.asleep) continue;
    const mjtNum* v = d_->qvel + p.dadr;
    const double lin = mju_norm3(v), ang = mju_norm3(v + 3);
    moving[i] = held[i] || lin > kMoverV || ang > kMoverW;
    p.still = (!held[i] && lin < kStillV && ang < kStillW) ? p.still + 1 : 0;
  }
  auto near = [&](std::size_t i, std::size_t j, double margin) {
    return (c[i] - c[j]).norm() < part_[i].radius + part_[j].radius + margin;
  };
  // Something that moves within the wake margin: an arm, a driving AGV's tray, a moving part.
  auto mover_near = [&](std::size_t i) {
    const double reach = part_[i].radius + kWakeMargin;
    for (const int g : arm_geoms_)
      if (mover_distance(g, c[i]) < reach) return true;
    for (int a = 0; a < 2; ++a)
      if (agvs_[a].phase != AgvPhase::AtStation)
        for (const int g : tray_geoms_[a])
          if (mover_distance(g, c[i]) < reach) return true;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && moving[j] && near(i, j, kWakeMargin)) return true;
    return false;
  };
  // Wake: a mover near, or any awake part almost touching (it may be settling against this one).
  for (std::size_t i = 0; i < n; ++i) {
    if (!part_[i].asleep) continue;
    bool w = mover_near(i);
    for (std::size_t j = 0; j < n && !w; ++j)
      w = j != i && !part_[j].asleep && near(i, j, kTouchMargin);
    if (w) wake(static_cast<int>(i));
  }
  // A part on (or just above) a kit tray never sleeps: the scorer reads its pose to 1 cm and
  // 0.1 rad, and a gear frozen there ended 0.12 rad off where full physics left it within
  // tolerance (final_01 seed 4). Trays hold a few parts; the bins hold the cost.
  auto on_tray = [&](std::size_t i) {
    for (int a = 0; a < 2; ++a)
      for (const int g : tray_geoms_[a])
        if (mover_distance(g, c[i]) < part_[i].radius + kTouchMargin) return true;
    return false;
  };
  // A parked part (a belt arrival still in the staging area, or one gone off the belt end) never
  // sleeps either: with the staged pulleys of orders/belt_pulley.yaml asleep the run scored 0
  // instead of full physics' 3 on every seed (the first belt pulley was reached 0.5 s late and
  // the arm's link struck it); with them awake it is full physics' run to the cost. Why a
  // staged sleeper changes the arrival is not understood yet (docs/physics.md).
  // Sleep: at rest long enough, nothing moving near, and every awake part almost touching it
  // falls asleep with it (a group sleeps at once, or not at all: no sleeper beside an awake
  // neighbour that would wake it the next period).
  for (std::size_t i = 0; i < n; ++i)
    cand[i] = !part_[i].asleep && !held[i] && part_[i].still >= kSleepAfter && !mover_near(i) &&
              !on_tray(i) && !part_[i].parked;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!cand[i]) continue;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && !cand[j] && !part_[j].asleep && near(i, j, kTouchMargin)) {
          cand[i] = 0;
          changed = true;
          break;
        }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!cand[i]) continue;
    Part& p = part_[i];
    std::copy(d_->qpos + p.qadr, d_->qpos + p.qadr + 7, p.rest_qpos.begin());
    std::fill(d_->qvel + p.dadr, d_->qvel + p.dadr + 6, 0.0);
    p.asleep = true;
    ++n_asleep_;
  }
}

int World::asleep_count() const { return n_asleep_; }

// ---- kinematic periods ----

void World::update_quiet() {
  for (const Arm& A : arms_)
    if (A.held >= 0) part_[static_cast<std::size_t>(A.held)].quiet = 0;  // it moves with its cup
  for (std::size_t i = 0; i < part_.size(); ++i) {
    Part& p = part_[i];
    if (p.asleep) continue;
    const mjtNum* v = d_->qvel + p.dadr;
    const bool held = arms_[0].held == static_cast<int>(i) || arms_[1].held == static_cast<int>(i);
    p.quiet = (!held && mju_norm3(v) < kStillV && mju_norm3(v + 3) < kStillW) ? p.quiet + 1 : 0;
  }
}

bool World::quiet_period() const {
  for (const Agv& G : agvs_)
    if (G.phase != AgvPhase::AtStation) return false;
  std::array<bool, 2> moving{false, false};
  for (int a = 0; a < 2; ++a) {
    const Arm& A = arms_[a];
    // The grip is physics' to decide: engaging, letting go, a slip drawn, a part losing contact.
    if (A.suction && !A.blocked && A.held < 0) return false;
    if (A.held >= 0 && (!A.suction || A.blocked || A.lost_since || A.slip_after))
      return false;
    if (A.kinematic) {
      moving[a] = true;  // its reference may jump it by the tracking error: checked as moving
      continue;
    }
    bool ref_moves = false;
    for (int j = 0; j < 7; ++j) ref_moves = ref_moves || A.qd_ref[j] != 0.0 || A.qdd_ref[j] != 0.0;
    if (ref_moves) return false;  // a motion physics decides (an approach, a place)
    for (int j = 0; j < 7; ++j)
      if (std::abs(d_->qvel[A.dadr[j]]) > kArmStill) return false;
  }
  const std::size_t n = part_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Part& p = part_[i];
    const int k = static_cast<int>(i);
    if (p.parked || p.asleep || arms_[0].held == k || arms_[1].held == k) continue;
    if (p.quiet < kQuietAfter) return false;
  }
  // Nothing a moving arm or the part it carries could touch within the period: part geoms by
  // their bounding spheres (tighter than the part's, which is about its bottom centre).
  auto geom_c = [this](int g) {
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d_->geom_xpos + 3 * g));
  };
  const double* rbound = model_->geom_rbound;
  for (int a = 0; a < 2; ++a) {
    if (!moving[a]) continue;
    const int carried = arms_[a].held;
    for (std::size_t i = 0; i < n; ++i) {
      const Part& p = part_[i];
      if (p.parked || static_cast<int>(i) == carried) continue;
      for (const int pg : p.geoms) {
        const Eigen::Vector3d c = geom_c(pg);
        const double reach = rbound[pg] + kQuietMargin;
        for (const int g : arm_geoms_of_[a])
          if (mover_distance(g, c) < reach) return false;
        if (carried < 0) continue;
        for (const int cg : part_[carried].geoms)
          if ((geom_c(cg) - c).norm() < reach + rbound[cg]) return false;
      }
    }
  }
  return true;
}

void World::kinematic_period() {
  const mjModel* m = model_.get();
  mjData* d = d_.get();
  const double period = opts_.control_period;
  auto body_iso = [d](int body) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
    T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
    return T;
  };
  auto part_iso = [d](const Part& p) {
    const mjtNum* q = d->qpos + p.qadr;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
    T.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    return T;
  };
  // Where each held part sits in its cup's frame, from the current positions: after a substep's
  // integration the body poses lag qpos; after a kinematic period (and after_period, which
  // forwards whatever it moves) they are current.
  if (!kinematic_last_) mj_kinematics(m, d);
  std::array<Eigen::Isometry3d, 2> cup_T_part{};
  for (int a = 0; a < 2; ++a)
    if (arms_[a].held >= 0)
      cup_T_part[a] = body_iso(arms_[a].cup_body).inverse() * part_iso(part_[arms_[a].held]);
  for (int k = 0; k < nsub_; ++k) d->time += m->opt.timestep;  // as the substeps would
  for (int a = 0; a < 2; ++a) {
    const Arm& A = arms_[a];
    const double tau = d->time - A.ref_time;
    for (int j = 0; j < 7; ++j) {
      if (A.kinematic) {
        d->qpos[A.qadr[j]] = A.q_ref[j] + A.qd_ref[j] * tau + 0.5 * A.qdd_ref[j] * tau * tau;
        d->qvel[A.dadr[j]] = A.qd_ref[j] + A.qdd_ref[j] * tau;
      } else {
        d->qvel[A.dadr[j]] = 0.0;  // at rest (quiet_period): it stays where it is
      }
    }
  }
  d->qpos[belt_qadr_] += d->qvel[belt_dadr_] * period;  // the carrier runs on, empty
  mj_kinematics(m, d);
  for (int a = 0; a < 2; ++a) {
    if (arms_[a].held < 0) continue;
    const Part& p = part_[arms_[a].held];
    const Eigen::Isometry3d before = part_iso(p);
    const Eigen::Isometry3d after = body_iso(arms_[a].cup_body) * cup_T_part[a];
    const Eigen::Quaterniond q0(before.linear()), q1(after.linear());
    mjtNum* qp = d->qpos + p.qadr;
    qp[0] = after.translation().x(), qp[1] = after.translation().y(),
    qp[2] = after.translation().z();
    qp[3] = q1.w(), qp[4] = q1.x(), qp[5] = q1.y(), qp[6] = q1.z();
    // The cup's velocity, so that physics takes over where the motion is (linear in the world
    // frame, angular in the body frame: MuJoCo's free joint).
    mjtNum* qv = d->qvel + p.dadr;
    const Eigen::Vector3d v = (after.translation() - before.translation()) / period;
    const mjtNum qa[4] = {q1.w(), q1.x(), q1.y(), q1.z()}, qb[4] = {q0.w(), q0.x(), q0.y(), q0.z()};
    mjtNum w[3];
    mju_subQuat(w, qa, qb);
    qv[0] = v.x(), qv[1] = v.y(), qv[2] = v.z();
    qv[3] = w[0] / period, qv[4] = w[1] / period, qv[5] = w[2] / period;
  }
  mj_kinematics(m, d);
  d->ncon = 0;  // no contact is computed in a kinematic period
}

int World::body_part(int body) const {
  for (std::size_t i = 0; i < part_.size(); ++i)
    if (part_[i].body == body) return static_cast<int>(i);
  return -1;
}

bool World::asleep(const std::string& name) const {
  const int i = parts_.find(name);
  if (i < 0) throw std::out_of_range("no part named " + name);
  return part_[static_cast<std::size_t>(i)].asleep;
}

std::vector<SensorReport> World::take_sensor_reports() {
  std::vector<SensorReport> out;
  out.swap(reports_);
  return out;
}

GroundTruth World::ground_truth() const {
  GroundTruth g;
  g.parts = visible_parts();
  g.deliveries = deliveries_;
  for (int a = 0; a < 2; ++a)
    if (arms_[a].held >= 0) g.held[a] = parts_.parts[arms_[a].held].name;
  return g;
}

Pose World::part_pose(const std::string& name) const {
  const int i = parts_.find(name);
  if (i < 0) throw std::out_of_range("no part named " + name);
  return body_pose(part_[i].body);
}

}  // namespace raekit::sim
