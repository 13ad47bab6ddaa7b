#pragma once
/// The run loop of the simulated cell: the ONE consumer of World::take_sensor_reports(). Each
/// step() advances the World one control period, takes the reports of that period once and
/// forwards them to the platform (sense commands) and to every subscriber (the agent's belief),
/// then lets the platform advance its commands.
#include <functional>
#include <vector>

#include "raekit/exec/platform.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::exec {

/// Receives the sensor reports of one period.
using ReportSink = std::function<void(const std::vector<sim::SensorReport>&)>;

class RunLoop {
 public:
  RunLoop(sim::World& world, CellPlatform& platform) : world_(world), platform_(platform) {}
  /// Forward every period's reports to `sink` too (called in subscription order).
  void subscribe(ReportSink sink) { sinks_.push_back(std::move(sink)); }
  /// World::step(), forward the reports, CellPlatform::update().
  sim::StepStatus step();
  /// Step until `done()` holds (checked before each step), `max_seconds` of simulated time have
  /// passed, or the simulation becomes unstable. Returns whether done() held.
  bool run_until(const std::function<bool()>& done, double max_seconds);
  /// Step until command `id` is no longer running (or max_seconds). Returns its status.
  acting::CommandStatus wait_for(acting::CommandId id, double max_seconds = 120.0);

 private:
  sim::World& world_;
  CellPlatform& platform_;
  std::vector<ReportSink> sinks_;
};

}  // namespace raekit::exec
