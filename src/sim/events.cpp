#include "raekit/sim/events.hpp"

#include <algorithm>
#include <regex>

#include <fmt/format.h>

#include "raekit/common/error.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::sim {

// ---- OrderAnnouncer ----

std::string base_order_id(const orders::Order& o) {
  if (!o.replaces.empty()) return o.replaces;
  const auto at = o.id.find("_update");
  return at == std::string::npos ? o.id : o.id.substr(0, at);
}

WantedCounts count_wanted(const orders::Order& next, const std::vector<TrayContents>& trays) {
  std::vector<std::string> wanted_types;
  for (int s = 0; s < std::max(1, next.shipment_count); ++s)
    for (const auto& p : next.products) wanted_types.push_back(p.type);
  WantedCounts best;
  for (const auto& tray : trays) {
    auto remaining = wanted_types;
    WantedCounts c;
    for (const auto& p : tray) {
      if (p.faulty) continue;  // faulty products must be removed anyway: ARIAC ignores them
      auto it = std::find(remaining.begin(), remaining.end(), p.type);
      if (it == remaining.end()) {
        ++c.unwanted;
      } else {
        ++c.wanted;
        remaining.erase(it);
      }
    }
    best.wanted = std::max(best.wanted, c.wanted);
    best.unwanted = std::max(best.unwanted, c.unwanted);
  }
  return best;
}

OrderAnnouncer::OrderAnnouncer(std::vector<orders::Order> orders) : orders_(std::move(orders)) {}

bool OrderAnnouncer::due(const orders::Order& o, double sim_time,
                         const std::vector<TrayContents>& trays) const {
  using AC = orders::AnnouncementCondition;
  if (o.condition == AC::Time) return sim_time >= o.condition_value;
  if (in_progress_.empty()) return true;  // nothing to interrupt
  const int n = static_cast<int>(o.condition_value);
  if (n <= 0) return false;
  const auto c = count_wanted(o, trays);
  return o.condition == AC::WantedProducts ? c.wanted >= n : c.unwanted >= n;
}

std::vector<Announcement> OrderAnnouncer::tick(double sim_time,
                                               const std::vector<TrayContents>& trays) {
  std::vector<Announcement> out;
  while (next_ < orders_.size() && due(orders_[next_], sim_time, trays)) {
    orders::Order o = orders_[next_++];
    const bool update = !o.replaces.empty() || o.id.find("_update") != std::string::npos;
    if (update) {
      o.replaces = base_order_id(o);
      auto it = std::find_if(in_progress_.begin(), in_progress_.end(), [&](const orders::Order& p) {
        return base_order_id(p) == o.replaces;
      });
      if (it != in_progress_.end()) *it = o;  // the update replaces its order in place
    } else {
      in_progress_.push_back(o);
    }
    Announcement a;
    a.time = sim_time;
    a.order = std::move(o);
    announced_.push_back(a);
    out.push_back(std::move(a));
  }
  return out;
}

bool OrderAnnouncer::mark_completed(const std::string& order_id) {
  auto it = std::find_if(in_progress_.begin(), in_progress_.end(), [&](const orders::Order& p) {
    return p.id == order_id || base_order_id(p) == order_id;
  });
  if (it == in_progress_.end()) return false;
  in_progress_.erase(it);
  return true;
}

// ---- Frames and drop regions ----

std::optional<Pose> try_resolve_frame(const std::string& frame) {
  if (frame == "world") return Pose{};
  static const std::regex agv_tray(R"(agv([0-9]+)::kit_tray_([0-9]+))");
  static const std::regex tray(R"(kit_tray_([0-9]+))");
  static const std::regex bin(R"(bin([0-9]+))");
  std::smatch m;
  // The frame's number (one digit, as ARIAC writes them) in 1..count: the origin of that tray
  // or bin, else no frame.
  const auto origin = [](const std::ssub_match& digits, int count,
                         Eigen::Vector3d (*at)(int)) -> std::optional<Pose> {
    if (digits.length() > 1) return std::nullopt;
    const int n = std::stoi(digits.str());
    if (n < 1 || n > count) return std::nullopt;
    Pose p;
    p.xyz = at(n);
    return p;
  };
  if (std::regex_match(frame, m, agv_tray)) {
    if (m[1].str() != m[2].str()) return std::nullopt;
    return origin(m[1], layout::kNumAgvs, layout::tray_origin);
  }
  if (std::regex_match(frame, m, tray)) return origin(m[1], layout::kNumAgvs, layout::tray_origin);
  if (std::regex_match(frame, m, bin)) return origin(m[1], layout::kNumBins, layout::bin_corner);
  return std::nullopt;
}

Pose resolve_frame(const std::string& frame, const std::string& file, int line) {
  if (auto p = try_resolve_frame(frame)) return *p;
  throw InputError(file, line,
                   fmt::format("unknown frame '{}' (known: world, agv1::kit_tray_1, "
                               "agv2::kit_tray_2, kit_tray_1, kit_tray_2, bin1..bin6)",
                               frame));
}

bool in_drop_region(const orders::DropRegion& region, const Pose& frame_pose_world,
                    const Eigen::Vector3d& part_world) {
  const Eigen::Vector3d local = frame_pose_world.isometry().inverse() * part_world;
  return (local.array() >= region.min.array()).all() &&
         (local.array() <= region.max.array()).all();
}

Pose drop_destination_world(const orders::DropRegion& region, const Pose& frame_pose_world) {
  return Pose::from_isometry(frame_pose_world.isometry() * region.destination.isometry());
}

// ---- BlackoutTimer ----

bool BlackoutTimer::update(double sim_time, int placed_products) {
  if (!start_ && config_ && config_->product_count > 0 &&
      placed_products >= config_->product_count) {
    start_ = sim_time;
  }
  active_ = start_ && (sim_time - *start_) <= config_->duration;
  return active_;
}

}  // namespace raekit::sim
