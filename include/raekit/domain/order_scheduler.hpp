#pragma once
/// The orders' schedule of a run: which order RAE works on (docs/orders.md). One fulfil_order
/// stack at a time; an update takes its original's place; a new order interrupts the one in
/// progress when an AGV it may use is free, else waits in line and interrupts as soon as one
/// is; the interrupted order resumes right after the interrupting one.
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "raekit/acting/engine.hpp"
#include "raekit/domain/belief.hpp"
#include "raekit/domain/methods.hpp"
#include "raekit/domain/trace.hpp"
#include "raekit/orders/trial.hpp"
#include "raekit/sim/events.hpp"

namespace raekit::domain {

/// Where an order paused by `by` resumes in the queue: right after `by` (the front when `by`
/// is not queued: it is running or done).
[[nodiscard]] std::size_t resume_position(const std::vector<std::string>& queue,
                                          const std::string& by);

/// Whether new order `id` may interrupt the one in progress: one of its shipments has an allowed
/// AGV that no live kit of another order holds (otherwise it waits its turn, next in line).
[[nodiscard]] bool can_interrupt(const Belief& b, const std::string& id);

/// It owns the queue of announced orders, their priorities, the pauses and the re-posts of an
/// order that failed with work left.
class OrderScheduler {
 public:
  OrderScheduler(acting::Engine& engine, Belief& belief, JsonlTrace& trace, int order_retries,
                 const MethodOptions& methods);

  /// One tick: the new announcements (`ann` is every announcement so far, in order), the end
  /// of the order in progress, the next one, the waiting orders' kits at the deadline.
  void step(const std::vector<sim::Announcement>& ann, bool time_up);
  /// The order being fulfilled ("" = none).
  [[nodiscard]] const std::string& current() const { return current_; }
  /// The orders waiting, first to be fulfilled first.
  [[nodiscard]] const std::vector<std::string>& queue() const { return queue_; }
  /// The orders paused for another (order -> the one that paused it).
  [[nodiscard]] const std::map<std::string, std::string>& paused_by() const { return paused_by_; }
  /// No order in progress or waiting, and every order of `trial` announced.
  [[nodiscard]] bool done(const orders::Trial& trial) const {
    return current_.empty() && queue_.empty() && announced_ >= trial.orders.size();
  }

 private:
  void announce(const std::vector<sim::Announcement>& ann);
  void defer(const std::string& id);
  void interrupt_deferred();
  void replace(const orders::Order& o);
  void interrupt(const std::string& id);
  void collect(bool time_up);
  void deliver_waiting_kits_at_deadline();
  void dispatch();

  acting::Engine& engine_;
  Belief& belief_;
  JsonlTrace& trace_;
  const int order_retries_;
  const MethodOptions& methods_;
  std::size_t announced_ = 0;                        // announcements read
  std::vector<std::string> queue_;                   // order ids waiting for fulfilment
  std::map<std::string, acting::StackId> stack_of_;  // order id -> its fulfil stack
  std::map<std::string, int> reposts_;
  std::string current_;                              // order being fulfilled
  std::map<std::string, std::string> paused_by_;     // paused order -> the order interrupting it
  std::set<std::string> deferred_;                   // new orders waiting for an AGV to interrupt
};

}  // namespace raekit::domain
