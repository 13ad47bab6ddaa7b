#pragma once
/// Transfer timing from run traces (`raekit run --trace`): how long the simulated cell takes to
/// move one part from where it lies to its slot, and where that time goes. `raekit transfers`
/// prints it; `scripts/bench_transfer` runs a fixed set of trials and prints it (issue 19's
/// yardstick for a faster transfer).
///
/// A transfer is the span of one `transfer(order, shipment, slot)` task in its refinement stack:
/// from the decision that refines it to the next decision of that stack that starts other work
/// (`fill_slot`, `transfer`, `build_kit`, `deliver_kit`, `fulfil_order`), or the stack's end. It
/// includes the QC check of the placed part (and the discard of a faulty one), which follow the
/// transfer in the same slot. Its commands are split into phases by name and by where they fall
/// (before the grasp's approach, between it and the place's descent, after the release):
///
///   transit_to_part  move_above / move_home / rail before the approach (and clear_hands' moves)
///   approach         approach (down to the part)
///   grasp            suction before the descent (on, and the grip check)
///   lift             retreat while holding the part
///   transit_to_tray  move_above / move_home / rail while holding the part
///   place            descend_to (down to the release height)
///   release          suction from the descent on
///   retreat          retreat after the release
///   qc               sense (the QC sensor's reports)
///   discard          arm commands after a check_part decision (a faulty part thrown away)
///   wait             wait (belt parts, hand-off)
///   idle             the rest of the span: decisions, and waiting for the other arm
///
/// Planning is synchronous (no simulated time passes while a motion is planned); its wall time
/// is in the result JSON (`planning_time`), not here.
///
/// Kinds: `bin` and `belt` (by get_part's method: m_from_bin; m_from_belt or m_await_belt),
/// `tray` (m_from_tray: a part we did not put there), `relay` (m_relay: two arms and a hand-off
/// in a bin), `other` (no get_part decision: e.g. the transfer failed before choosing a part).
#include <array>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace raekit::metrics {

inline constexpr std::array<const char*, 12> kTransferPhases = {
    "transit_to_part", "approach", "grasp", "lift", "transit_to_tray", "place",
    "release",         "retreat",  "qc",    "discard", "wait", "idle"};

/// One transfer found in a trace.
struct Transfer {
  std::string kind;     ///< bin, belt, tray, relay, other
  std::string task;     ///< transfer(order, shipment, slot)
  double start = 0.0;   ///< simulated s
  double end = 0.0;
  bool placed = false;  ///< a release (suction off after a descent) happened in the span
  std::map<std::string, double> phases;  ///< phase -> simulated s (absent: 0)
  [[nodiscard]] double duration() const { return end - start; }
};

/// The transfers of one trace (JSONL, one event per line, as domain::JsonlTrace writes it).
/// Throws InputError("trace", line, ...) for a line that is not a JSON object with "k".
[[nodiscard]] std::vector<Transfer> transfers_of_trace(std::istream& in,
                                                       const std::string& name = "trace");

/// Median and 95th percentile (linear interpolation between order statistics) of a sample;
/// both 0 for an empty sample.
struct Quantiles {
  int n = 0;
  double median = 0.0, p95 = 0.0, mean = 0.0;
};
[[nodiscard]] Quantiles quantiles(std::vector<double> v);

/// Per kind: the quantiles of the whole transfer (placed transfers only) and of each phase.
struct TransferStats {
  Quantiles total;
  std::map<std::string, Quantiles> phases;
};
[[nodiscard]] std::map<std::string, TransferStats> transfer_stats(
    const std::vector<Transfer>& transfers);

/// The statistics as JSON: {kind: {n, median, p95, mean, phases: {phase: {median, p95, mean}}}}.
[[nodiscard]] nlohmann::json to_json(const std::map<std::string, TransferStats>& stats);

}  // namespace raekit::metrics
