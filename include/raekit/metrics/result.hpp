#pragma once
/// The record of one run (one trial, one engine, one seed): what the CLI writes as result JSON.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "raekit/metrics/scorer.hpp"

namespace raekit::metrics {

/// Version of the result JSON layout (`schema` key); from_json rejects other versions.
inline constexpr int kResultSchema = 1;

/// One run's result.
struct RunResult {
  std::string order;            ///< path of the trial file
  std::string engine;           ///< e.g. "rae", "rae-plan"
  std::uint64_t seed = 0;
  bool success = false;         ///< every shipment delivered with full score (and no collision)
  int score = 0;                ///< weighted trial score
  int max_score = 0;            ///< weighted maximum
  /// What a perfect agent could score with the parts that exist (metrics/achievable.hpp); -1:
  /// unknown (results written before the field existed).
  int achievable_score = -1;
  bool arm_collision = false;
  std::string scoring_rules;    ///< which ARIAC year's rules scored it ("ariac2019"); "" unknown
  double sim_time = 0.0;        ///< s of simulated time
  double wall_time = 0.0;       ///< s of wall-clock time
  double cost = 0.0;            ///< the engine's cost of the run (domain-defined, > 0)
  double efficiency = 0.0;      ///< 1 / cost on success, 0 otherwise (see finalize())
  int retries = 0;
  int failed_commands = 0;
  double planning_time = 0.0;   ///< s of wall time spent planning
  long rollouts = 0;
  long decisions = 0;
  long planned_decisions = 0;   ///< decisions that ran rollouts (more than one candidate)
  /// Peak resident memory of the process that ran it (MiB; getrusage's ru_maxrss); 0 unknown.
  double peak_rss_mb = 0.0;
  /// Each arm's busy fraction: sim seconds with a command running on the arm (a motion, a
  /// suction switch) over the run's sim time; -1: unknown (written before the fields existed).
  double arm1_busy = -1.0;
  double arm2_busy = -1.0;
  int threads = 1;
  /// The physics that ran it ({"timestep": s, "sleep": bool}; domain::PhysicsOptions); empty:
  /// unknown (written before the field existed: timestep 0.002 s, no sleep).
  nlohmann::json physics = nlohmann::json::object();
  /// How an order's kits on both AGVs were built: "at-once" (an arm each) or "one-at-a-time"
  /// (domain::MethodOptions::kits_at_once); "": unknown (written before the field existed:
  /// one at a time).
  std::string kits;
  /// Belt parts of a type no live kit wants that idle arms store in bins (domain::MethodOptions::
  /// stock_spare; 0: no stocking); -1: unknown (written before the field existed: no stocking).
  int stock_spare = -1;
  /// MethodOptions::flip_tries of the run (0: flipped targets placed upright); -1: unknown
  /// (written before the field existed: no flips).
  int flip_tries = -1;
  /// MethodOptions::reclaim of the run (1 on, 0 off); -1: unknown (results written before it)
  int reclaim = -1;
  /// Why the run loop stopped before the trial's end: "max_wall" (raekit run --max-wall: the
  /// wall-clock cap), "max_time" (the sim-time cap), "unstable" (the physics); "": it ran to
  /// its end (every order done, or the time limit). Older results have none: "".
  std::string stopped;
  nlohmann::json shipments = nlohmann::json::array();  ///< to_json(ShipmentScore) of each
  std::vector<std::string> lost;      ///< what was lost and why, one line each
  /// Points short of achievable_score by cause (metrics/lost.hpp); empty when unknown or none.
  std::map<std::string, int> lost_by_cause;
  /// Recoveries by kind (domain/recoveries.hpp: "retry <method>", "back out of a start in
  /// collision", "physics re-seat": a part re-seated after a bad acceleration); empty: none.
  std::map<std::string, int> recoveries;
  std::vector<std::string> warnings;
  /// Files the run wrote besides the result, for reports (`raekit report`); empty: none, and then
  /// not written. Keys: "trace", "video", "frames" (paths as given to `raekit run`) and
  /// "tray_shots": [{"agv", "order", "shipment", "time", "path", "ghosts"}], one PNG of each tray
  /// at each delivery (`--tray-shots DIR`; "ghosts": how many target ghosts were in each state,
  /// {"right": 3, "wrong": 1}, render/ghosts.hpp). Not an outcome: sweeps' same-result test
  /// ignores it.
  nlohmann::json artifacts = nlohmann::json::object();

  /// efficiency = success && cost > 0 ? 1 / cost : 0.
  void finalize();
};

/// Fill score, max_score, success, arm_collision, shipments and `lost` from a trial score (the
/// `lost` lines: undelivered, wrong AGV, missing/unwanted/faulty parts, misplaced parts,
/// collision; the scorer's warnings are appended to `warnings`), then finalize().
void apply_score(RunResult& r, const TrialScore& score);

/// Lines explaining the points `s` lost (empty when complete).
[[nodiscard]] std::vector<std::string> lost_points(const ShipmentScore& s);

[[nodiscard]] nlohmann::json to_json(const RunResult& r);
/// Inverse of to_json. Throws std::invalid_argument on a wrong schema or a missing/mistyped key.
[[nodiscard]] RunResult run_result_from_json(const nlohmann::json& j);

/// nlohmann ADL hooks (so `json j = r; j.get<RunResult>()` work).
void to_json(nlohmann::json& j, const RunResult& r);
void from_json(const nlohmann::json& j, RunResult& r);

/// Write `r` as indented JSON to `path` atomically (raekit::write_file_atomic).
void write_result_atomic(const std::filesystem::path& path, const RunResult& r);
/// Read a result file. Throws std::runtime_error if unreadable, std::invalid_argument if invalid.
[[nodiscard]] RunResult read_result(const std::filesystem::path& path);

}  // namespace raekit::metrics
