#pragma once
/// Trial events on plain data (no MuJoCo): order announcements, drop regions, the sensor
/// blackout timer and the trial time limit. The World calls these each step with ground truth.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "raekit/common/pose.hpp"
#include "raekit/orders/trial.hpp"

namespace raekit::sim {

// ---- Order announcements ----

/// One product lying in a kit tray (ground truth).
struct PlacedProduct {
  std::string type;
  bool faulty = false;
};
/// The products in one kit tray (index 0 = kit_tray_1 on agv1, 1 = kit_tray_2 on agv2).
using TrayContents = std::vector<PlacedProduct>;

/// An order made public at `time`. For an update, `order.replaces` names the order it replaces.
struct Announcement {
  double time = 0.0;
  orders::Order order;
  [[nodiscard]] bool is_update() const { return !order.replaces.empty(); }
};

/// The id an order is known by once announced: `replaces` for an update ("order_0" for
/// "order_0_update_0"; also derived from an "_update" suffix when `replaces` is empty), else `id`.
[[nodiscard]] std::string base_order_id(const orders::Order& o);

/// Announces the trial's orders in file order, each once, with ARIAC 2019's rules
/// (osrf_gear ROSAriacTaskManagerPlugin::ProcessOrdersToAnnounce):
/// - only the first not-yet-announced order is considered; later ones wait for it;
/// - `time`: announced when sim_time >= value;
/// - `wanted_products` / `unwanted_products` (value n > 0): for each tray, the non-faulty products
///   are matched one to one against the multiset of product types of the NEXT (not yet announced)
///   order, all its shipments included (products x shipment_count). Matched products are wanted,
///   unmatched ones unwanted. The order is announced when some single tray holds >= n wanted
///   (resp. unwanted) products. E.g. qual_b_2: order_0 wants gaskets and piston rods; its update
///   (unwanted_products 2) wants disks and piston rods, so it comes once a tray holds 2 gaskets.
/// - a wanted/unwanted order is also announced at once when no order is in progress (announced
///   and not completed), as ARIAC does; with n <= 0 that is its only trigger.
/// - an update (`<id>_update_<n>`) replaces its order among the orders in progress.
/// Several orders may be announced in one tick (each satisfied in turn, in file order).
class OrderAnnouncer {
 public:
  explicit OrderAnnouncer(std::vector<orders::Order> orders);
  /// The orders newly announced at this instant.
  [[nodiscard]] std::vector<Announcement> tick(double sim_time,
                                               const std::vector<TrayContents>& trays);
  /// Mark an order completed (by its id or base id): it stops being in progress.
  /// Returns false when no order in progress has that id.
  bool mark_completed(const std::string& order_id);
  /// Orders announced and not completed, in announcement order, updates in place of their order.
  [[nodiscard]] const std::vector<orders::Order>& in_progress() const { return in_progress_; }
  /// Every announcement so far, in order.
  [[nodiscard]] const std::vector<Announcement>& announced() const { return announced_; }
  /// Orders still to announce.
  [[nodiscard]] std::size_t pending() const { return orders_.size() - next_; }

 private:
  [[nodiscard]] bool due(const orders::Order& o, double sim_time,
                         const std::vector<TrayContents>& trays) const;

  std::vector<orders::Order> orders_;
  std::size_t next_ = 0;
  std::vector<orders::Order> in_progress_;
  std::vector<Announcement> announced_;
};

/// Per tray, the most wanted and most unwanted non-faulty products with respect to `next`
/// (the counting rule of OrderAnnouncer). Maxima over the trays; 0 with no trays.
struct WantedCounts {
  int wanted = 0;
  int unwanted = 0;
};
[[nodiscard]] WantedCounts count_wanted(const orders::Order& next,
                                        const std::vector<TrayContents>& trays);

// ---- Frames and drop regions ----

/// The static world pose of a trial frame, from layout.hpp: "world" (identity),
/// "agvN::kit_tray_N" and "kit_tray_N" (tray_origin(N), N = 1..2, both numbers equal), "binN"
/// (bin_corner(N), N = 1..6). nullopt for anything else. (A tray frame moves with its AGV: the
/// World should pass the current pose where it has it.)
[[nodiscard]] std::optional<Pose> try_resolve_frame(const std::string& frame);
/// Like try_resolve_frame; throws InputError(file, line, "unknown frame '...'") when unknown.
[[nodiscard]] Pose resolve_frame(const std::string& frame, const std::string& file = "trial",
                                 int line = 0);

/// Whether the world point is inside the region's box (min <= p <= max in the region's frame,
/// boundaries inside), the frame's world pose being `frame_pose_world`.
[[nodiscard]] bool in_drop_region(const orders::DropRegion& region, const Pose& frame_pose_world,
                                  const Eigen::Vector3d& part_world);
/// Where a dropped part goes, in the world: frame_pose_world * region.destination.
[[nodiscard]] Pose drop_destination_world(const orders::DropRegion& region,
                                          const Pose& frame_pose_world);

// ---- Sensor blackout ----

/// ARIAC's sensor blackout: starts (once) at the first update where the number of products in
/// all trays (faulty ones included) reaches product_count (> 0); active while the time since the
/// start is <= duration (ARIAC ends it once elapsed > duration).
class BlackoutTimer {
 public:
  BlackoutTimer() = default;  ///< no blackout in the trial
  explicit BlackoutTimer(std::optional<orders::SensorBlackout> config) : config_(config) {}
  /// Advance; returns whether the blackout is active now.
  bool update(double sim_time, int placed_products);
  [[nodiscard]] bool active() const { return active_; }
  /// Whether the blackout has started (it may be over).
  [[nodiscard]] bool triggered() const { return start_.has_value(); }
  [[nodiscard]] std::optional<double> start_time() const { return start_; }

 private:
  std::optional<orders::SensorBlackout> config_;
  std::optional<double> start_;
  bool active_ = false;
};

// ---- Time limit ----

/// The trial's time_limit: expired once sim_time > limit; a negative limit (-1) never expires.
class TimeLimit {
 public:
  explicit TimeLimit(double limit = -1.0) : limit_(limit) {}
  [[nodiscard]] bool expired(double sim_time) const { return limit_ >= 0.0 && sim_time > limit_; }
  [[nodiscard]] double limit() const { return limit_; }

 private:
  double limit_;
};

}  // namespace raekit::sim
