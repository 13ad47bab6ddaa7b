#include "raekit/acting/listener.hpp"

namespace raekit::acting {
namespace {
std::string id(StackId s) { return std::to_string(s); }
}  // namespace

void TraceRecorder::on_stack_start(StackId stack, const Task& task, bool is_event) {
  lines_.push_back(id(stack) + " start " + task.to_string() + (is_event ? " event" : ""));
}

void TraceRecorder::on_spawn(StackId parent, StackId child, const Task& task) {
  lines_.push_back(id(parent) + " spawn " + id(child) + " " + task.to_string());
}

void TraceRecorder::on_decision(StackId stack, const Task& task,
                                const std::vector<MethodInstance>& candidates, std::size_t chosen,
                                const ChoiceContext&) {
  lines_.push_back(id(stack) + " decision " + task.to_string() + " -> " +
                   candidates[chosen].to_string() + " of " + std::to_string(candidates.size()));
}

void TraceRecorder::on_command_start(StackId stack, const Command& command, CommandId) {
  lines_.push_back(id(stack) + " command " + command.to_string());
}

void TraceRecorder::on_command_end(StackId stack, const Command& command, CommandId,
                                   const CommandStatus& status) {
  std::string line = id(stack) + " end " + command.to_string() + " " + to_string(status.state);
  if (!status.reason.empty()) line += ": " + status.reason;
  lines_.push_back(std::move(line));
}

void TraceRecorder::on_assign(StackId stack, const std::string& label) {
  lines_.push_back(id(stack) + " assign " + label);
}

void TraceRecorder::on_goal_skipped(StackId stack, const Task& task) {
  lines_.push_back(id(stack) + " skip " + task.to_string());
}

void TraceRecorder::on_retry(StackId stack, const Task& task, const MethodInstance& method,
                             const std::string& reason) {
  lines_.push_back(id(stack) + " retry " + task.to_string() + " " + method.to_string() + ": " +
                   reason);
}

void TraceRecorder::on_stack_done(StackId stack, const Task& task, bool success,
                                  const std::string& reason) {
  lines_.push_back(id(stack) + (success ? " success " + task.to_string()
                                        : " failure " + task.to_string() + ": " + reason));
}

std::vector<std::string> TraceRecorder::grep(const std::string& needle) const {
  std::vector<std::string> out;
  for (const std::string& l : lines_)
    if (l.find(needle) != std::string::npos) out.push_back(l);
  return out;
}

}  // namespace raekit::acting
