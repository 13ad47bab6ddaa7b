#pragma once
/// The run's recoveries by kind (the result JSON's `recoveries`, issue 18): every way out of a
/// failure the acting took, named in the trace as it happens ({"k":"event","event":"recovery",
/// "kind":..}). Kinds:
///   "retry <method>"  a method chosen in Retry after another failed (m_place_again, m_recover,
///                     m_back_out, m_fill_again, m_leave_on_tray, m_give_up, ...);
///   "<what>"          a recovery step inside a method, reported as an assignment labelled
///                     "recovery: <what>" (motion()'s "back out of a start in collision");
/// and, added by run_order from the World, "physics re-seat".
#include <map>
#include <string>
#include <vector>

#include "raekit/acting/listener.hpp"
#include "raekit/domain/trace.hpp"

namespace raekit::domain {

/// The label prefix of an assignment that reports a recovery step (see above).
inline constexpr const char* kRecoveryLabel = "recovery: ";

class RecoveryCounter : public acting::Listener {
 public:
  /// `trace` receives one "recovery" event per recovery (may be a disabled trace).
  explicit RecoveryCounter(JsonlTrace& trace) : trace_(trace) {}

  void on_decision(acting::StackId stack, const acting::Task& task,
                   const std::vector<acting::MethodInstance>& candidates, std::size_t chosen,
                   const acting::ChoiceContext& context) override;
  void on_assign(acting::StackId stack, const std::string& label) override;

  /// Recoveries so far, by kind.
  [[nodiscard]] const std::map<std::string, int>& counts() const { return counts_; }

 private:
  void count(acting::StackId stack, const std::string& kind);
  JsonlTrace& trace_;
  std::map<std::string, int> counts_;
};

}  // namespace raekit::domain
