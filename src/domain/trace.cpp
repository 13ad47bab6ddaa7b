#include "raekit/domain/trace.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace raekit::domain {

using nlohmann::json;

JsonlTrace::JsonlTrace(const std::string& path, std::function<double()> clock)
    : clock_(std::move(clock)) {
  if (path.empty()) return;
  out_ = std::make_unique<std::ofstream>();
  buffer_.resize(1 << 20);
  out_->rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  out_->open(path, std::ios::out | std::ios::trunc);
  if (!*out_) {
    out_.reset();
    throw std::runtime_error(fmt::format("{}: cannot open trace for writing", path));
  }
}

JsonlTrace::~JsonlTrace() { close(); }

void JsonlTrace::close() {
  if (!out_) return;
  out_->flush();
  out_->close();
  out_.reset();
}

void JsonlTrace::write(json j) {
  if (!out_) return;
  (*out_) << j.dump() << '\n';
  ++lines_;
}

void JsonlTrace::event(const std::string& name, json fields) {
  if (!out_) return;
  json j = {{"k", "event"}, {"t", clock_()}, {"event", name}};
  for (auto& [k, v] : fields.items()) j[k] = v;
  write(std::move(j));
}

void JsonlTrace::on_stack_start(acting::StackId stack, const acting::Task& task, bool is_event) {
  write({{"k", "stack_start"}, {"t", clock_()}, {"stack", stack}, {"task", task.to_string()},
         {"is_event", is_event}});
}

void JsonlTrace::on_spawn(acting::StackId parent, acting::StackId child,
                          const acting::Task& task) {
  write({{"k", "spawn"}, {"t", clock_()}, {"stack", parent}, {"child", child},
         {"task", task.to_string()}});
}

void JsonlTrace::on_decision(acting::StackId stack, const acting::Task& task,
                             const std::vector<acting::MethodInstance>& candidates,
                             std::size_t chosen, const acting::ChoiceContext& context) {
  if (!out_) return;
  json c = json::array();
  for (const auto& m : candidates) c.push_back(m.to_string());
  write({{"k", "decision"},
         {"t", clock_()},
         {"stack", stack},
         {"task", task.to_string()},
         {"candidates", c},
         {"chosen", candidates.at(chosen).to_string()},
         {"decision", context.decision},
         {"depth", context.depth},
         {"retry", context.retry}});
}

void JsonlTrace::on_command_start(acting::StackId stack, const acting::Command& command,
                                  acting::CommandId id) {
  write({{"k", "command_start"}, {"t", clock_()}, {"stack", stack}, {"id", id},
         {"command", command.to_string()}});
}

void JsonlTrace::on_command_end(acting::StackId stack, const acting::Command& command,
                                acting::CommandId id, const acting::CommandStatus& status) {
  if (!out_) return;
  json r = json::array();
  for (const auto& v : status.result) r.push_back(v.to_string());
  write({{"k", "command_end"},
         {"t", clock_()},
         {"stack", stack},
         {"id", id},
         {"command", command.to_string()},
         {"status", acting::to_string(status.state)},
         {"reason", status.reason},
         {"cost", status.cost},
         {"result", r}});
}

void JsonlTrace::on_retry(acting::StackId stack, const acting::Task& task,
                          const acting::MethodInstance& method, const std::string& reason) {
  write({{"k", "retry"}, {"t", clock_()}, {"stack", stack}, {"task", task.to_string()},
         {"method", method.to_string()}, {"reason", reason}});
}

void JsonlTrace::on_stack_done(acting::StackId stack, const acting::Task& task, bool success,
                               const std::string& reason) {
  write({{"k", "stack_done"}, {"t", clock_()}, {"stack", stack}, {"task", task.to_string()},
         {"success", success}, {"reason", reason}});
}

}  // namespace raekit::domain
