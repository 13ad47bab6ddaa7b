#pragma once
/// The command vocabulary of the execution platform: what RAE's methods may trigger. Each command
/// is an acting::Command {name, args}; it starts, runs over simulated time (never blocking the
/// simulation loop), and ends done or failed with a reason and a cost. Arms are 1 or 2 (int),
/// AGVs 1 or 2 (int); positions in metres (world frame, int or double), angles in radians.
/// Implemented by exec::CellPlatform (exec/platform.hpp); details in docs/commands.md.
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
namespace raekit::exec {

/// Cost per unit of joint-space travel (L1 over the 7 joints of the executed reference).
inline constexpr double kTravelCostWeight = 0.1;
/// Added to the cost of a failed command.
inline constexpr double kFailurePenalty = 5.0;

}  // namespace raekit::exec
