#include "raekit/exec/run_loop.hpp"

namespace raekit::exec {

sim::StepStatus RunLoop::step() {
  const auto s = world_.step();
  const auto reports = world_.take_sensor_reports();
  platform_.on_reports(reports);
  for (const auto& sink : sinks_) sink(reports);
  platform_.update();
  return s;
}

bool RunLoop::run_until(const std::function<bool()>& done, double max_seconds) {
  const double t0 = world_.time();
  while (!done()) {
    if (world_.time() - t0 >= max_seconds) return false;
    if (step() == sim::StepStatus::Unstable) return done();
  }
  return true;
}

acting::CommandStatus RunLoop::wait_for(acting::CommandId id, double max_seconds) {
  (void)run_until([&] { return platform_.status(id).state != acting::CommandState::running; },
                  max_seconds);
  return platform_.status(id);
}

}  // namespace raekit::exec
