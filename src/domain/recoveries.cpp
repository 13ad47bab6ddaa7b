#include "raekit/domain/recoveries.hpp"

namespace raekit::domain {

void RecoveryCounter::on_decision(acting::StackId stack, const acting::Task&,
                                  const std::vector<acting::MethodInstance>& candidates,
                                  std::size_t chosen, const acting::ChoiceContext& context) {
  if (context.retry) count(stack, "retry " + candidates.at(chosen).method);
}

void RecoveryCounter::on_assign(acting::StackId stack, const std::string& label) {
  const std::string prefix = kRecoveryLabel;
  if (label.rfind(prefix, 0) == 0) count(stack, label.substr(prefix.size()));
}

void RecoveryCounter::count(acting::StackId stack, const std::string& kind) {
  ++counts_[kind];
  trace_.event("recovery", {{"kind", kind}, {"stack", stack}});
}

}  // namespace raekit::domain
