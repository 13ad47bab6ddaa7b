#pragma once
/// trace.jsonl: one JSON object per line for every decision, command and event of a run.
/// Written through a buffered file and flushed at close(): a crash mid-run may lose the tail.
///
/// Lines ("k" is the kind; "t" the sim time):
///   {"k":"stack_start","t":..,"stack":1,"task":"fulfil_order(order_0)"}
///   {"k":"decision","t":..,"stack":1,"task":..,"candidates":[..],"chosen":"m_direct(1)","retry":false}
///   {"k":"command_start","t":..,"stack":1,"id":7,"command":"move_above(1, ...)"}
///   {"k":"command_end","t":..,"stack":1,"id":7,"command":..,"status":"done","reason":"","cost":2.1}
///   {"k":"retry","t":..,"stack":1,"task":..,"method":..,"reason":..}
///   {"k":"stack_done","t":..,"stack":1,"task":..,"success":true,"reason":""}
///   {"k":"event","t":..,"event":"announcement|blackout_start|blackout_end|delivery|drop|...",...}
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "raekit/acting/listener.hpp"

namespace raekit::domain {

/// An acting::Listener writing trace.jsonl (and a no-op when constructed without a path).
class JsonlTrace : public acting::Listener {
 public:
  /// `clock` gives the sim time stamped on each line. Throws std::runtime_error when `path`
  /// cannot be opened. An empty path writes nothing.
  JsonlTrace(const std::string& path, std::function<double()> clock);
  ~JsonlTrace() override;

  /// A domain event: {"k":"event","event":name, ...fields}.
  void event(const std::string& name, nlohmann::json fields = nlohmann::json::object());
  /// Flush and close (also done by the destructor).
  void close();
  [[nodiscard]] bool enabled() const { return static_cast<bool>(out_); }
  [[nodiscard]] std::size_t lines() const { return lines_; }

  void on_stack_start(acting::StackId stack, const acting::Task& task, bool is_event) override;
  void on_spawn(acting::StackId parent, acting::StackId child, const acting::Task& task) override;
  void on_decision(acting::StackId stack, const acting::Task& task,
                   const std::vector<acting::MethodInstance>& candidates, std::size_t chosen,
                   const acting::ChoiceContext& context) override;
  void on_command_start(acting::StackId stack, const acting::Command& command,
                        acting::CommandId id) override;
  void on_command_end(acting::StackId stack, const acting::Command& command, acting::CommandId id,
                      const acting::CommandStatus& status) override;
  void on_retry(acting::StackId stack, const acting::Task& task,
                const acting::MethodInstance& method, const std::string& reason) override;
  void on_stack_done(acting::StackId stack, const acting::Task& task, bool success,
                     const std::string& reason) override;

 private:
  void write(nlohmann::json j);
  std::unique_ptr<std::ofstream> out_;
  std::vector<char> buffer_;
  std::function<double()> clock_;
  std::size_t lines_ = 0;
};

}  // namespace raekit::domain
