#pragma once
/// The command vocabulary of the execution platform: what RAE's methods may trigger. Each command
/// is an acting::Command {name, args}; it starts, runs over simulated time (never blocking the
/// simulation loop), and ends done or failed with a reason and a cost. Arms are 1 or 2 (int),
/// AGVs 1 or 2 (int); positions in metres (world frame, int or double), angles in radians.
/// Implemented by exec::CellPlatform (exec/platform.hpp) as a table with one row per command
/// (platform.cpp: its spec and its start / update / cancel handlers); details in docs/commands.md.
/// Build commands with exec::cmd::* below rather than by name.
///
/// - move_above(arm, x, y, z, yaw): TCP at (x, y, z), cup pointing down (-z), rotated by yaw
///   about z; collision-aware plan + trajectory. Fails: unreachable, no plan, arm conflict,
///   tracking error, unexpected contact, arm proximity, timeout.
/// - move_home(arm): the arm at its stow configuration at the current rail position.
/// - rail(arm, y): the rail carriage at y (relative to the rail centre, |y| <= kRailTravel).
/// - approach(arm, dz): straight down until the cup touches something or grips (result
///   [1, "touched"]) or dz has been travelled (result [0, "free"]).
/// - descend_to(arm, z): straight line down (or up) to TCP height z (placing).
/// - retreat(arm, dz): straight up by dz.
/// - move_tool(arm, x, y, z, roll, pitch, yaw): TCP at (x, y, z), the cup's frame at rpy
///   (R = Rz Ry Rx; the cup points along the frame's z: rpy (pi, 0, yaw) is move_above's pose).
///   The hand-over's motions (move_tool, advance, withdraw) keep their margin to the other
///   arm's links only, not to the bounding sphere of its held part: they bring a cup to that
///   part or away from it. The planner still checks the held parts' boxes.
/// - advance(arm, d): straight along the cup's axis until the cup touches something or grips
///   (result [1, "touched"]) or d has been travelled ([0, "free"]); approach for any cup pose.
/// - withdraw(arm, d): straight back against the cup's axis by d.
/// - suction(arm, on): on = 1 / off = 0; done after a 0.2 s settle with the vacuum sensor as
///   result: [1, "gripping"] or [0, "empty"].
/// - deliver(agv): done when the AGV drove off, its tray was scored and it is back at its
///   station. Fails at once when the AGV is not at its station.
/// - sense(camera): done when the next report of that logical camera (or quality-control
///   sensor) has arrived; result [number of detections]. Fails without a report within 2 s.
/// - wait(seconds): done when that much simulated time has passed.
///
/// Every command fails at start (status failed, reason "bad arguments: ...", cost = penalty) for
/// an unknown name, a wrong number or type of arguments, or out-of-range values; an arm motion
/// also fails at start when the arm is busy with another motion. Failure reasons start with the
/// command ("move_above(1, ...): unreachable: IK unreachable") and contain one of: "unreachable",
/// "no plan", "arm conflict", "tracking error", "unexpected contact", "arm proximity", "timeout",
/// "cancelled", "not at its station", "no report".
///
/// Changes from the first draft (names and argument lists are unchanged): results carry a label
/// after the 0/1 value; sense accepts quality-control sensors too; a motion also fails with
/// "arm conflict" (refused at start) and "arm proximity" (stopped at run time).
///
/// Cost of a command (documented in docs/commands.md): simulated duration in seconds plus
/// 0.1 x joint-space travel of the executed reference (rad, rail metres count as rad) plus a
/// failure penalty of 5.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "raekit/acting/step.hpp"

namespace raekit::exec {

/// Cost per unit of joint-space travel (L1 over the 7 joints of the executed reference).
inline constexpr double kTravelCostWeight = 0.1;
/// Added to the cost of a failed command.
inline constexpr double kFailurePenalty = 5.0;

/// How an argument is checked before a command's handler runs ("bad arguments: ..." otherwise).
enum class ArgType {
  arm,     ///< 1 or 2 (int): the arm the command drives
  agv,     ///< 1 or 2 (int)
  number,  ///< int or double, finite
  flag,    ///< 0 or 1 (int)
  name,    ///< a string
};

struct ArgSpec {
  std::string_view name;  ///< as in the messages: "move_above: x must be a number, ..."
  ArgType type;
};

/// A command as the platform declares it (the spec of a row of CellPlatform's command table, in
/// the way BehaviorTree.CPP nodes declare their ports).
struct CommandSpec {
  std::string_view name;
  std::vector<ArgSpec> args;
  /// An arm motion: it occupies its arm until it ends, and a second one on that arm is refused.
  bool motion = false;
  /// Index of the arm argument, or -1.
  [[nodiscard]] int arm_arg() const;
};

/// Every command of CellPlatform, in the order of its table (exec/platform.cpp).
[[nodiscard]] const std::vector<CommandSpec>& command_specs();
/// The spec named `name`, or nullptr.
[[nodiscard]] const CommandSpec* find_command(std::string_view name);
/// The arm (1 or 2) a command drives, or 0: no arm argument (deliver, sense, wait), an unknown
/// command or an arm argument that is not 1 or 2.
[[nodiscard]] int command_arm(const acting::Command& command);

/// Typed builders of the commands above, so that callers do not spell names and argument lists.
namespace cmd {
/// The names, spelled once: the rows of the table in platform.cpp, these builders, and code that
/// must recognise a command it did not build (the run loop watching a discard transit).
inline constexpr std::string_view kMoveAbove = "move_above";
inline constexpr std::string_view kMoveHome = "move_home";
inline constexpr std::string_view kRail = "rail";
inline constexpr std::string_view kApproach = "approach";
inline constexpr std::string_view kDescendTo = "descend_to";
inline constexpr std::string_view kRetreat = "retreat";
inline constexpr std::string_view kMoveTool = "move_tool";
inline constexpr std::string_view kAdvance = "advance";
inline constexpr std::string_view kWithdraw = "withdraw";
inline constexpr std::string_view kSuction = "suction";
inline constexpr std::string_view kDeliver = "deliver";
inline constexpr std::string_view kSense = "sense";
inline constexpr std::string_view kWait = "wait";

[[nodiscard]] inline acting::Command move_above(int arm, const Eigen::Vector3d& xyz, double yaw) {
  return {std::string(kMoveAbove), {arm, xyz.x(), xyz.y(), xyz.z(), yaw}};
}
[[nodiscard]] inline acting::Command move_home(int arm) {
  return {std::string(kMoveHome), {arm}};
}
[[nodiscard]] inline acting::Command rail(int arm, double y) {
  return {std::string(kRail), {arm, y}};
}
[[nodiscard]] inline acting::Command approach(int arm, double dz) {
  return {std::string(kApproach), {arm, dz}};
}
[[nodiscard]] inline acting::Command descend_to(int arm, double z) {
  return {std::string(kDescendTo), {arm, z}};
}
[[nodiscard]] inline acting::Command retreat(int arm, double dz) {
  return {std::string(kRetreat), {arm, dz}};
}
[[nodiscard]] inline acting::Command move_tool(int arm, const Eigen::Vector3d& xyz,
                                               const Eigen::Vector3d& rpy) {
  return {std::string(kMoveTool), {arm, xyz.x(), xyz.y(), xyz.z(), rpy.x(), rpy.y(), rpy.z()}};
}
[[nodiscard]] inline acting::Command advance(int arm, double d) {
  return {std::string(kAdvance), {arm, d}};
}
[[nodiscard]] inline acting::Command withdraw(int arm, double d) {
  return {std::string(kWithdraw), {arm, d}};
}
[[nodiscard]] inline acting::Command suction(int arm, bool on) {
  return {std::string(kSuction), {arm, on ? 1 : 0}};
}
[[nodiscard]] inline acting::Command deliver(int agv) { return {std::string(kDeliver), {agv}}; }
[[nodiscard]] inline acting::Command sense(std::string camera) {
  return {std::string(kSense), {std::move(camera)}};
}
[[nodiscard]] inline acting::Command wait(double seconds) {
  return {std::string(kWait), {seconds}};
}
}  // namespace cmd

}  // namespace raekit::exec
