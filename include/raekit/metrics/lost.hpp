#pragma once
/// Where the points went: a run's shortfall against the achievable score, by cause.
///
/// The shortfall of each shipment (the perfect agent's weighted points minus the run's, see
/// achievable.hpp) is split over what went wrong in it, in proportion to what each thing is
/// nominally worth: a wanted product the run did not place (presence + pose, 2020: + type)
/// takes the cause the agent noted for it (its `notes`, one per product given up: "order_0
/// shipment 1 part_2 (pulley_part): flipping not supported"); a part outside the pose tolerance
/// is "pose miss"; a faulty or unwanted part on the tray costs the bonus. A shipment lost as a
/// whole (wrong AGV, arm collision) has that cause. Products without a note take the order's
/// ("order abandoned" after "order_0: fulfilment failed: ..."), else "unstable physics" when
/// the run was stopped, else "not delivered" / "missing (no reason noted)". The parts are
/// rounded to whole points (largest remainder) so that they sum to the shortfall exactly.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "raekit/metrics/result.hpp"
#include "raekit/metrics/scorer.hpp"

namespace raekit::metrics {

/// The cause class of an agent's reason ("out of time", "no good part of this type available",
/// "gave up after 3 attempts", ...): one of "out of time", "no good part", "flipping",
/// "transfer failed", "sensor blackout", or "other".
[[nodiscard]] std::string cause_of_reason(const std::string& reason);

/// A product note "<order> shipment <k> <product> (<type>): <reason>" split up.
struct ProductNote {
  std::string root;  ///< the order's root id (updates stripped: "order_0")
  int shipment = 0;
  std::string type;
  std::string cause;  ///< cause_of_reason(reason)
};
/// The note parsed, or false when `note` is not a product note.
bool parse_product_note(const std::string& note, ProductNote& out);

/// Points lost against `perfect` (achievable_score's game) by cause; the values sum to
/// max(0, perfect.total - actual.total) whenever the run scored no more than the perfect agent
/// on any shipment. `notes`: the agent's (RunResult::lost before the scorer's lines).
[[nodiscard]] std::map<std::string, int> lost_by_cause(const TrialScore& actual,
                                                       const TrialScore& perfect,
                                                       const std::vector<std::string>& notes,
                                                       bool unstable);

/// lost_by_cause of a result written before results carried it, from what the result keeps: its
/// shipments' scores (shipment_score_from_json), its `lost` lines (the agent's notes are among
/// them; the scorer's lines are no product notes) and whether it says the run was stopped
/// unstable. `perfect`: achievable_score(...).game of its trial and seed. The order weights are
/// the perfect game's (the priorities of the same orders): when the shipments so weighted do not
/// add up to the result's score, nothing is derived (nullopt).
[[nodiscard]] std::optional<std::map<std::string, int>> lost_by_cause_of_result(
    const RunResult& r, const TrialScore& perfect);

}  // namespace raekit::metrics
