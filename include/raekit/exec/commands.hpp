#pragma once
/// The command vocabulary of the execution platform: what RAE's methods may trigger. Each command
/// is an acting::Command {name, args}; it starts, runs over simulated time (never blocking the
/// simulation loop), and ends done or failed with a reason and a cost. Arms are 1 or 2 (int),
/// AGVs 1 or 2 (int); positions in metres (world frame, int or double), angles in radians.
/// Implemented by exec::CellPlatform (exec/platform.hpp); details in docs/commands.md.
///
/// | name         | args                        | done when / fails when |
/// |--------------|-----------------------------|------------------------|
/// | move_above   | arm, x, y, z, yaw           | TCP at (x,y,z), cup pointing down (-z), yaw about z; collision-aware plan + trajectory / unreachable, no plan in budget, arm conflict, tracking error, unexpected contact, arm proximity, timeout |
/// | move_home    | arm                         | arm at its stow configuration at the current rail position |
/// | rail         | arm, y                      | rail carriage at y (relative to the rail centre, abs(y) <= kRailTravel) |
/// | approach     | arm, dz                     | straight down until the cup touches something or grips (result [1, "touched"]) or dz travelled (result [0, "free"]) |
/// | descend_to   | arm, z                      | straight line down/up to TCP height z (placing) |
/// | retreat      | arm, dz                     | straight up by dz |
/// | suction      | arm, on(0/1)                | after a 0.2 s settle; result [1, "gripping"] or [0, "empty"] (the vacuum sensor) |
/// | deliver      | agv                         | the AGV drove off, its tray was scored, and it is back at its station / AGV not at station |
/// | sense        | camera                      | the next report of that logical camera (or quality-control sensor) has arrived; result [number of detections] / no report within 2 s |
/// | wait         | seconds                     | that much simulated time has passed |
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
