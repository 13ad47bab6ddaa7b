#pragma once
/// The command vocabulary of the execution platform: what RAE's methods may trigger. Each command
/// is an acting::Command {name, args}; it starts, runs over simulated time (never blocking the
/// simulation loop), and ends done or failed with a reason and a cost. Arms are 1 or 2, AGVs 1
/// or 2; positions in metres (world frame), angles in radians.
///
/// | name         | args                        | done when / fails when |
/// |--------------|-----------------------------|------------------------|
/// | move_above   | arm, x, y, z, yaw           | TCP at (x,y,z), cup pointing down (-z), yaw about z; collision-aware plan + trajectory / unreachable, no plan in budget, tracking error, unexpected contact, other arm too close |
/// | move_home    | arm                         | arm at its stow configuration at the current rail position |
/// | rail         | arm, y                      | rail carriage at y (relative to the rail centre) |
/// | approach     | arm, dz                     | straight down until the cup touches something (result 1) or dz travelled (result 0) |
/// | descend_to   | arm, z                      | straight line down/up to TCP height z (placing) |
/// | retreat      | arm, dz                     | straight up by dz |
/// | suction      | arm, on(0/1)                | on: vacuum on, result 1 if a part is held after a short settle, else 0; off: released |
/// | deliver      | agv                         | the AGV drove off, its tray was scored, and it is back at its station / AGV not at station |
/// | sense        | camera                      | the next report of that logical camera has arrived (the belief is refreshed) |
/// | wait         | seconds                     | that much simulated time has passed |
///
/// Cost of a command (documented in docs/commands.md): simulated duration in seconds plus
/// 0.1 x joint-space travel (rad, rail metres count as rad) plus a failure penalty of 5.
namespace raekit::exec {

inline constexpr double kTravelCostWeight = 0.1;
inline constexpr double kFailurePenalty = 5.0;

}  // namespace raekit::exec
