#include "raekit/exec/platform.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "raekit/common/pose.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/sensors.hpp"

namespace raekit::exec {

namespace L = sim::layout;
using acting::Command;
using acting::CommandId;
using acting::CommandState;
using acting::CommandStatus;
using motion::ArmConfig;

namespace {

/// s a motion that starts with its arm's links touching something may go on touching it (it
/// moves away from where an unexpected contact stopped the last motion; without this, every
/// motion after such a stop failed at once and the arm never moved again: ARIAC qual_b_1, a
/// receiver's link4 against the pulley it was to take).
constexpr double kLeaveContact = 1.0;

/// A bad argument: start() turns it into a failed status.
struct BadArgs : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Argument `i` of `c` against its spec (the arity is checked before).
void check_arg(const Command& c, std::size_t i, const ArgSpec& a) {
  const auto& v = c.args[i];
  switch (a.type) {
    case ArgType::arm:
    case ArgType::agv:
      if (!v.is_int() || v.as_int() < 1 || v.as_int() > 2)
        throw BadArgs(fmt::format("{}: {} must be an integer 1..2, got '{}'", c.name, a.name,
                                  v.to_string()));
      return;
    case ArgType::number:
      if (!v.is_int() && !v.is_double())
        throw BadArgs(
            fmt::format("{}: {} must be a number, got '{}'", c.name, a.name, v.to_string()));
      if (!std::isfinite(v.as_double()))
        throw BadArgs(fmt::format("{}: {} is not finite", c.name, a.name));
      return;
    case ArgType::flag:
      if (!v.is_int() || (v.as_int() != 0 && v.as_int() != 1))
        throw BadArgs(
            fmt::format("{}: {} must be 0 or 1, got '{}'", c.name, a.name, v.to_string()));
      return;
    case ArgType::name:
      if (!v.is_string()) throw BadArgs(fmt::format("{}: {} must be a name", c.name, a.name));
      return;
  }
}

ArmConfig to_config(const sim::ArmVector& v) {
  ArmConfig q;
  for (int j = 0; j < 7; ++j) q[j] = v[j];
  return q;
}

sim::ArmVector to_vector(const ArmConfig& q) {
  sim::ArmVector v{};
  for (int j = 0; j < 7; ++j) v[j] = q[j];
  return v;
}

}  // namespace

ArmConfig measured_config(const sim::World& world, int arm) {
  return to_config(world.arm_state(arm).q);
}

motion::PlannerOptions PlatformOptions::default_planner() {
  motion::PlannerOptions p;
  p.planner = "RRTConnect";
  // The search is bounded by max_iterations (deterministic); the clock is a safety cap only,
  // far above what the iterations take (about 1 ms each in clutter on this machine, loaded).
  p.time_limit = 30.0;
  p.deterministic = true;
  return p;
}

void PlatformOptions::validate() const {
  planner.validate();
  limits.validate();
  transit_limits.validate();
  carry_limits.validate();
  cartesian.validate();
  auto pos = [](double v, const char* n) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(fmt::format("PlatformOptions: {} must be > 0", n));
  };
  pos(cartesian_scale, "cartesian_scale");
  pos(grasp_scale, "grasp_scale");
  pos(tcp_error, "tcp_error");
  pos(joint_error, "joint_error");
  pos(error_duration, "error_duration");
  pos(timeout_factor, "timeout_factor");
  pos(arm_margin, "arm_margin");
  pos(stop_margin, "stop_margin");
  pos(proximity_lookahead, "proximity_lookahead");
  pos(conflict_sample, "conflict_sample");
  pos(suction_settle, "suction_settle");
  pos(sense_timeout, "sense_timeout");
  pos(deliver_timeout, "deliver_timeout");
  if (!(timeout_extra >= 0)) throw std::invalid_argument("PlatformOptions: timeout_extra < 0");
  if (!(held_half_extents.array() > 0).all())
    throw std::invalid_argument("PlatformOptions: held_half_extents must be > 0");
}

struct CellPlatform::Process {
  CommandId id = 0;
  Command cmd;
  const CommandDef* def = nullptr;  ///< its row of the table (none: failed at start)
  CommandStatus st;
  double t0 = 0, t_end = 0;
  int arm = -1, agv = 0;
  // motions
  motion::Trajectory traj;
  bool approach = false;  ///< stops at the first cup contact (or grip)
  /// Puts a held part down (descend_to): where it ends up is the contact's to decide. With
  /// `approach`, the motions a kinematic World (sim::WorldOptions::kinematic) never follows
  /// kinematically; every other one is planned to its end (sim::World::set_arm_kinematic).
  bool places = false;
  /// A hand-over motion (move_tool, advance, withdraw): its clearance to the other arm counts
  /// the arms' links, not their cups or the held parts' bounding spheres, since it is meant to
  /// bring a cup to the other arm's part (or take it away from there).
  bool meet = false;
  double timeout = 0;
  double travel = 0;
  /// The arm's links touched something when the motion started (the last one stopped on an
  /// unexpected contact): contacts are allowed until they first clear or kLeaveContact passes,
  /// so that the arm can move away from where it was stopped.
  double leave_contact_until = -1;
  ArmConfig last_ref = ArmConfig::Zero();
  double error_since = -1;
  // suction, wait, sense, deliver
  bool suction_on = false;
  double seconds = 0;
  std::string camera;
  bool agv_left = false;
};

namespace {
motion::CollisionOptions collision_options(const PlatformOptions& o) {
  motion::CollisionOptions co;
  co.static_bodies = o.static_bodies;
  return co;
}
}  // namespace

std::shared_ptr<const motion::CollisionModel> collision_model_for(const mjModel* model,
                                                                  const PlatformOptions& options) {
  if (!model) throw std::invalid_argument("collision_model_for: null model");
  const sim::DataPtr d = sim::make_data(model);
  return std::make_shared<const motion::CollisionModel>(model, d.get(),
                                                        collision_options(options));
}

CellPlatform::CellPlatform(sim::World& world, PlatformOptions options)
    : CellPlatform(world, options,
                   std::make_shared<const motion::CollisionModel>(
                       world.model(), world.data(), collision_options(options))) {}

CellPlatform::CellPlatform(sim::World& world, PlatformOptions options,
                           std::shared_ptr<const motion::CollisionModel> collision)
    : world_(world),
      opts_((options.validate(), std::move(options))),
      collision_(std::move(collision)),
      geoms_(world.model()) {
  if (!collision_) throw std::invalid_argument("CellPlatform: null collision model");
  planner_ = std::make_unique<motion::MotionPlanner>(collision_, opts_.planner);
  for (int arm = 0; arm < 2; ++arm) hold_[arm] = measured_config(world_, arm);
  last_clearance_ = arm_clearance(hold_[0], hold_[1]);
}

CellPlatform::~CellPlatform() = default;

std::uint32_t CellPlatform::next_seed() {
  const std::uint64_t z = sim::mix_seed(opts_.seed, query_counter_++);
  const auto s = static_cast<std::uint32_t>((z ^ (z >> 32)) & 0xffffffffULL);
  return s == 0 ? 1u : s;
}

CommandId CellPlatform::add_failed(const Command& c, std::string reason) {
  auto p = std::make_unique<Process>();
  p->id = next_id_++;
  p->cmd = c;
  p->t0 = p->t_end = world_.time();
  p->st.state = CommandState::failed;
  p->st.reason = std::move(reason);
  p->st.cost = kFailurePenalty;
  const CommandId id = p->id;
  procs_[id] = std::move(p);
  return id;
}

bool CellPlatform::arm_busy(int arm) const { return arm_cmd_.at(arm) != 0; }

int CellPlatform::running() const {
  int n = 0;
  for (const auto& [id, p] : procs_) n += p->st.state == CommandState::running;
  return n;
}

void CellPlatform::hold(int arm, const ArmConfig& q) {
  hold_[arm] = q;
  world_.set_arm_kinematic(arm, false);
  const sim::ArmVector z{};
  world_.set_arm_reference(arm, to_vector(q), z, z);
}

motion::WorldCollisionState CellPlatform::collision_state(int arm) const {
  motion::WorldCollisionState w;
  const int other = 1 - arm;
  // The other arm where its committed motion ends (or where it holds).
  w.other_arm = hold_[other];
  if (arm_cmd_[other] != 0) {
    const auto& p = *procs_.at(arm_cmd_[other]);
    w.other_arm = p.traj.sample(p.traj.duration()).q;
  }
  const Eigen::Vector3d h = opts_.held_half_extents;
  const motion::HeldObject box{motion::Shape::box(h),
                               Eigen::Isometry3d(Eigen::Translation3d(0, 0, h.z()))};
  if (world_.gripping(arm)) w.held = box;
  if (world_.gripping(other)) w.other_held = box;
  return w;
}

double CellPlatform::arm_clearance(const ArmConfig& q0, const ArmConfig& q1,
                                  bool whole) const {
  // The sphere bounds the held box the planner checks (collision_state): a start that this
  // clearance lets through is never "start in collision: armN_held x armM_held" for the planner.
  const Eigen::Vector3d h = opts_.held_half_extents;
  const double r = h.norm();
  std::array<HeldSphere, 2> held{};
  for (int arm = 0; arm < 2 && whole; ++arm)
    if (world_.gripping(arm)) held[arm] = {h.z(), r};
  return geoms_.clearance(q0, q1, held, whole);
}

double CellPlatform::clearance_to(int arm, const ArmConfig& q, const std::vector<ArmConfig>& other,
                                  bool whole) const {
  double c = std::numeric_limits<double>::infinity();
  for (const auto& o : other)
    c = std::min(c, arm == 0 ? arm_clearance(q, o, whole) : arm_clearance(o, q, whole));
  return c;
}

std::vector<ArmConfig> CellPlatform::committed(int arm) const {
  std::vector<ArmConfig> out;
  if (arm_cmd_[arm] == 0) {
    out.push_back(hold_[arm]);
    return out;
  }
  const auto& p = *procs_.at(arm_cmd_[arm]);
  const double now = world_.time() - p.t0, T = p.traj.duration();
  for (double t = std::max(0.0, now); t < T; t += opts_.conflict_sample)
    out.push_back(p.traj.sample(t).q);
  out.push_back(p.traj.sample(T).q);
  return out;
}

std::optional<std::string> CellPlatform::check_conflict(int arm, const motion::Trajectory& traj,
                                                        bool whole) const {
  const auto other = committed(1 - arm);
  double worst = std::numeric_limits<double>::infinity(), at_start = worst;
  const double T = traj.duration();
  for (double t = 0;; t += opts_.conflict_sample) {
    const double c = clearance_to(arm, traj.sample(std::min(t, T)).q, other, whole);
    worst = std::min(worst, c);
    if (t == 0) at_start = c;
    if (t >= T) break;
  }
  // Arms already closer than the margin (a part gripped next to the other arm adds its held
  // part to the clearance; the proximity monitor stopped an arm) may still move apart: a motion
  // that never comes closer than where it starts is let through, or both arms would refuse
  // every way out, each because of the other.
  if (worst < opts_.arm_margin && worst < at_start - 1e-9)
    return fmt::format(
        "arm conflict: the motion passes {:.3f} m from the other arm's committed "
        "motion (margin {:.3f} m)",
        worst, opts_.arm_margin);
  return std::nullopt;
}

const motion::TrajectoryLimits& CellPlatform::transit_limits(int arm) const {
  return world_.gripping(arm) ? opts_.carry_limits : opts_.transit_limits;
}

void CellPlatform::start_arm_motion(Process& p, motion::Trajectory traj) {
  p.traj = std::move(traj);
  if (geoms_.contacts(world_.data(), p.arm).links > 0)
    p.leave_contact_until = world_.time() + kLeaveContact;
  p.timeout = p.traj.duration() * opts_.timeout_factor + opts_.timeout_extra;
  p.last_ref = p.traj.waypoints().front();
  arm_cmd_[p.arm] = p.id;
  world_.set_arm_kinematic(p.arm, !p.approach && !p.places);
  const auto s = p.traj.sample(0);
  world_.set_arm_reference(p.arm, to_vector(s.q), to_vector(s.qd), to_vector(s.qdd));
}

std::optional<std::string> CellPlatform::plan_transit(Process& p, const ArmConfig& goal_in,
                                                      const Eigen::Isometry3d* tcp) {
  const int arm = p.arm;
  const ArmConfig start = hold_[arm];
  const auto world = collision_state(arm);
  const auto& kin = collision_->kinematics(arm);
  std::vector<ArmConfig> goals;
  if (tcp) {
    // Over the belt the elbow stays up: an elbow-down forearm passes a few cm over the belt, and
    // the parts riding by ran into it while the cup waited for its part (ARIAC
    // example_custom_config: arm2's link3 hit a pulley, was pushed into a configuration in
    // self-collision and never moved again).
    motion::IkOptions io;
    io.prefer_elbow_up = tcp->translation().x() > L::kBeltX - L::kBeltWidth / 2;
    const auto ik = kin.solve_ik(*tcp, start, io);
    if (!ik.ok()) return fmt::format("unreachable: IK {}", motion::to_string(ik.status));
    for (const auto& g : ik.solutions)
      if (planner_->is_valid(arm, g, world)) goals.push_back(g);
    if (goals.empty())
      return fmt::format("unreachable: all {} IK solutions in collision", ik.solutions.size());
  } else {
    if (!kin.limits().contains(goal_in))
      return std::string("unreachable: goal out of joint limits");
    const auto rep = collision_->check(arm, goal_in, world);
    if (rep.collision)
      return fmt::format("no plan: the goal is in collision ({} - {})", rep.first, rep.second);
    goals.push_back(goal_in);
  }
  // Goals too close to where the other arm is committed to be are refused before planning
  // (unless no closer than the start: arms within the margin may still move apart, see
  // check_conflict).
  {
    const auto other = committed(1 - arm);
    const double at_start = clearance_to(arm, start, other, !p.meet);
    std::vector<ArmConfig> kept;
    double worst = std::numeric_limits<double>::infinity();
    for (const auto& g : goals) {
      const double c = clearance_to(arm, g, other, !p.meet);
      worst = std::min(worst, c);
      if (c >= opts_.arm_margin || c >= at_start) kept.push_back(g);
    }
    if (kept.empty())
      return fmt::format(
          "arm conflict: the goal is {:.3f} m from the other arm's committed "
          "motion (margin {:.3f} m)",
          worst, opts_.arm_margin);
    goals = std::move(kept);
  }
  std::string last = "no plan";
  const int max_goals = 4;
  for (int k = 0; k < std::min<int>(max_goals, static_cast<int>(goals.size())); ++k) {
    motion::PlannerOptions po = opts_.planner;
    po.seed = next_seed();
    motion::PlanRequest req;
    req.arm = arm;
    // The measured start may overshoot a joint limit by tracking error (e.g. a rail commanded to
    // exactly its end stop): pull it back inside when the overshoot is small.
    req.start = start;
    {
      const auto& lim = collision_->kinematics(arm).limits();
      for (int j = 0; j < motion::kDof; ++j) {
        if (req.start[j] < lim.lower[j] && req.start[j] > lim.lower[j] - 0.02)
          req.start[j] = lim.lower[j];
        if (req.start[j] > lim.upper[j] && req.start[j] < lim.upper[j] + 0.02)
          req.start[j] = lim.upper[j];
      }
    }
    req.goal = goals[k];
    req.world = world;
    const auto t0 = std::chrono::steady_clock::now();
    const auto res = planner_->plan(req, po);
    planning_time_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++queries_;
    if (res.status == motion::PlanStatus::Timeout) ++cap_hits_;
    if (!res.ok()) {
      last = fmt::format("no plan: {}{}{}", motion::to_string(res.status),
                         res.status == motion::PlanStatus::Timeout ? " (planning cap hit)" : "",
                         res.message.empty() ? "" : ": " + res.message);
      if (res.status == motion::PlanStatus::InvalidStart) break;
      continue;
    }
    auto traj = motion::Trajectory::stop_at_waypoints(res.path, transit_limits(arm));
    if (auto c = check_conflict(arm, traj, !p.meet)) {
      last = *c;
      continue;
    }
    start_arm_motion(p, std::move(traj));
    return std::nullopt;
  }
  return last;
}

// ---- the command table ----

namespace {

using Fail = std::optional<std::string>;  // why a command failed at start (nullopt: it runs)

}  // namespace

/// A row of the command table: the command's spec and its handlers. start() checks the
/// arguments against the spec (and that a motion's arm is free) before `start`; update() calls
/// `update` once per period while the command runs; cancel() calls `cancel`, then fails it.
struct CellPlatform::CommandDef {
  CommandSpec spec;
  /// Starts the command: nullopt when it runs, else why it failed. Throws BadArgs for values
  /// out of range.
  Fail (*start)(CellPlatform&, Process&);
  void (*update)(CellPlatform&, Process&);
  void (*cancel)(CellPlatform&, Process&) = nullptr;  ///< before "cancelled" (none: nothing)
  /// The sensor reports of the last step, while the command runs (none: ignored).
  void (*reports)(CellPlatform&, Process&, const std::vector<sim::SensorReport>&) = nullptr;
};

namespace {

/// Argument i as a number (checked against the spec before any handler runs).
double num(const CellPlatform::Process& p, std::size_t i) { return p.cmd.args[i].as_double(); }

double positive_dz(const CellPlatform::Process& p) {
  const double dz = num(p, 1);
  if (!(dz > 0))
    throw BadArgs(fmt::format("{}: {} must be > 0", p.cmd.name, p.def->spec.args[1].name));
  return dz;
}

}  // namespace

// Adding a command: a row here, and its name constant and typed builder in exec/commands.hpp
// (docs/commands.md, "The command table").
const std::vector<CellPlatform::CommandDef>& CellPlatform::commands() {
  using A = ArgType;
  const ArgSpec arm{"arm", A::arm};
  constexpr auto track = [](CellPlatform& s, Process& p) { s.step_motion(p); };
  constexpr auto stop_arm = [](CellPlatform& s, Process& p) {
    s.hold(p.arm, measured_config(s.world_, p.arm));
  };
  static const std::vector<CommandDef> table = {
      {.spec = {.name = cmd::kMoveAbove,
                .args = {arm, {"x", A::number}, {"y", A::number}, {"z", A::number},
                         {"yaw", A::number}},
                .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         const Eigen::Vector3d xyz(num(p, 1), num(p, 2), num(p, 3));
         const auto tcp = motion::top_down_tcp_pose(xyz, num(p, 4));
         return s.plan_transit(p, ArmConfig::Zero(), &tcp);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kMoveHome, .args = {arm}, .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         const auto& kin = s.collision_->kinematics(p.arm);
         ArmConfig goal = kin.home();
         // Home where the rail is, pulled inside its range: a held (measured) rail at its end
         // stop can overshoot it, and a goal out of limits failed every move_home there.
         goal[0] = std::clamp(s.hold_[p.arm][0], kin.limits().lower[0], kin.limits().upper[0]);
         return s.plan_transit(p, goal, nullptr);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kRail, .args = {arm, {"y", A::number}}, .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         const double y = num(p, 1);
         if (std::abs(y) > L::kRailTravel)
           throw BadArgs(fmt::format("rail: y = {} outside +-{}", y, L::kRailTravel));
         ArmConfig goal = s.hold_[p.arm];
         goal[0] = y;
         return s.plan_transit(p, goal, nullptr);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kApproach, .args = {arm, {"dz", A::number}}, .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         const double dz = positive_dz(p);
         p.approach = true;
         return s.start_line(p, s.tcp_z(p.arm) - dz, s.opts_.grasp_scale);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kDescendTo, .args = {arm, {"z", A::number}}, .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         p.places = true;
         return s.start_line(p, num(p, 1), s.opts_.cartesian_scale);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kRetreat, .args = {arm, {"dz", A::number}}, .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         const double dz = positive_dz(p);
         return s.start_line(p, s.tcp_z(p.arm) + dz, s.opts_.grasp_scale);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kMoveTool,
                .args = {arm, {"x", A::number}, {"y", A::number}, {"z", A::number},
                         {"roll", A::number}, {"pitch", A::number}, {"yaw", A::number}},
                .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         Pose tcp;
         tcp.xyz = Eigen::Vector3d(num(p, 1), num(p, 2), num(p, 3));
         tcp.rpy = Eigen::Vector3d(num(p, 4), num(p, 5), num(p, 6));
         p.meet = true;
         const Eigen::Isometry3d goal = tcp.isometry();
         return s.plan_transit(p, ArmConfig::Zero(), &goal);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kAdvance, .args = {arm, {"d", A::number}}, .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         const double d = positive_dz(p);
         p.approach = true;
         p.meet = true;
         return s.start_axis_line(p, d, s.opts_.grasp_scale);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kWithdraw, .args = {arm, {"d", A::number}}, .motion = true},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         const double d = positive_dz(p);
         p.meet = true;
         return s.start_axis_line(p, -d, s.opts_.grasp_scale);
       },
       .update = track,
       .cancel = stop_arm},
      {.spec = {.name = cmd::kSuction, .args = {arm, {"on", A::flag}}},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         p.suction_on = p.cmd.args[1].as_int() == 1;
         s.world_.set_suction(p.arm, p.suction_on);
         return std::nullopt;
       },
       .update =
           [](CellPlatform& s, Process& p) {
             if (s.elapsed(p) < s.opts_.suction_settle - 1e-9) return;
             const bool g = s.world_.gripping(p.arm);
             p.st.result = {g ? 1 : 0, g ? "gripping" : "empty"};
             s.finish(p, true);
           }},
      {.spec = {.name = cmd::kDeliver, .args = {{"agv", A::agv}}},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         p.agv = static_cast<int>(p.cmd.args[0].as_int());
         if (s.world_.agv_phase(p.agv) != sim::AgvPhase::AtStation || !s.world_.deliver(p.agv))
           return fmt::format("deliver: AGV {} is not at its station", p.agv);
         return std::nullopt;
       },
       .update =
           [](CellPlatform& s, Process& p) {
             const auto phase = s.world_.agv_phase(p.agv);
             if (phase != sim::AgvPhase::AtStation) p.agv_left = true;
             if (p.agv_left && phase == sim::AgvPhase::AtStation)
               s.finish(p, true);
             else if (s.elapsed(p) > s.opts_.deliver_timeout)
               s.finish(p, false, "timeout: the AGV did not return");
           }},
      {.spec = {.name = cmd::kSense, .args = {{"camera", A::name}}},
       .start = [](CellPlatform& s, Process& p) -> Fail {
         p.camera = p.cmd.args[0].as_string();
         const bool known = mj_name2id(s.world_.model(), mjOBJ_BODY, p.camera.c_str()) >= 0 &&
                            (p.camera.rfind("logical_camera", 0) == 0 ||
                             p.camera.rfind("quality_control_sensor", 0) == 0);
         if (!known) throw BadArgs(fmt::format("sense: unknown camera '{}'", p.camera));
         return std::nullopt;
       },
       .update =
           [](CellPlatform& s, Process& p) {
             if (s.elapsed(p) > s.opts_.sense_timeout)
               s.finish(p, false,
                        fmt::format("no report within {} s (sensor blackout?)",
                                    s.opts_.sense_timeout));
           },
       .reports =
           [](CellPlatform& s, Process& p, const std::vector<sim::SensorReport>& reports) {
             for (const auto& r : reports) {
               if (r.sensor != p.camera) continue;
               p.st.result = {static_cast<std::int64_t>(r.detections.size())};
               s.finish(p, true);
               return;
             }
           }},
      {.spec = {.name = cmd::kWait, .args = {{"seconds", A::number}}},
       .start = [](CellPlatform&, Process& p) -> Fail {
         p.seconds = num(p, 0);
         if (p.seconds < 0) throw BadArgs("wait: seconds must be >= 0");
         return std::nullopt;
       },
       .update =
           [](CellPlatform& s, Process& p) {
             if (s.elapsed(p) >= p.seconds - 1e-9) s.finish(p, true);
           }},
  };
  return table;
}

int CommandSpec::arm_arg() const {
  for (std::size_t i = 0; i < args.size(); ++i)
    if (args[i].type == ArgType::arm) return static_cast<int>(i);
  return -1;
}

const std::vector<CommandSpec>& command_specs() {
  static const std::vector<CommandSpec> specs = [&table = CellPlatform::commands()] {
    std::vector<CommandSpec> v;
    for (const auto& row : table) v.push_back(row.spec);
    return v;
  }();
  return specs;
}

const CommandSpec* find_command(std::string_view name) {
  for (const auto& s : command_specs())
    if (s.name == name) return &s;
  return nullptr;
}

int command_arm(const Command& c) {
  const CommandSpec* s = find_command(c.name);
  const int i = s ? s->arm_arg() : -1;
  if (i < 0 || c.args.size() <= static_cast<std::size_t>(i) || !c.args[i].is_int()) return 0;
  const auto a = c.args[i].as_int();
  return a == 1 || a == 2 ? static_cast<int>(a) : 0;
}

std::optional<std::string> CellPlatform::start_line(Process& p, double z, double scale) {
  Eigen::Isometry3d goal = collision_->kinematics(p.arm).tcp_pose(hold_[p.arm]);
  goal.translation().z() = z;
  return start_line(p, goal, scale);
}

std::optional<std::string> CellPlatform::start_axis_line(Process& p, double d, double scale) {
  Eigen::Isometry3d goal = collision_->kinematics(p.arm).tcp_pose(hold_[p.arm]);
  goal.translation() += d * goal.linear().col(2);  // the cup's axis (TCP z, out of the cup)
  return start_line(p, goal, scale);
}

std::optional<std::string> CellPlatform::start_line(Process& p, const Eigen::Isometry3d& goal,
                                                    double scale) {
  const ArmConfig start = hold_[p.arm];
  const auto& kin = collision_->kinematics(p.arm);
  const auto line = motion::cartesian_line(kin, start, goal, opts_.cartesian);
  if (!line.ok())
    return fmt::format("unreachable: Cartesian line {} at {:.0f}%{}",
                       motion::to_string(line.status), 100 * line.fraction,
                       line.message.empty() ? "" : ": " + line.message);
  auto path = line.path;
  if (path.size() < 2) path.push_back(path.back());
  auto traj = motion::Trajectory::along_path(path, opts_.limits.scaled(scale));
  if (auto c = check_conflict(p.arm, traj, !p.meet)) return c;
  start_arm_motion(p, std::move(traj));
  return std::nullopt;
}

double CellPlatform::tcp_z(int arm) const {
  return collision_->kinematics(arm).tcp_pose(hold_[arm]).translation().z();
}

double CellPlatform::elapsed(const Process& p) const { return world_.time() - p.t0; }

CommandId CellPlatform::start(const Command& c) {
  auto p = std::make_unique<Process>();
  p->cmd = c;
  p->t0 = world_.time();
  try {
    p->id = next_id_;  // arm_cmd_ refers to it once the motion starts
    const auto& table = commands();
    const auto row = std::find_if(table.begin(), table.end(),
                                  [&](const CommandDef& d) { return d.spec.name == c.name; });
    if (row == table.end()) throw BadArgs(fmt::format("unknown command '{}'", c.name));
    const CommandSpec& spec = row->spec;
    if (c.args.size() != spec.args.size())
      throw BadArgs(fmt::format("{} takes {} argument(s), got {}", c.name, spec.args.size(),
                                c.args.size()));
    for (std::size_t i = 0; i < c.args.size(); ++i) {
      check_arg(c, i, spec.args[i]);
      if (spec.args[i].type != ArgType::arm) continue;
      p->arm = static_cast<int>(c.args[i].as_int()) - 1;
      if (spec.motion && arm_cmd_[p->arm] != 0)
        throw BadArgs(fmt::format("{}: arm {} is busy with command {}", c.name, p->arm + 1,
                                  arm_cmd_[p->arm]));
    }
    p->def = &*row;
    if (const auto fail = row->start(*this, *p)) {
      if (p->arm >= 0 && arm_cmd_[p->arm] == p->id) arm_cmd_[p->arm] = 0;
      next_id_ = p->id;  // add_failed takes the same id
      return add_failed(c, fmt::format("{}: {}", c.to_string(), *fail));
    }
  } catch (const BadArgs& e) {
    return add_failed(c, fmt::format("bad arguments: {}", e.what()));
  } catch (const std::exception& e) {  // defensive: never crash the caller
    if (p->arm >= 0 && arm_cmd_[p->arm] == p->id) {
      arm_cmd_[p->arm] = 0;
      hold(p->arm, hold_[p->arm]);
    }
    next_id_ = p->id ? p->id : next_id_;
    return add_failed(c, fmt::format("{}: error: {}", c.to_string(), e.what()));
  }
  p->id = next_id_++;
  const CommandId id = p->id;
  procs_[id] = std::move(p);
  return id;
}

CommandStatus CellPlatform::status(CommandId id) {
  const auto it = procs_.find(id);
  if (it == procs_.end()) {
    CommandStatus s;
    s.state = CommandState::failed;
    s.reason = fmt::format("unknown command id {}", id);
    return s;
  }
  Process& p = *it->second;
  if (p.st.state == CommandState::running)
    p.st.cost = (world_.time() - p.t0) + kTravelCostWeight * p.travel;
  return p.st;
}

void CellPlatform::finish(Process& p, bool ok, std::string reason) {
  p.t_end = world_.time();
  p.st.state = ok ? CommandState::done : CommandState::failed;
  if (!ok) p.st.reason = fmt::format("{}: {}", p.cmd.to_string(), reason);
  p.st.cost = (p.t_end - p.t0) + kTravelCostWeight * p.travel + (ok ? 0.0 : kFailurePenalty);
  if (p.arm >= 0 && arm_cmd_[p.arm] == p.id) arm_cmd_[p.arm] = 0;  // only a motion holds its arm
}

void CellPlatform::cancel(CommandId id) {
  const auto it = procs_.find(id);
  if (it == procs_.end() || it->second->st.state != CommandState::running) return;
  Process& p = *it->second;
  if (p.def->cancel) p.def->cancel(*this, p);
  finish(p, false, "cancelled");
}

void CellPlatform::on_reports(const std::vector<sim::SensorReport>& reports) {
  for (auto& [id, p] : procs_)
    if (p->st.state == CommandState::running && p->def->reports)
      p->def->reports(*this, *p, reports);
}

void CellPlatform::step_motion(Process& p) {
  const double now = world_.time();
  const double el = now - p.t0;
  const int arm = p.arm;
  const auto& kin = collision_->kinematics(arm);
  const ArmConfig q = measured_config(world_, arm);
  const double T = p.traj.duration();
  const auto contacts = geoms_.contacts(world_.data(), arm);
  if (contacts.links == 0) p.leave_contact_until = -1;  // clear: any new contact stops it
  if (contacts.links > 0 && now > p.leave_contact_until) {
    hold(arm, q);
    finish(p, false, fmt::format("unexpected contact: {}", contacts.link_other));
    return;
  }
  const auto ref = p.traj.sample(el);
  if (p.approach && (contacts.cup > 0 || world_.gripping(arm))) {
    hold(arm, ref.q);
    p.st.result = {1, "touched"};
    finish(p, true);
    return;
  }
  const double tcp_err = (world_.tcp_pose(arm).xyz - kin.tcp_pose(ref.q).translation()).norm();
  const double joint_err = (q - ref.q).cwiseAbs().maxCoeff();
  tracking_errors_.push_back(tcp_err);
  if (tcp_err > opts_.tcp_error || joint_err > opts_.joint_error) {
    if (p.error_since < 0) p.error_since = now;
    if (now - p.error_since > opts_.error_duration) {
      hold(arm, q);
      finish(p, false,
             fmt::format("tracking error: TCP {:.3f} m, joint {:.3f} rad for {:.2f} s", tcp_err,
                         joint_err, now - p.error_since));
      return;
    }
  } else {
    p.error_since = -1;
  }
  p.travel += (ref.q - p.last_ref).cwiseAbs().sum();
  p.last_ref = ref.q;
  if (el >= T) {
    hold(arm, ref.q);
    arm_cmd_[arm] = p.id;  // still ours until settled
    if (tcp_err < 0.005) {
      if (p.approach) p.st.result = {0, "free"};
      finish(p, true);
    } else if (el > p.timeout) {
      finish(p, false, fmt::format("timeout after {:.2f} s (TCP error {:.3f} m)", el, tcp_err));
    }
    return;
  }
  if (el > p.timeout) {
    hold(arm, q);
    finish(p, false, "timeout");
    return;
  }
  world_.set_arm_reference(arm, to_vector(ref.q), to_vector(ref.qd), to_vector(ref.qdd));
}

void CellPlatform::update() {
  // Proximity monitor: measured clearance, and each moving arm's look-ahead reference against
  // the other arm where it is now.
  // A hand-over motion (Process::meet) is watched by the clearance of the links alone.
  const std::array<ArmConfig, 2> q = {measured_config(world_, 0), measured_config(world_, 1)};
  last_clearance_ = arm_clearance(q[0], q[1]);
  min_clearance_ = std::min(min_clearance_, last_clearance_);
  for (int arm = 0; arm < 2; ++arm) {
    if (arm_cmd_[arm] == 0) continue;
    Process& p = *procs_.at(arm_cmd_[arm]);
    const bool held = !p.meet;
    const double now_c = held ? last_clearance_ : arm_clearance(q[0], q[1], false);
    const ArmConfig ahead = p.traj.sample(world_.time() - p.t0 + opts_.proximity_lookahead).q;
    const double c =
        arm == 0 ? arm_clearance(ahead, q[1], held) : arm_clearance(q[0], ahead, held);
    if (std::min(c, now_c) < opts_.stop_margin && c < now_c + 1e-9) {
      hold(arm, q[arm]);
      finish(p, false,
             fmt::format("arm proximity: clearance {:.3f} m (look-ahead {:.3f} m) "
                         "below the margin {:.3f} m",
                         now_c, c, opts_.stop_margin));
    }
  }
  for (auto& [id, p] : procs_)
    if (p->st.state == CommandState::running) p->def->update(*this, *p);
}

}  // namespace raekit::exec
