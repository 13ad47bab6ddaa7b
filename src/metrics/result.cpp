#include "raekit/metrics/result.hpp"

#include <fmt/core.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "raekit/common/atomic_file.hpp"
#include "raekit/common/json_numbers.hpp"

namespace raekit::metrics {

namespace {

std::string by_type(const std::map<std::string, int>& m) {
  std::string s;
  for (const auto& [type, n] : m) s += fmt::format("{}{} x{}", s.empty() ? "" : ", ", type, n);
  return s;
}

}  // namespace

void RunResult::finalize() { efficiency = (success && cost > 0.0) ? 1.0 / cost : 0.0; }

std::vector<std::string> lost_points(const ShipmentScore& s) {
  std::vector<std::string> out;
  const std::string who = fmt::format("{} shipment {}", s.order_id, s.shipment_index);
  if (!s.delivered) {
    out.push_back(fmt::format("{}: never delivered (-{})", who, s.max()));
    return out;
  }
  if (s.wrong_agv) {
    if (s.destination != "agv1" && s.destination != "agv2" && s.destination != "any")
      out.push_back(fmt::format("{}: unknown destination '{}' scores 0 (-{})", who,
                                s.destination, s.max()));
    else if (s.agv == 0)
      out.push_back(fmt::format("{}: delivered on neither AGV's tray, wanted {} (-{})", who,
                                s.destination, s.max()));
    else
      out.push_back(fmt::format("{}: delivered on agv{}, wanted {} (-{})", who, s.agv,
                                s.destination, s.max()));
    return out;
  }
  if (s.faulty_removed > 0)
    out.push_back(fmt::format("{}: {} faulty part(s) removed ({}); no all-products bonus", who,
                              s.faulty_removed, by_type(s.faulty_by_type)));
  if (s.missing > 0)
    out.push_back(fmt::format("{}: {} part(s) missing ({})", who, s.missing,
                              by_type(s.missing_by_type)));
  if (s.unwanted > 0)
    out.push_back(fmt::format("{}: {} unwanted part(s) ({}); no all-products bonus", who,
                              s.unwanted, by_type(s.unwanted_by_type)));
  if (s.misplaced > 0) {
    // Which part and by how much (the scorer's nearest unmatched part of the target's type).
    std::string detail;
    for (const auto& m : s.pose_misses)
      detail += fmt::format(
          "; {} target ({:.3f}, {:.3f}): part at ({:.3f}, {:.3f}), off by "
          "{:.3f} m, yaw {:+.3f} rad, tilt {:.3f} rad, |q.q| {:.3f}",
          m.type, m.target.x(), m.target.y(), m.part.x(), m.part.y(), m.xy_error, m.yaw_error,
          m.tilt_error, m.dot);
    out.push_back(fmt::format("{}: {} part(s) outside the pose tolerance (-{}){}", who, s.misplaced,
                              s.misplaced, detail));
  }
  return out;
}

void apply_score(RunResult& r, const TrialScore& score) {
  r.score = score.total;
  r.max_score = score.max;
  r.arm_collision = score.arm_collision;
  r.scoring_rules = to_string(score.rules);
  r.success = score.complete();
  r.shipments = nlohmann::json::array();
  r.lost.clear();
  if (score.arm_collision)
    r.lost.push_back(fmt::format("arm-arm collision: the trial scores 0 (-{})", score.max));
  for (const auto& o : score.orders)
    for (const auto& s : o.shipments) {
      r.shipments.push_back(to_json(s));
      for (auto& line : lost_points(s)) r.lost.push_back(std::move(line));
    }
  r.warnings.insert(r.warnings.end(), score.warnings.begin(), score.warnings.end());
  r.finalize();
}

void to_json(nlohmann::json& j, const RunResult& r) {
  j = nlohmann::json{
      {"schema", kResultSchema},
      {"order", r.order},
      {"engine", r.engine},
      {"seed", r.seed},
      {"success", r.success},
      {"score", r.score},
      {"max_score", r.max_score},
      {"achievable_score", r.achievable_score},
      {"arm_collision", r.arm_collision},
      {"scoring_rules", r.scoring_rules},
      {"sim_time", r.sim_time},
      {"wall_time", r.wall_time},
      {"cost", r.cost},
      {"efficiency", r.efficiency},
      {"retries", r.retries},
      {"failed_commands", r.failed_commands},
      {"planning_time", r.planning_time},
      {"rollouts", r.rollouts},
      {"decisions", r.decisions},
      {"planned_decisions", r.planned_decisions},
      {"peak_rss_mb", r.peak_rss_mb},
      {"arm1_busy", r.arm1_busy},
      {"arm2_busy", r.arm2_busy},
      {"threads", r.threads},
      {"physics", r.physics},
      {"kits", r.kits},
      {"stock_spare", r.stock_spare},
      {"flip_tries", r.flip_tries},
      {"reclaim", r.reclaim},
      {"stopped", r.stopped},
      {"shipments", r.shipments},
      {"lost", r.lost},
      {"lost_by_cause", r.lost_by_cause},
      {"recoveries", r.recoveries},
      {"warnings", r.warnings},
  };
  if (!r.artifacts.empty()) j["artifacts"] = r.artifacts;  // added later, only when there are any
}

void from_json(const nlohmann::json& j, RunResult& r) {
  try {
    if (!j.is_object()) throw std::invalid_argument("result JSON: not an object");
    int schema = 0;
    get_int(j, "schema", schema);
    if (schema != kResultSchema)
      throw std::invalid_argument(
          fmt::format("result JSON: schema {} (this build reads {})", schema, kResultSchema));
    RunResult x;
    j.at("order").get_to(x.order);
    j.at("engine").get_to(x.engine);
    get_int(j, "seed", x.seed);
    j.at("success").get_to(x.success);
    get_int(j, "score", x.score);
    get_int(j, "max_score", x.max_score);
    j.at("arm_collision").get_to(x.arm_collision);
    x.achievable_score = value_int(j, "achievable_score", -1);  // added later, like scoring_rules
    // Added after schema 1 was fixed: results written before it have none.
    x.scoring_rules = j.value("scoring_rules", std::string());
    j.at("sim_time").get_to(x.sim_time);
    j.at("wall_time").get_to(x.wall_time);
    j.at("cost").get_to(x.cost);
    j.at("efficiency").get_to(x.efficiency);
    get_int(j, "retries", x.retries);
    get_int(j, "failed_commands", x.failed_commands);
    j.at("planning_time").get_to(x.planning_time);
    get_int(j, "rollouts", x.rollouts);
    get_int(j, "decisions", x.decisions);
    x.planned_decisions = value_int(j, "planned_decisions", 0L);  // added later
    x.peak_rss_mb = j.value("peak_rss_mb", 0.0);
    x.arm1_busy = j.value("arm1_busy", -1.0);  // added later
    x.arm2_busy = j.value("arm2_busy", -1.0);
    get_int(j, "threads", x.threads);
    x.physics = j.value("physics", nlohmann::json::object());  // added later
    x.kits = j.value("kits", std::string());                      // added later
    x.stock_spare = value_int(j, "stock_spare", -1);                 // added later
    x.flip_tries = value_int(j, "flip_tries", -1);                   // added later
    x.reclaim = value_int(j, "reclaim", -1);                         // added later
    x.stopped = j.value("stopped", std::string());                // added later
    x.shipments = j.at("shipments");
    if (!x.shipments.is_array()) throw std::invalid_argument("result JSON: shipments not an array");
    j.at("lost").get_to(x.lost);
    if (const auto it = j.find("lost_by_cause"); it != j.end()) x.lost_by_cause = json_int_map(*it);
    if (const auto it = j.find("recoveries"); it != j.end()) x.recoveries = json_int_map(*it);
    j.at("warnings").get_to(x.warnings);
    x.artifacts = j.value("artifacts", nlohmann::json::object());  // added later
    if (!x.artifacts.is_object()) throw std::invalid_argument("result JSON: artifacts not an object");
    r = std::move(x);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(fmt::format("result JSON: {}", e.what()));
  }
}

nlohmann::json to_json(const RunResult& r) {
  nlohmann::json j;
  to_json(j, r);
  return j;
}

RunResult run_result_from_json(const nlohmann::json& j) {
  RunResult r;
  from_json(j, r);
  return r;
}

void write_result_atomic(const std::filesystem::path& path, const RunResult& r) {
  write_file_atomic(path, to_json(r).dump(2) + "\n");
}

RunResult read_result(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(fmt::format("{}: {}", path.string(), e.what()));
  }
  try {
    return run_result_from_json(j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", path.string(), e.what()));
  }
}

}  // namespace raekit::metrics
