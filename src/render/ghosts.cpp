#include "raekit/render/ghosts.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "raekit/sim/layout.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::render {

namespace {

/// A part lying on tray `agv`, in the tray frame.
struct OnTray {
  std::string type, colour;
  Pose pose;
  bool faulty = false;
};

/// Parts whose origin lies over tray `agv` (its footprint plus 1 cm, up to 10 cm above it), not
/// held by an arm: what a viewer sees lying on the tray (World::on_tray's box).
std::vector<OnTray> parts_on_tray(const sim::World& world, const sim::GroundTruth& truth, int agv) {
  std::vector<OnTray> out;
  const Eigen::Vector3d tray = world.tray_pose(agv).xyz;
  for (const auto& p : truth.parts) {
    if (p.name == truth.held[0] || p.name == truth.held[1]) continue;
    const Eigen::Vector3d r = p.pose.xyz - tray;
    if (std::abs(r.x()) > sim::layout::kTraySizeX / 2 + 0.01 ||
        std::abs(r.y()) > sim::layout::kTraySizeY / 2 + 0.01 || r.z() < -0.02 || r.z() > 0.1)
      continue;
    Pose in_tray = p.pose;
    in_tray.xyz = r;  // trays stay world-aligned
    out.push_back({p.type, p.colour, in_tray, p.faulty});
  }
  return out;
}

/// The template body drawn for a part type: the first part body of that type in the model.
int template_body(const sim::World& world, const std::string& type) {
  for (const auto& e : world.registry().parts)
    if (e.type == type) {
      const int b = mj_name2id(world.model(), mjOBJ_BODY, e.name.c_str());
      if (b >= 0) return b;
    }
  return -1;
}

const orders::Order* find_order(const std::vector<sim::Announcement>& announced,
                                const std::string& id) {
  const orders::Order* found = nullptr;
  for (const auto& a : announced)
    if (a.order.id == id) found = &a.order;
  return found;
}

bool may_go_to(const ShipmentView& s, int agv) {
  return s.destination == "any" || s.destination.empty() || s.destination == "agv" + std::to_string(agv);
}

}  // namespace

const char* to_string(GhostState s) {
  switch (s) {
    case GhostState::Pending: return "pending";
    case GhostState::Right: return "right";
    case GhostState::Misaligned: return "misaligned";
    case GhostState::Wrong: return "wrong";
  }
  return "?";
}

std::array<float, 4> ghost_rgba(GhostState s) {
  switch (s) {
    case GhostState::Right: return {0.1f, 0.95f, 0.2f, 0.4f};
    case GhostState::Misaligned: return {1.0f, 0.7f, 0.05f, 0.45f};
    case GhostState::Wrong: return {1.0f, 0.08f, 0.08f, 0.5f};
    case GhostState::Pending: break;
  }
  return {0.25f, 0.6f, 1.0f, 0.4f};
}

std::vector<ShipmentView> announced_shipments(const std::vector<sim::Announcement>& announced) {
  std::vector<ShipmentView> out;
  for (const auto& a : announced) {
    const std::string base = sim::base_order_id(a.order);
    if (a.is_update())  // the update replaces its original's shipments
      for (auto& s : out)
        if (const orders::Order* o = find_order(announced, s.order);
            o && sim::base_order_id(*o) == base)
          s.cancelled = true;
    for (int k = 0; k < std::max(1, a.order.shipment_count); ++k) {
      ShipmentView v;
      v.order = a.order.id;
      v.shipment = k;
      v.destination = static_cast<std::size_t>(k) < a.order.destinations.size()
                          ? a.order.destinations[static_cast<std::size_t>(k)]
                          : "any";
      out.push_back(std::move(v));
    }
  }
  return out;
}

std::vector<TargetGhost> target_ghosts(const sim::World& world,
                                       const std::vector<ShipmentView>& shipments,
                                       const metrics::ScoreOptions& opt,
                                       const std::vector<sim::Announcement>* announced) {
  if (!announced) announced = &world.announcements();
  // Which shipment each tray shows.
  std::array<const ShipmentView*, 2> on{nullptr, nullptr};
  for (int a = 1; a <= 2; ++a) {
    const sim::AgvPhase phase = world.agv_phase(a);
    if (phase == sim::AgvPhase::Returning) continue;
    // The first shipment built on it and not yet delivered: while the AGV drives off, the one
    // it delivers (the agent marks a kit delivered when its AGV is back).
    for (const auto& s : shipments)
      if (!s.cancelled && s.agv == a && !s.delivered) {
        on[a - 1] = &s;
        break;
      }
  }
  for (int a = 1; a <= 2; ++a) {  // free trays: the first unbound shipment that may go there
    if (on[a - 1] || world.agv_phase(a) != sim::AgvPhase::AtStation) continue;
    for (const auto& s : shipments) {
      if (s.cancelled || s.delivered || s.agv != 0 || !may_go_to(s, a) || on[2 - a] == &s)
        continue;
      on[a - 1] = &s;
      break;
    }
  }

  std::vector<TargetGhost> out;
  const sim::GroundTruth truth = world.ground_truth();
  for (int a = 1; a <= 2; ++a) {
    const ShipmentView* s = on[a - 1];
    if (!s) continue;
    const orders::Order* order = find_order(*announced, s->order);
    if (!order) continue;
    const std::vector<OnTray> parts = parts_on_tray(world, truth, a);
    std::vector<bool> taken(parts.size(), false);
    const Pose tray = world.tray_pose(a);
    for (const auto& prod : order->products) {
      TargetGhost g;
      g.order = s->order;
      g.shipment = s->shipment;
      g.agv = a;
      g.type = prod.type;
      g.target = prod.pose;
      // Right: an untaken good part of its kind within every tolerance.
      std::optional<std::size_t> right, near_kind, near_other;
      for (std::size_t i = 0; i < parts.size(); ++i) {
        const OnTray& p = parts[i];
        const bool kind = p.type == prod.type && p.colour == prod.colour;
        const double xy = (p.pose.xyz - prod.pose.xyz).head<2>().norm();
        if (xy > opt.xy_tolerance) continue;
        if (kind && !p.faulty && !taken[i]) {
          if (metrics::pose_matches(prod.pose, p.pose, opt)) {
            right = i;
            break;
          }
          if (!near_kind) near_kind = i;
        } else if (!kind || p.faulty) {
          if (!near_other) near_other = i;
        }
      }
      if (right) {
        taken[*right] = true;
        g.state = GhostState::Right;
      } else if (near_other) {
        g.state = GhostState::Wrong;
      } else if (near_kind) {
        g.state = GhostState::Misaligned;
      }
      g.drawn.body = template_body(world, prod.type);
      const Eigen::Vector3d pos = tray.xyz + prod.pose.xyz;
      const Eigen::Matrix3d R = prod.pose.rotation();
      for (int k = 0; k < 3; ++k) {
        g.drawn.pos[k] = pos[k];
        for (int j = 0; j < 3; ++j) g.drawn.mat[3 * k + j] = R(k, j);
      }
      g.drawn.rgba = ghost_rgba(g.state);
      out.push_back(std::move(g));
    }
  }
  return out;
}

std::vector<Ghost> drawn(const std::vector<TargetGhost>& ghosts) {
  std::vector<Ghost> out;
  out.reserve(ghosts.size());
  for (const auto& g : ghosts) out.push_back(g.drawn);
  return out;
}

}  // namespace raekit::render
