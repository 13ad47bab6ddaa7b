#pragma once
/// The achievable score of a trial: what a perfect agent could score given the parts that exist.
///
/// ARIAC's designers state it by hand in their perfect-shipment files ("Total score: 18" for
/// 2019 final_01); on trials with too few good parts it is below the nominal maximum. Here it is
/// computed from the trial and its part instances (ground truth: this is a yardstick for runs,
/// never an input of the agent):
/// - Orders: every order and update the trial can announce within its time limit (an order
///   announced by time at or after the limit never comes; one announced by wanted or unwanted
///   products is assumed to come, after the time-announced ones), scored by the trial year's
///   rules (score_game: priorities, updates restarting their order's clock).
/// - Supply per kind (type and colour): the non-faulty parts in bins, models_to_spawn (trays
///   included) and on the belt arriving before the time limit. Every part may serve any one
///   product of its kind.
/// - The perfect agent places each product it has a part for exactly on its target, on the
///   right AGV, after its order's latest announcement. Where a kind is short it chooses which
///   products to leave empty so that the total is largest: it tries every set of shipments to
///   complete (the bonus needs all of a shipment's products), fills the rest by priority, and
///   keeps the best. Exact for the point rules of every year (a product point never depends on
///   another shipment), except 2020's colour-blind type point, which a part of another colour
///   could still earn (not counted: the perfect agent does not deliver wrong colours).
#include <string>
#include <vector>

#include "raekit/metrics/scorer.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/trial.hpp"

namespace raekit::metrics {

/// One product kind the trial's orders want more of than exist.
struct Shortage {
  std::string kind;  ///< ARIAC type name ("gear_part", 2020: "gear_part_red")
  int wanted = 0;    ///< over every shipment of every order that comes
  int available = 0; ///< non-faulty parts of the kind in the trial
};

/// The achievable score and why it is below the maximum.
struct Achievable {
  int score = 0;  ///< the best total a perfect agent can reach
  int max = 0;    ///< the nominal maximum of the same orders (score_game's TrialScore::max)
  std::vector<Shortage> shortages;  ///< kinds in short supply (empty: score == max)
  /// The perfect agent's scored game (which shipments it completes, per shipment points).
  TrialScore game;
};

/// The achievable score of `t` with parts `parts` (plan_parts(t, seed), or nominal_parts(t) with
/// resolve_faulty applied), under `opt` (its `rules` are replaced by the trial year's).
[[nodiscard]] Achievable achievable_score(const orders::Trial& t,
                                          const std::vector<orders::PartInstance>& parts,
                                          ScoreOptions opt = {});

/// The rules ARIAC's scorer of `year` used (2017..2020; other years: 2019's).
[[nodiscard]] ScoreRules rules_of_year(int year);

}  // namespace raekit::metrics
