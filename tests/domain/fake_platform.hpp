#pragma once
// A fake execution platform for the domain's method tests: every command of exec/commands.hpp
// finishes after a few polls; the arms "hold" a part after an approach with suction on (the
// proprioception is written into the Belief as the run loop would); sense re-reports nothing.
// As sim::World's vacuum, an arm that lost its part grips again only after suction was off.
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "raekit/acting/platform.hpp"
#include "raekit/domain/belief.hpp"

namespace raekit::domain::testing {

class FakeCellPlatform : public acting::Platform {
 public:
  explicit FakeCellPlatform(Belief& belief) : belief_(belief) {}
  /// Commands named `name` fail (the next `count` times).
  void fail_next(const std::string& name, int count = 1) { fail_[name] += count; }
  /// The same, with reason `reason` (e.g. the platform's "arm conflict: ...").
  void fail_next(const std::string& name, int count, const std::string& reason) {
    fail_[name] += count;
    reason_[name] = reason;
  }
  /// The next grasp gets no grip.
  void no_grip_next(int count = 1) { no_grip_ += count; }
  /// The held part of the arm is lost at the next move_above.
  void drop_next_move() { drop_ = true; }

  acting::CommandId start(const acting::Command& c) override {
    runs_.push_back({c, 0});
    started.push_back(c.to_string());
    return runs_.size();
  }
  acting::CommandStatus status(acting::CommandId id) override {
    Run& r = runs_.at(id - 1);
    if (r.final) return *r.final;
    if (++r.polls < 2) return {acting::CommandState::running, "", 0.5};
    acting::CommandStatus s{acting::CommandState::done, "", 1.0, {}};
    const auto& c = r.command;
    const std::string refused = refuse ? refuse(c) : std::string();
    if (!refused.empty()) {
      s.state = acting::CommandState::failed;
      s.reason = refused;
    } else if (fail_[c.name] > 0) {
      --fail_[c.name];
      s.state = acting::CommandState::failed;
      s.reason = reason_.count(c.name) ? reason_[c.name] : c.name + ": scripted failure";
    } else if (c.name == "suction") {
      const int arm = static_cast<int>(c.args[0].as_int());
      suction_[arm] = c.args[1].as_int() == 1;
      if (c.args[1].as_int() == 1) {
        if (touched_.count(arm) && no_grip_ == 0 && !blocked_[arm]) gripping_[arm] = true;
        if (touched_.count(arm) && no_grip_ > 0) {
          --no_grip_;
          touched_.erase(arm);
        }
      } else {
        gripping_[arm] = false;
        blocked_[arm] = false;
      }
      s.result = {gripping_[arm] ? 1 : 0};
      sync(arm);
    } else if (c.name == "approach" || c.name == "advance") {
      const int arm = static_cast<int>(c.args[0].as_int());
      touched_.insert(arm);
      s.result = {1};
      // An advance with suction on grips what it touches (a hand-over's receiver).
      if (c.name == "advance" && suction_[arm] && !blocked_[arm]) gripping_[arm] = true;
      sync(arm);
    } else if (c.name == "move_above" || c.name == "retreat" || c.name == "move_tool" ||
               c.name == "withdraw" || c.name == "move_home") {
      const int arm = static_cast<int>(c.args[0].as_int());
      if (c.name != "move_above" && c.name != "move_tool") touched_.erase(arm);
      if (c.name == "move_above" || c.name == "move_tool")
        tcp_[arm] = Eigen::Vector3d(c.args[1].as_double(), c.args[2].as_double(),
                                    c.args[3].as_double());
      if (c.name == "move_home") tcp_[arm] = Eigen::Vector3d(0.0, arm == 1 ? 1.0 : -1.0, 1.4);
      // withdraw: straight back along the cup's axis, 0.3 m or so: away from where it was.
      if (c.name == "withdraw") tcp_[arm] += Eigen::Vector3d(0, arm == 1 ? 0.3 : -0.3, 0);
      if (drop_ && gripping_[arm] && c.name == "move_above") {
        drop_ = false;
        gripping_[arm] = false;
        blocked_[arm] = true;
      }
      sync(arm);
    } else if (c.name == "deliver") {
      ++deliveries;
    }
    r.final = s;
    if (s.state == acting::CommandState::done && on_done) on_done(c);
    return s;
  }

  std::vector<std::string> started;
  int deliveries = 0;
  /// Called after each command that finished done (e.g. to inject sensor reports).
  std::function<void(const acting::Command&)> on_done;
  /// A command for which this returns a reason fails with it (e.g. a goal the platform's IK
  /// cannot reach).
  std::function<std::string(const acting::Command&)> refuse;

 private:
  std::map<std::string, std::string> reason_;
  struct Run {
    acting::Command command;
    int polls = 0;
    std::optional<acting::CommandStatus> final = {};
  };
  void sync(int arm) {
    belief_.set_arm(arm, gripping_[arm], {}, tcp_[arm]);
  }
  Belief& belief_;
  std::vector<Run> runs_;
  std::map<std::string, int> fail_;
  std::map<int, bool> gripping_;
  std::map<int, bool> suction_;
  std::map<int, bool> blocked_;  ///< lost a part with suction on: no grip until suction off
  std::map<int, Eigen::Vector3d> tcp_;
  std::set<int> touched_;
  int no_grip_ = 0;
  bool drop_ = false;
};

}  // namespace raekit::domain::testing
