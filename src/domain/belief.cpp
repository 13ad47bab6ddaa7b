#include "raekit/domain/belief.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "raekit/motion/kinematics.hpp"
#include "raekit/sim/events.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::domain {

namespace L = sim::layout;

void BeliefOptions::validate() const {
  auto pos = [](double v, const char* n) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(fmt::format("BeliefOptions: {} must be > 0", n));
  };
  pos(same_part_radius, "same_part_radius");
  pos(belt_radius, "belt_radius");
  pos(forget_after, "forget_after");
  pos(belt_speed, "belt_speed");
  pos(qc_radius, "qc_radius");
  pos(surface_tolerance, "surface_tolerance");
  pos(arrival_sd_min, "arrival_sd_min");
  pos(drop_radius, "drop_radius");
}

const char* to_string(Where w) {
  switch (w) {
    case Where::Bin: return "bin";
    case Where::Belt: return "belt";
    case Where::Tray: return "tray";
    case Where::Held: return "held";
    case Where::Unknown: return "unknown";
  }
  return "?";
}

namespace {

const std::vector<sim::LogicalCameraSpec>& camera_specs() {
  static const std::vector<sim::LogicalCameraSpec> specs = sim::default_cameras();
  return specs;
}

const sim::LogicalCameraSpec* camera_spec(const std::string& name) {
  for (const auto& s : camera_specs())
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace

Belief::Belief(BeliefOptions options) : options_(options) { options_.validate(); }

Where Belief::locate(const Eigen::Vector3d& p, int* index) {
  if (index) *index = 0;
  for (int b = 1; b <= L::kNumBins; ++b) {
    if (std::abs(p.x() - L::kBinX) <= L::kBinSize / 2 + 0.01 &&
        std::abs(p.y() - L::kBinY[b - 1]) <= L::kBinSize / 2 + 0.01 && p.z() > L::kBinFloorZ - 0.03 &&
        p.z() < L::kBinFloorZ + 0.12) {
      if (index) *index = b;
      return Where::Bin;
    }
  }
  for (int a = 1; a <= L::kNumAgvs; ++a) {
    if (std::abs(p.x() - L::kAgvX) <= L::kTraySizeX / 2 + 0.02 &&
        std::abs(p.y() - L::kAgvY[a - 1]) <= L::kTraySizeY / 2 + 0.02 && p.z() > L::kTrayZ - 0.03 &&
        p.z() < L::kTrayZ + 0.12) {
      if (index) *index = a;
      return Where::Tray;
    }
  }
  if (std::abs(p.x() - L::kBeltX) <= L::kBeltWidth / 2 + 0.01 && p.z() > L::kBeltTopZ - 0.03 &&
      p.z() < L::kBeltTopZ + 0.12 && p.y() > L::kBeltYEnd && p.y() <= L::kBeltYStart + 0.1)
    return Where::Belt;
  return Where::Unknown;
}

namespace {

/// AGV `agv` is away with a kit we delivered: our deliver started (its record) less than the
/// drive-off and return ago, and the kit is not marked delivered yet (the command ends when the
/// AGV is back). Its tray is leaving (or coming back empty).
bool agv_away(const Belief& b, int agv) {
  for (auto it = b.deliveries.rbegin(); it != b.deliveries.rend(); ++it) {
    if (it->agv != agv) continue;
    if (b.time() - it->time > L::kAgvDriveOff + L::kAgvReturn) return false;
    for (const Kit& k : b.kits)
      if (k.order == it->order && k.shipment == it->shipment && k.agv == agv) return !k.delivered;
    return false;
  }
  return false;
}

/// A detection at world point `w` is of the part under arm `a`'s cup: within 10 cm of the cup
/// in the plane and at most 10 cm below it (where a held part hangs).
bool under_cup(const ArmBelief& a, const Eigen::Vector3d& w) {
  const Eigen::Vector3d rel = w - a.tcp;
  return rel.head<2>().norm() <= 0.1 && rel.z() <= 0.0 && rel.z() >= -0.1;
}

/// The lowest point of a part's axis: its origin, or for a part lying upside down the end of
/// its axis (the origin is at the bottom face, which is then on top).
Eigen::Vector3d resting_point(const Pose& w, const std::string& type) {
  if (!upside_down(w)) return w.xyz;
  return w.xyz + w.rotation().col(2) * L::part_height(type);
}

/// Height of the resting surface under a located point.
double surface_z(Where w) {
  switch (w) {
    case Where::Bin: return L::kBinFloorZ;
    case Where::Tray: return L::kTrayZ;
    case Where::Belt: return L::kBeltTopZ;
    default: return 0.0;
  }
}

}  // namespace

Eigen::Vector3d Belief::predicted(const BeliefPart& p, double t) const {
  Eigen::Vector3d x = p.pose.xyz;
  if (p.where == Where::Belt) x.y() -= options_.belt_speed * std::max(0.0, t - p.seen_at);
  if (p.where == Where::Held) x = arms_.at(p.arm - 1).tcp;
  return x;
}

const BeliefPart* Belief::find(int id) const {
  for (const auto& p : parts_)
    if (p.id == id) return &p;
  return nullptr;
}

BeliefPart* Belief::find(int id) {
  for (auto& p : parts_)
    if (p.id == id) return &p;
  return nullptr;
}

std::vector<int> Belief::available(const std::string& type) const {
  std::vector<int> out;
  for (const auto& p : parts_) {
    if (p.type != type || p.faulty || p.reserved) continue;
    if (p.where == Where::Bin) out.push_back(p.id);
    if (p.where == Where::Belt && predicted(p).y() > L::kBeltYEnd + 0.5) out.push_back(p.id);
  }
  return out;
}

std::vector<int> Belief::on_tray(int agv) const {
  std::vector<int> out;
  for (const auto& p : parts_)
    if (p.where == Where::Tray && p.agv == agv) out.push_back(p.id);
  return out;
}

int Belief::add_part(const std::string& type, const Pose& pose, Where where, int index) {
  BeliefPart p;
  p.id = next_id_++;
  p.type = type;
  p.pose = pose;
  p.where = where;
  if (where == Where::Bin) p.bin = index;
  if (where == Where::Tray) p.agv = index;
  if (where == Where::Held) p.arm = index;
  p.seen_at = time_;
  parts_.push_back(p);
  return p.id;
}

void Belief::remove_part(int id) {
  std::erase_if(parts_, [id](const BeliefPart& p) { return p.id == id; });
  for (auto& a : arms_)
    if (a.held == id) a.held = 0;
}

void Belief::clear_reservations() {
  for (auto& p : parts_)
    if (p.where != Where::Held) p.reserved = false;
}

void Belief::clear_reservations(int arm) {
  for (auto& p : parts_)
    if (p.where != Where::Held && (p.reserved_by == arm || p.reserved_by == 0)) p.reserved = false;
}

void Belief::mark_held(int arm, int id) {
  ArmBelief& a = arms_.at(arm - 1);
  a.held = id;
  a.releasing = false;
  a.throw_state = ArmBelief::Throw::None;  // a stale discard must never throw a new part
  a.offset_seen = false;
  a.held_offset.setZero();
  a.held_flipped = false;
  if (BeliefPart* p = find(id)) {
    a.held_yaw = p->pose.rpy.z();
    a.held_flipped = upside_down(p->pose);
    p->where = Where::Held;
    p->arm = arm;
    p->bin = p->agv = 0;
    p->reserved = true;
    p->pick_tries = 0;  // gripped: the picks that count are those since it was last held
    p->promised = false;
  }
}

void Belief::mark_released(int arm, const Pose& pose) {
  ArmBelief& a = arms_.at(arm - 1);
  if (BeliefPart* p = find(a.held)) {
    int idx = 0;
    p->pose = pose;
    if (a.held_flipped) {  // the origin (its bottom face) on top, the z axis down
      p->pose.rpy = Eigen::Vector3d(std::numbers::pi, 0, pose.rpy.z());
      p->pose.xyz.z() += L::part_height(p->type);
    }
    p->where = locate(pose.xyz, &idx);
    p->bin = p->where == Where::Bin ? idx : 0;
    p->agv = p->where == Where::Tray ? idx : 0;
    p->arm = 0;
    p->seen_at = time_;
    p->reserved = false;
    p->ours = p->where == Where::Tray;
    const int id = p->id;
    const std::string type = p->type;
    if (p->where == Where::Unknown) {
      remove_part(id);
    } else {
      // A camera may have seen it settle before we recorded the release: one part, not two.
      std::erase_if(parts_, [&](const BeliefPart& q) {
        return q.id != id && q.type == type && q.where != Where::Held &&
               (q.pose.xyz - pose.xyz).norm() < options_.same_part_radius * 2;
      });
    }
  }
  a.held = 0;
  a.releasing = false;
}

namespace {

/// The cup's pose of arm `index` (0, 1) at joints `q` (forward kinematics of proprioception).
Eigen::Isometry3d cup_pose(std::size_t index, const std::array<double, 7>& q) {
  static const motion::ArmKinematics kin[2] = {motion::ArmKinematics(0), motion::ArmKinematics(1)};
  return kin[index].tcp_pose(Eigen::Map<const motion::ArmConfig>(q.data()));
}

/// The held part's pose in the cup's TCP frame (z out of the cup, into the part), from what the
/// arm believes: upright under a cup pointing down at yaw phi, the part's yaw is phi + delta
/// (delta = held_yaw - grip_yaw) and R_rel = Rx(pi) Rz(delta); held by its underside, R_rel =
/// Rz(-delta). held_offset is the origin's offset in the cup's yaw frame (x, y) = TCP (x, -y).
Eigen::Isometry3d held_in_tcp(const ArmBelief& a, double height) {
  const double delta = a.offset_seen ? a.held_yaw - a.grip_yaw : 0.0;
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
  P.linear() = a.held_flipped ? Eigen::Matrix3d(Rz.transpose()) : Eigen::Matrix3d(Rx * Rz);
  const Eigen::Vector2d o = a.offset_seen ? a.held_offset : Eigen::Vector2d::Zero();
  P.translation() = Eigen::Vector3d(o.x(), -o.y(), L::kCupMargin + (a.held_flipped ? 0 : height));
  return P;
}

}  // namespace

void Belief::mark_handed_over(int giver, int receiver) {
  ArmBelief& g = arms_.at(giver - 1);
  ArmBelief& r = arms_.at(receiver - 1);
  BeliefPart* p = find(g.held);
  if (!p) return;
  const Eigen::Isometry3d world =
      cup_pose(giver - 1, g.q) * held_in_tcp(g, L::part_height(p->type));
  const Eigen::Isometry3d rel = cup_pose(receiver - 1, r.q).inverse() * world;
  const Eigen::Matrix3d& R = rel.linear();
  r.held = p->id;
  r.releasing = false;
  r.throw_state = ArmBelief::Throw::None;
  r.held_flipped = R(2, 2) > 0;  // the part's z along the cup's axis: held by its underside
  r.grip_yaw = 0.0;
  r.held_yaw = r.held_flipped ? -std::atan2(R(1, 0), R(0, 0)) : std::atan2(-R(1, 0), R(0, 0));
  r.held_offset = Eigen::Vector2d(rel.translation().x(), -rel.translation().y());
  r.offset_seen = true;
  p->arm = receiver;
  p->reserved_by = receiver;
  g.held = 0;
  g.releasing = false;
  g.held_flipped = false;
}

void Belief::mark_discarded(int arm) {
  ArmBelief& a = arms_.at(arm - 1);
  if (a.held) remove_part(a.held);
  a.held = 0;
  a.releasing = false;
  a.throw_state = ArmBelief::Throw::None;  // the throw is spent with its part
}

bool Belief::set_arm(int arm, bool gripping, const std::array<double, 7>& q,
                     const Eigen::Vector3d& tcp) {
  ArmBelief& a = arms_.at(arm - 1);
  const bool lost = a.gripping && !gripping && a.held != 0 && !a.releasing;
  a.gripping = gripping;
  a.q = q;
  a.tcp = tcp;
  if (gripping && a.held != 0 && !lost) {
    // Carried through a spot where a grip was lost before (a second later at the earliest):
    // no drop region there any more.
    const BeliefPart* held = find(a.held);
    for (DropSighting& d : drop_seen_)
      if (!d.refuted && held && d.type == held->type && time_ > d.time + 1.0 &&
          (tcp - d.at).norm() < options_.drop_radius)
        d.refuted = true;
  }
  if (lost) {
    ++a.drops;
    a.drop_at = tcp;
    const BeliefPart* held = find(a.held);
    a.drop_type = held ? held->type : std::string();
    if (held) drop_seen_.push_back({held->type, tcp, time_});
    remove_part(a.held);  // it fell somewhere: the cameras will tell where
    a.held = 0;
  }
  return lost;
}

void Belief::observe(const std::vector<sim::SensorReport>& reports) {
  for (const auto& r : reports) {
    switch (r.kind) {
      case sim::SensorKind::LogicalCamera: observe_camera(r); break;
      case sim::SensorKind::QualityControl: observe_quality(r); break;
      case sim::SensorKind::BreakBeam: beam_ = r.object_detected; break;
    }
  }
  // Belt parts predicted past the belt end are gone.
  std::erase_if(parts_, [&](const BeliefPart& p) {
    return p.where == Where::Belt && predicted(p).y() < L::kBeltYEnd;
  });
}

void Belief::observe_camera(const sim::SensorReport& r) {
  const double t = r.time;
  std::vector<bool> matched(parts_.size(), false);
  const std::array<bool, 3> away{false, agv_away(*this, 1), agv_away(*this, 2)};
  for (const auto& d : r.detections) {
    const Pose w = sim::to_world(r, d);
    int idx = 0;
    const Eigen::Vector3d rest = resting_point(w, d.type);
    const Where where = locate(rest, &idx);
    // The parts on a tray leaving with its AGV: not strays to fetch (matched to our parts
    // they moved beyond same_part_radius each tick, and every one seen again was a new part
    // that the other arm's kit then tried to take from the departing tray).
    if (where == Where::Tray && away.at(static_cast<std::size_t>(idx))) continue;
    const bool on_surface = where != Where::Unknown &&
                            rest.z() - surface_z(where) <= options_.surface_tolerance;
    // A known part resting where it was seen is that part, whatever the cups do: first, so that
    // a placed neighbour seen under the cup placing the next part beside it is neither taken for
    // the held part nor skipped (skipped for forget_after, it was forgotten and re-detected as
    // a stranger on our tray, then thrown away as unwanted).
    int best = -1;
    if (on_surface) {
      double best_d = 1e9;
      for (std::size_t i = 0; i < parts_.size(); ++i) {
        const BeliefPart& p = parts_[i];
        if (p.type != d.type || p.where == Where::Held || matched[i]) continue;
        const double radius = (p.where == Where::Belt || where == Where::Belt)
                                  ? options_.belt_radius
                                  : options_.same_part_radius;
        const double dist = (predicted(p, t) - w.xyz).norm();
        if (dist <= radius && dist < best_d) {
          best = static_cast<int>(i);
          best_d = dist;
        }
      }
    }
    if (best < 0) {
      // The part a gripping arm holds, seen in the air: where it sits under the cup.
      bool held_seen = false;
      for (std::size_t i = 0; i < arms_.size(); ++i) {
        ArmBelief& a = arms_[i];
        const BeliefPart* h = a.held ? find(a.held) : nullptr;
        if (!a.gripping || !h || h->type != d.type) continue;
        if (!under_cup(a, w.xyz)) continue;
        const Eigen::Vector3d rel = w.xyz - a.tcp;
        // The cup turns during transits (joint-space paths, move_home): the part is seen in the
        // cup's yaw now (forward kinematics of the measured joints), not the grasp's yaw.
        const Eigen::Matrix3d R = cup_pose(i, a.q).linear();
        if (R(2, 2) > -0.995) continue;  // cup tilted (> ~0.1 rad): the xy offset is ill-defined
        const double cup_yaw = std::atan2(R(1, 0), R(0, 0));
        const double c = std::cos(-cup_yaw), s = std::sin(-cup_yaw);
        a.held_offset = Eigen::Vector2d(c * rel.x() - s * rel.y(), s * rel.x() + c * rel.y());
        // The part's yaw as if the cup were at grip_yaw (what the place's cup_for expects).
        a.held_yaw = wrap_angle(w.rpy.z() - cup_yaw + a.grip_yaw);
        a.offset_seen = true;
        held_seen = true;
      }
      if (held_seen) continue;
      if (!on_surface) continue;  // in the air, on the floor: not pickable
      // A part held (or just being lifted) by a gripping arm is not a new part.
      bool near_cup = false;
      for (const auto& a : arms_)
        if ((a.gripping || a.releasing) && (a.tcp - w.xyz).norm() < 0.12) near_cup = true;
      if (near_cup) continue;
      BeliefPart p;
      p.id = next_id_++;
      p.type = d.type;
      p.pose = w;
      p.where = where;
      p.bin = where == Where::Bin ? idx : 0;
      p.agv = where == Where::Tray ? idx : 0;
      p.seen_at = t;
      if (where == Where::Belt) note_belt_sighting(p.type, w, t);
      parts_.push_back(p);
      matched.push_back(true);
      continue;
    }
    BeliefPart& p = parts_[best];
    matched[best] = true;
    p.pose = w;
    p.seen_at = t;
    if (p.where != where) p.ours = false;
    p.where = where;
    p.bin = where == Where::Bin ? idx : 0;
    p.agv = where == Where::Tray ? idx : 0;
  }
  // Parts that this camera should see but did not, for a while: gone.
  const sim::LogicalCameraSpec* spec = camera_spec(r.sensor);
  if (!spec) return;
  std::vector<int> gone;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const BeliefPart& p = parts_[i];
    if (matched[i] || p.where == Where::Held || p.reserved) continue;
    if (!spec->sees(predicted(p, t))) continue;
    if (t - p.seen_at > options_.forget_after) gone.push_back(p.id);
  }
  for (int id : gone) remove_part(id);
}

void Belief::observe_quality(const sim::SensorReport& r) {
  for (const auto& d : r.detections) {
    const Pose w = sim::to_world(r, d);
    BeliefPart* best = nullptr;
    double best_d = options_.qc_radius;
    for (auto& p : parts_) {
      if (p.where != Where::Tray) continue;
      // In 3D: the sensor also sees a faulty part carried over the tray. Matched in the plane,
      // a held disk 12 cm above the tray marked the pulley below it faulty (ARIAC 2019
      // qual_b_3 seed 1: the kit, complete, was then left for a discard it did not need).
      const double dist = (p.pose.xyz - w.xyz).norm();
      if (dist <= best_d) {
        best = &p;
        best_d = dist;
      }
    }
    if (best) {
      best->faulty = true;
      continue;
    }
    // A faulty part carried into the sensor's view: the held part of a gripping cup right
    // above the detection (as observe_camera places a held part: within 10 cm in the plane,
    // at most 10 cm below the cup).
    for (const auto& a : arms_) {
      BeliefPart* h = a.gripping && a.held ? find(a.held) : nullptr;
      if (h && under_cup(a, w.xyz)) h->faulty = true;
    }
  }
}

void Belief::announce(const orders::Order& order) {
  orders.push_back(order);
  const std::string root = order.replaces.empty() ? sim::base_order_id(order) : order.replaces;
  std::vector<Kit> old;
  for (auto& k : kits) {
    if (k.root == root && !k.cancelled && !k.delivered) {
      k.cancelled = true;
      old.push_back(k);
    }
  }
  for (int s = 0; s < order.shipment_count; ++s) {
    Kit k;
    k.order = order.id;
    k.root = root;
    k.shipment = s;
    k.destination = s < static_cast<int>(order.destinations.size()) ? order.destinations[s] : "any";
    for (const auto& p : order.products) {
      Slot sl;
      sl.product = p;
      k.slots.push_back(std::move(sl));
    }
    // Rework: keep the tray of the replaced kit when its AGV is still allowed.
    for (const auto& o : old) {
      if (o.shipment != s || o.agv == 0) continue;
      const std::string want = fmt::format("agv{}", o.agv);
      if (k.destination == "any" || k.destination == want) k.agv = o.agv;
    }
    // Delivered shipments of the replaced order stay delivered where the rules keep them.
    if (!options_.updates_restart_orders)
      for (const auto& d : deliveries)
        if (d.root == root && d.shipment == s) k.delivered = k.finished = true;
    kits.push_back(std::move(k));
  }
}

Kit* Belief::kit(const std::string& order, int shipment) {
  for (auto& k : kits)
    if ((k.order == order || k.root == order) && k.shipment == shipment && !k.cancelled) return &k;
  return nullptr;
}

const Kit* Belief::kit(const std::string& order, int shipment) const {
  return const_cast<Belief*>(this)->kit(order, shipment);
}

bool Belief::has_live_kit(const std::string& order) const {
  return std::any_of(kits.begin(), kits.end(), [&](const Kit& k) { return k.live_for(order); });
}

bool Belief::pausing(const std::string& order) const {
  for (const auto& p : paused) {
    if (p == order) return true;
    for (const auto& k : kits)
      if (k.order == order && k.root == p) return true;
  }
  return false;
}

void Belief::note_belt_sighting(const std::string& type, const Pose& world, double t) {
  const Eigen::Vector3d origin = L::belt_origin();
  const double arrival = t - (origin.y() - world.xyz.y()) / options_.belt_speed;
  for (const BeltSighting& s : sightings_)
    if (s.type == type && std::abs(s.arrival - arrival) < 1.0) return;  // re-seen, not new
  BeltSighting s;
  s.type = type;
  s.arrival = arrival;
  s.pose = world;
  s.pose.xyz -= origin;
  s.pose.xyz.y() = 0.0;
  sightings_.push_back(std::move(s));
}

std::vector<ExpectedArrival> Belief::belt_prior(double from, double until) const {
  std::map<std::string, std::vector<const BeltSighting*>> by_type;
  for (const BeltSighting& s : sightings_) by_type[s.type].push_back(&s);
  std::vector<ExpectedArrival> out;
  for (auto& [type, seen] : by_type) {
    const std::size_t n = seen.size();
    if (n < 2) continue;
    std::sort(seen.begin(), seen.end(),
              [](const BeltSighting* a, const BeltSighting* b) { return a->arrival < b->arrival; });
    // Least squares a_j = c + j P over j = 0..n-1.
    double sj = 0, sa = 0, sjj = 0, sja = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double a = seen[j]->arrival;
      sj += j, sa += a, sjj += double(j) * j, sja += j * a;
    }
    const double period = (n * sja - sj * sa) / (n * sjj - sj * sj);
    const double c = (sa - period * sj) / n;
    if (!(period > 1.0)) continue;  // a burst, not a stream: no period to extrapolate
    double sd = 0.25 * period;
    if (n > 2) {
      double ss = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const double r = seen[j]->arrival - (c + period * j);
        ss += r * r;
      }
      sd = std::sqrt(ss / double(n - 2));
    }
    sd = std::max(sd, options_.arrival_sd_min);
    // An expected arrival that would have been seen by now (2 sd late, plus the ride from the
    // belt's start to the belt camera) but was not: the stream has ended (finite cycles).
    const double seen_lag = (L::kBeltYStart - L::kBeltCameraY) / options_.belt_speed;
    const double last = seen.back()->arrival;
    std::size_t j = n;  // the first arrival not seen yet (those before it were: jitter reorders)
    while (c + period * double(j) <= last + 0.5 * period) ++j;
    if (c + period * double(j) + 2.0 * sd + seen_lag < time_) continue;
    for (;; ++j) {
      const double mean = c + period * double(j);
      if (mean > until) break;
      if (mean >= from - 2.0 * sd) out.push_back({type, mean, sd, seen.back()->pose});
    }
  }
  std::sort(out.begin(), out.end(), [](const ExpectedArrival& a, const ExpectedArrival& b) {
    return a.mean != b.mean ? a.mean < b.mean : a.type < b.type;
  });
  return out;
}

std::string Belief::describe() const {
  std::map<std::string, int> by_where;
  for (const auto& p : parts_) ++by_where[to_string(p.where)];
  std::string s = fmt::format("t={:.2f} parts={}", time_, parts_.size());
  for (const auto& [w, n] : by_where) s += fmt::format(" {}={}", w, n);
  if (blackout_) s += " blackout";
  return s;
}

}  // namespace raekit::domain
