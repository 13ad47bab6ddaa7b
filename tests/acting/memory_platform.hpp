#pragma once
// A pure in-memory execution platform for tests: a command runs for a scripted number of status
// polls (one poll per Progress of its stack), then succeeds or fails as scripted, applying its
// effect to the state on success.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "raekit/acting/platform.hpp"
#include "raekit/acting/state.hpp"

namespace raekit::acting::testing {

class MemoryPlatform : public Platform {
 public:
  using Effect = std::function<void(State&, const Command&)>;
  /// Decides at start whether a command will fail: a reason, or nullopt to succeed.
  using FailWhen = std::function<std::optional<std::string>(const Command&, const State&)>;

  explicit MemoryPlatform(State& state) : state_(state) {}

  /// Commands named `name` report running for `polls` status polls before finishing.
  void set_duration(const std::string& name, int polls) { duration_[name] = polls; }
  /// Cost reported by commands named `name` (default 1).
  void set_cost(const std::string& name, double cost) { cost_[name] = cost; }
  /// The next `count` starts of `name` fail with `reason`.
  void fail_next(const std::string& name, std::string reason, int count = 1) {
    for (int i = 0; i < count; ++i) fail_queue_[name].push_back(reason);
  }
  /// Every start of `name` fails with `reason`.
  void fail_always(const std::string& name, std::string reason) {
    fail_when_[name] = [reason](const Command&, const State&) { return reason; };
  }
  /// Starts of `name` fail when `f` says so.
  void fail_when(const std::string& name, FailWhen f) { fail_when_[name] = std::move(f); }
  /// On success, `effect` is applied to the state.
  void on_done(const std::string& name, Effect effect) { effects_[name] = std::move(effect); }

  CommandId start(const Command& command) override {
    Run run;
    run.command = command;
    run.duration = duration_.count(command.name) ? duration_[command.name] : 0;
    auto q = fail_queue_.find(command.name);
    if (q != fail_queue_.end() && !q->second.empty()) {
      run.failure = q->second.front();
      q->second.erase(q->second.begin());
    } else if (auto w = fail_when_.find(command.name); w != fail_when_.end()) {
      run.failure = w->second(command, state_);
    }
    runs_.push_back(run);
    started_.push_back(command.to_string());
    return runs_.size();  // ids from 1
  }

  CommandStatus status(CommandId id) override {
    Run& run = runs_.at(id - 1);
    ++run.polls;
    const double cost = cost_.count(run.command.name) ? cost_[run.command.name] : 1.0;
    if (run.final) return *run.final;
    if (run.polls <= run.duration) return {CommandState::running, "", cost * run.polls};
    CommandStatus s;
    s.cost = cost * (run.duration + 1);
    if (run.failure) {
      s.state = CommandState::failed;
      s.reason = *run.failure;
    } else {
      s.state = CommandState::done;
      auto e = effects_.find(run.command.name);
      if (e != effects_.end()) e->second(state_, run.command);
    }
    run.final = s;
    return s;
  }

  void cancel(CommandId id) override {
    runs_.at(id - 1).final = CommandStatus{CommandState::failed, "cancelled", 0.0};
    cancelled_.push_back(id);
  }

  /// Ids of cancelled commands, in order.
  [[nodiscard]] const std::vector<CommandId>& cancelled() const { return cancelled_; }
  /// "name(args)" of every started command, in order.
  [[nodiscard]] const std::vector<std::string>& started() const { return started_; }
  /// Status polls of command `id` so far.
  [[nodiscard]] int polls(CommandId id) const { return runs_.at(id - 1).polls; }

 private:
  struct Run {
    Command command;
    int duration = 0;
    int polls = 0;
    std::optional<std::string> failure;
    std::optional<CommandStatus> final;
  };
  State& state_;
  std::map<std::string, int> duration_;
  std::map<std::string, double> cost_;
  std::map<std::string, std::vector<std::string>> fail_queue_;
  std::map<std::string, FailWhen> fail_when_;
  std::map<std::string, Effect> effects_;
  std::vector<Run> runs_;
  std::vector<std::string> started_;
  std::vector<CommandId> cancelled_;
};

}  // namespace raekit::acting::testing
