#pragma once
/// Target ghosts: each wanted product of the shipments on the trays now, drawn as a translucent
/// copy of its part type at its target pose on its tray (Renderer's `ghosts`: geoms added to the
/// abstract scene after mjv_updateScene, never to the physics model). A ghost's colour says what
/// lies there, judged by the scorer's own pose test (metrics::pose_matches, ARIAC's tolerances):
///
/// - right (green): a non-faulty part of the product's kind within the tolerances;
/// - misaligned (amber): a non-faulty part of its kind within the xy tolerance, but its
///   orientation is outside the quaternion / yaw tolerances (it would lose the pose point);
/// - wrong (red): a part of another kind, or a faulty part, within the xy tolerance;
/// - pending (pale blue): nothing there.
///
/// Which shipment a tray shows: the one being built on it (the agent's choice, ShipmentView::agv)
/// or, while nothing is bound to it, the first announced shipment that may go there ("agv1",
/// "agv2", or "any" in file order); while an AGV drives off, the shipment it delivers; nothing
/// while it returns. Reads the World's ground truth (a viewer's privilege: never the agent's).
#include <array>
#include <string>
#include <vector>

#include "raekit/common/pose.hpp"
#include "raekit/metrics/scorer.hpp"
#include "raekit/render/renderer.hpp"
#include "raekit/sim/events.hpp"

namespace raekit::sim {
class World;
}

namespace raekit::render {

/// A shipment as a viewer knows it.
struct ShipmentView {
  std::string order;        ///< the order id (an update's id once it replaced its original)
  int shipment = 0;         ///< index in the order
  std::string destination;  ///< "agv1", "agv2", "any"
  int agv = 0;              ///< the tray it is built on; 0 = not chosen yet
  bool delivered = false;
  bool cancelled = false;   ///< replaced by an update (never drawn)
};

/// The shipments of the orders the World announced so far, the latest version of each order (an
/// update replaces its original), in announcement order; none bound to a tray, none delivered.
/// What a snapshot knows (no agent).
[[nodiscard]] std::vector<ShipmentView> announced_shipments(
    const std::vector<sim::Announcement>& announced);

enum class GhostState { Pending, Right, Misaligned, Wrong };
[[nodiscard]] const char* to_string(GhostState s);

/// One wanted product drawn on a tray.
struct TargetGhost {
  std::string order;
  int shipment = 0;
  int agv = 0;           ///< the tray (1..2)
  std::string type;      ///< the product's part type
  Pose target;           ///< the target pose in the tray frame
  GhostState state = GhostState::Pending;
  Ghost drawn;           ///< what Renderer draws (template body, world pose, colour)
};

/// The ghosts of the shipments on the trays now (see the file comment). `shipments` in the
/// agent's kit order; `options` gives the tolerances (ARIAC's by default) and the year's rules;
/// `announced`: the orders the shipments belong to (nullptr: the World's announcements).
[[nodiscard]] std::vector<TargetGhost> target_ghosts(
    const sim::World& world, const std::vector<ShipmentView>& shipments,
    const metrics::ScoreOptions& options = {},
    const std::vector<sim::Announcement>* announced = nullptr);

/// The drawable part of each ghost (Renderer::render's argument).
[[nodiscard]] std::vector<Ghost> drawn(const std::vector<TargetGhost>& ghosts);

/// The colour (RGBA, translucent) of a ghost in `state`.
[[nodiscard]] std::array<float, 4> ghost_rgba(GhostState state);

}  // namespace raekit::render
