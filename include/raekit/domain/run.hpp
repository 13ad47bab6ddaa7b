#pragma once
/// One run of an order file: build the cell, step the World, feed the Belief, post the announced
/// orders to RAE, score the deliveries at the end (the ONLY ground-truth read, by the scorer).
#include <cstdint>
#include <functional>
#include <string>

#include "raekit/domain/methods.hpp"
#include "raekit/metrics/result.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::domain {

/// Options of a run.
struct RunOptions {
  std::string order;          ///< trial YAML path
  std::string engine = "rae"; ///< a registered engine (engines.hpp)
  std::uint64_t seed = 1;     ///< world, sensors, planner and selector seed
  std::string trace;          ///< trace.jsonl path ("" = none)
  bool quiet = false;         ///< no progress on stderr
  double max_time = 0.0;      ///< max simulated seconds (0: time limit + 5 s, or 1500 s)
  int order_retries = 2;      ///< fulfil_order re-posted this many times after a failure
  MethodOptions methods;      ///< tunables of the operational models
  /// Throws InputError for an empty order path, negative max_time or order_retries.
  void validate() const;
};

/// Callbacks for renderers and tools (they must not change results).
struct RunHooks {
  /// Called after every tick with the World and a one-line status.
  std::function<void(const sim::World&, const std::string& status)> on_tick;
};

/// Runs the order. Throws InputError for a bad order file or option (exit 2) and
/// std::runtime_error / std::exception for internal failures (exit 1).
[[nodiscard]] metrics::RunResult run_order(const RunOptions& options, const RunHooks& hooks = {});

}  // namespace raekit::domain
