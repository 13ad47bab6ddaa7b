#include "raekit/domain/order_scheduler.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "raekit/domain/preconditions.hpp"

namespace raekit::domain {

std::size_t resume_position(const std::vector<std::string>& queue, const std::string& by) {
  const auto it = std::find(queue.begin(), queue.end(), by);
  return it == queue.end() ? 0 : static_cast<std::size_t>(it - queue.begin()) + 1;
}

bool can_interrupt(const Belief& b, const std::string& id) {
  for (const auto& k : b.kits) {
    if (!k.live_for(id)) continue;
    for (int a : allowed_agvs(k.destination))
      if (agv_free(b, a, k)) return true;
  }
  return false;
}

OrderScheduler::OrderScheduler(acting::Engine& engine, Belief& belief, JsonlTrace& trace,
                               int order_retries, const MethodOptions& methods)
    : engine_(engine),
      belief_(belief),
      trace_(trace),
      order_retries_(order_retries),
      methods_(methods) {}

void OrderScheduler::step(const std::vector<sim::Announcement>& ann, bool time_up) {
  announce(ann);
  interrupt_deferred();
  collect(time_up);
  dispatch();
  deliver_waiting_kits_at_deadline();
}

void OrderScheduler::announce(const std::vector<sim::Announcement>& ann) {
  for (; announced_ < ann.size(); ++announced_) {
    const orders::Order& o = ann[announced_].order;
    belief_.announce(o);
    trace_.event("announcement", {{"order", o.id}, {"replaces", o.replaces}});
    if (!o.replaces.empty())
      replace(o);
    else if (!current_.empty() && can_interrupt(belief_, o.id))
      interrupt(o.id);
    else
      defer(o.id);
  }
}

/// A new order that cannot interrupt yet (the order in progress holds every AGV it may go on)
/// waits in line, and interrupts as soon as one is free (interrupt_deferred). So does a new
/// order announced while none is in progress but others wait: they came first, it has the
/// priority. That is the case of an update and a new order announced in one tick: the update
/// aborted the order in progress and waits to be dispatched (a generated finals trial: the
/// new order, never deferred, waited behind the whole update, and its two kits then found the
/// part they needed delivered on the update's trays, 26 points).
void OrderScheduler::defer(const std::string& id) {
  const bool others = !current_.empty() || !queue_.empty();
  queue_.push_back(id);
  if (others) deferred_.insert(id);
}

/// A deferred order interrupts once an AGV it may use is free: with the kits of an order built
/// at once on both AGVs, one of them delivered frees its AGV while the other is still built
/// (without this the new order, which has the priority, waited for the whole order).
void OrderScheduler::interrupt_deferred() {
  if (current_.empty() || belief_.pausing(current_)) return;
  for (auto it = queue_.begin(); it != queue_.end(); ++it) {
    if (!deferred_.count(*it) || !can_interrupt(belief_, *it)) continue;
    const std::string id = *it;
    queue_.erase(it);
    deferred_.erase(id);
    interrupt(id);
    return;
  }
}

/// The update replaces the original: stop working on it, rework with the new order, in the
/// original's place (first, unless it was waiting behind an interruption).
void OrderScheduler::replace(const orders::Order& o) {
  auto of_root = [&](const std::string& id) {
    return id == o.replaces || id.rfind(o.replaces + "_update_", 0) == 0;
  };
  std::size_t pos = 0;
  for (std::size_t i = queue_.size(); i-- > 0;) {
    if (!of_root(queue_[i])) continue;
    deferred_.erase(queue_[i]);
    queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(i));
    pos = i;  // ends at the first (front-most) entry of the replaced order
  }
  if (!current_.empty() && of_root(current_)) {
    engine_.abort(stack_of_[current_], "replaced by " + o.id);
    belief_.clear_reservations();
    // The aborted order's claims went with it (its methods' finally updates); one order
    // runs at a time, so no claim can be another order's.
    for (int a = 1; a <= 2; ++a) {
      belief_.arm(a).releasing = false;
      belief_.arm(a).owner.clear();
    }
    pos = 0;
    if (paused_by_.count(current_)) {  // it was pausing: the update waits in its place
      pos = resume_position(queue_, paused_by_[current_]);
      paused_by_.erase(current_);
    }
    std::erase(belief_.paused, current_);
    current_.clear();
  }
  queue_.insert(queue_.begin() + static_cast<std::ptrdiff_t>(std::min(pos, queue_.size())),
                o.id);
}

/// A new order while another is in progress has priority (ARIAC 2019's order interruption):
/// the current one pauses at its next safe point and resumes after it.
void OrderScheduler::interrupt(const std::string& id) {
  if (!belief_.pausing(current_)) {
    belief_.paused.push_back(current_);
    paused_by_[current_] = id;
    trace_.event("interruption", {{"order", current_}, {"by", id}});
  }
  queue_.insert(queue_.begin(), id);
}

/// The order in progress ended: resume it after the order that paused it, re-post it (failed
/// with work left, retries left, time left), or give it up.
void OrderScheduler::collect(bool time_up) {
  if (current_.empty()) return;
  const auto out = engine_.outcome(stack_of_[current_]);
  if (!out) return;
  const bool done = std::find(belief_.completed.begin(), belief_.completed.end(), current_) !=
                    belief_.completed.end();
  const auto by = paused_by_.find(current_);
  if (by != paused_by_.end()) {
    // Paused (or failed while pausing): resume after the interrupting order.
    std::erase(belief_.paused, current_);
    if (!done) {
      queue_.insert(queue_.begin() +
                        static_cast<std::ptrdiff_t>(resume_position(queue_, by->second)),
                    current_);
      trace_.event("paused", {{"order", current_}, {"by", by->second}});
    }
    paused_by_.erase(by);
  } else if (!out->success && !done) {
    if (belief_.has_live_kit(current_) && reposts_[current_] < order_retries_ && !time_up) {
      ++reposts_[current_];
      queue_.insert(queue_.begin(), current_);
    } else {
      belief_.notes.push_back(fmt::format("{}: fulfilment failed: {}", current_, out->reason));
      belief_.completed.push_back(current_);
      // Its kits are given up: their AGVs are free for the orders after it (agv_free).
      for (auto& k : belief_.kits)
        if (k.order == current_ && !k.cancelled) k.finished = true;
    }
  }
  current_.clear();
}

/// At the time reserve (out_of_time), a kit of a waiting order (paused for a higher-priority
/// one) with parts on its tray is delivered with what it has, on a stack of its own: the order
/// that paused it may run to the limit, and the paused kit then never left (a generated stress
/// trial: an update's kit with 7 of its 8 parts placed waited on agv2 for 400 s behind the
/// priority order, and scored nothing). Its build ends there (finished, its notes written).
void OrderScheduler::deliver_waiting_kits_at_deadline() {
  for (const auto& [order, shipment] : deadline_deliveries(belief_, queue_, methods_)) {
    Kit& k = kit_of(belief_, order, shipment);
    k.finished = true;
    note_kit_end(belief_, k, "not quality-checked (delivered at the deadline)");
    trace_.event("deadline_delivery", {{"order", order}, {"shipment", shipment}});
    engine_.post_task(acting::Task{"deliver_kit", {order, shipment}});
  }
}

/// No order in progress: post the first waiting one.
void OrderScheduler::dispatch() {
  if (!current_.empty() || queue_.empty()) return;
  current_ = queue_.front();
  queue_.erase(queue_.begin());
  deferred_.erase(current_);  // its turn came
  stack_of_[current_] = engine_.post_task(acting::Task{"fulfil_order", {current_}});
}

}  // namespace raekit::domain
