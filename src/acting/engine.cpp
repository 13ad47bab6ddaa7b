// RAE, Progress and Retry as in Ghallab, Nau, Traverso, "Automated Planning and Acting" (2016),
// Algorithms 3.1-3.3. The comments quote the pseudo-code; docs/rae.md maps it line by line.
#include "raekit/acting/engine.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace raekit::acting {

void EngineOptions::validate() const {
  if (max_depth == 0) throw std::invalid_argument("EngineOptions: max_depth must be at least 1");
}

Engine::Engine(const MethodLibrary& library, Platform& platform, MethodSelector& selector,
               State& state, EngineOptions options)
    : library_(library),
      platform_(platform),
      selector_(selector),
      state_(state),
      options_(options) {
  options_.validate();
}

StackId Engine::post_task(Task task) {
  const StackId id = next_id_++;
  input_.push_back({id, std::move(task), false});
  return id;
}

StackId Engine::post_event(Task event) {
  const StackId id = next_id_++;
  input_.push_back({id, std::move(event), true});
  return id;
}

// Rae(M): loop
bool Engine::step() {
  ++stats_.steps;
  //   until the input stream of external tasks and events is empty do
  //     read τ in the input stream ...
  while (!input_.empty()) {
    Input in = std::move(input_.front());
    input_.pop_front();
    admit(std::move(in));
  }
  //   for each stack σ ∈ Agenda do
  //     Progress(σ)
  //     if σ = ⟨⟩ then Agenda ← Agenda \ {σ}
  for (std::size_t i = 0; i < agenda_.size();) {
    const Result r = progress(agenda_[i]);
    // Stacks spawned by a concurrent step join the agenda after the Progress that spawned them
    // (appending during it would move the stack being progressed); they are progressed later in
    // this same iteration, as stacks admitted in it are.
    for (RefinementStack& s : spawned_) agenda_.push_back(std::move(s));
    spawned_.clear();
    if (r == Result::running) {
      ++i;
    } else {
      agenda_.erase(agenda_.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
  return !idle();
}

bool Engine::abort(StackId id, const std::string& reason) {
  for (auto it = input_.begin(); it != input_.end(); ++it) {
    if (it->id != id) continue;
    RefinementStack stack;
    stack.id = id;
    stack.task = it->task;
    stack.is_event = it->is_event;
    input_.erase(it);
    for (Listener* l : listeners_) l->on_stack_start(stack.id, stack.task, stack.is_event);
    finish(stack, false, "aborted: " + reason);
    return true;
  }
  for (auto it = agenda_.begin(); it != agenda_.end(); ++it) {
    if (it->id != id) continue;
    // The stacks its concurrent steps spawned go first: they are part of its refinement.
    std::vector<StackId> children;
    for (const StackElement& e : it->elements)
      children.insert(children.end(), e.children.begin(), e.children.end());
    for (StackId c : children) abort(c, reason);
    it = std::find_if(agenda_.begin(), agenda_.end(),
                      [id](const RefinementStack& s) { return s.id == id; });
    for (const StackElement& e : it->elements)
      if (e.command) platform_.cancel(e.command_id);
    RefinementStack stack = std::move(*it);
    agenda_.erase(it);
    finish(stack, false, "aborted: " + reason);
    return true;
  }
  return false;
}

std::size_t Engine::run(std::size_t max_steps) {
  std::size_t n = 0;
  while (!idle() && n < max_steps) {
    step();
    ++n;
  }
  return n;
}

void Engine::admit(Input in) {
  RefinementStack stack;
  stack.id = in.id;
  stack.task = std::move(in.task);
  stack.is_event = in.is_event;
  if (open(stack)) agenda_.push_back(std::move(stack));
}

bool Engine::open(RefinementStack& stack) {
  for (Listener* l : listeners_) l->on_stack_start(stack.id, stack.task, stack.is_event);
  //     Candidates ← Instances(M, τ, ξ)
  std::vector<MethodInstance> candidates = library_.instances(stack.task, state_);
  //     if Candidates = ∅ then output("failed to address" τ)
  if (candidates.empty()) {
    finish(stack, false,
           "failed to address " + stack.task.to_string() + ": no applicable method");
    return false;
  }
  //     else arbitrarily choose m ∈ Candidates; Agenda ← Agenda ∪ {⟨(τ, m, nil, ∅)⟩}
  const std::size_t k = choose(stack, stack.task, candidates, 0, 0, false);
  StackElement e;
  e.task = stack.task;
  e.method = std::move(candidates[k]);
  stack.elements.push_back(std::move(e));
  return true;
}

// A concurrent subtask (section 3.2.4): a refinement stack of its own, opened as Rae opens the
// stack of an external task, with the spawning stack as its parent.
StackId Engine::spawn(const RefinementStack& parent, Task task) {
  RefinementStack child;
  child.id = next_id_++;
  child.task = std::move(task);
  child.parent = parent.id;
  const StackId id = child.id;
  for (Listener* l : listeners_) l->on_spawn(parent.id, id, child.task);
  if (open(child)) spawned_.push_back(std::move(child));
  return id;
}

// Progress(σ)
Engine::Result Engine::progress(RefinementStack& stack) {
  //   (τ, m, i, tried) ← top(σ)
  StackElement& top = stack.elements.back();
  //   m[i] is a concurrent step (section 3.2.4): wait until each of its stacks has ended
  if (!top.children.empty()) {
    std::string failed;
    for (StackId c : top.children) {
      const Outcome* o = find_outcome(c);
      if (!o) return Result::running;
      if (!o->success && failed.empty()) failed = o->task.to_string() + ": " + o->reason;
    }
    top.children.clear();
    //   one of them failed: m failed there, Retry(σ)
    if (!failed.empty()) return retry(stack, "concurrent subtask " + failed);
  }
  //   if i ≠ nil and m[i] is a command then
  if (top.command) {
    //   case status(m[i])
    CommandStatus status = platform_.status(top.command_id);
    if (status.state == CommandState::running) return Result::running;  // running: return σ
    const Command command = std::move(*top.command);
    const CommandId id = top.command_id;
    top.command.reset();
    top.last = status;
    const bool tolerant = top.tolerant;
    top.tolerant = false;
    stack.cost += status.cost;
    for (Listener* l : listeners_) l->on_command_end(stack.id, command, id, status);
    if (status.state == CommandState::failed) {  // failure: return Retry(σ)
      ++stats_.commands_failed;
      // ... unless the body asked to see the failure (try_cmd): it continues with it in `last`.
      if (!tolerant) {
        return retry(stack, "command " + command.to_string() + " failed" +
                              (status.reason.empty() ? "" : ": " + status.reason));
      }
    }
    // done: continue
  }
  //   if i is the last step of m then return pop(σ)
  //   else i ← nextstep(m, i)   (the body yields Done after its last step)
  const Context ctx{state_, top.task, top.method.params, top.last ? &*top.last : nullptr};
  Step next = top.method.body(ctx);

  if (std::holds_alternative<Done>(next)) return pop(stack);
  if (auto* f = std::get_if<Fail>(&next)) return retry(stack, f->reason);
  //   case type(m[i])
  //     assignment: update ξ according to m[i]; return σ
  if (auto* a = std::get_if<Assign>(&next)) {
    if (a->apply) a->apply(state_);
    ++stats_.assignments;
    for (Listener* l : listeners_) l->on_assign(stack.id, a->label);
    return Result::running;
  }
  //     command: trigger command m[i]; return σ
  if (auto* t = std::get_if<TryCommand>(&next)) {
    top.tolerant = true;
    Command c = std::move(t->command);  // `t` points into `next`
    next = std::move(c);
  }
  if (auto* c = std::get_if<Command>(&next)) {
    top.command_id = platform_.start(*c);
    top.command = *c;
    ++stats_.commands_started;
    ++stack.commands;
    for (Listener* l : listeners_) l->on_command_start(stack.id, *c, top.command_id);
    return Result::running;
  }
  //     concurrent subtasks: a stack for each; σ waits for them (above)
  if (auto* cc = std::get_if<Concurrent>(&next)) {
    std::vector<StackId> children;
    for (Task& t : cc->tasks) children.push_back(spawn(stack, std::move(t)));
    stack.elements.back().children = std::move(children);
    return Result::running;
  }
  //     task or goal: Candidates ← Instances(M, m[i], ξ)
  auto& sub = std::get<Subtask>(next);
  if (sub.goal && sub.goal(state_)) {  // achieve(g) with g already true: nothing to do
    for (Listener* l : listeners_) l->on_goal_skipped(stack.id, sub.task);
    return Result::running;
  }
  if (stack.elements.size() >= options_.max_depth)
    return retry(stack, "subtask " + sub.task.to_string() + " deeper than max_depth " +
                            std::to_string(options_.max_depth));
  std::vector<MethodInstance> candidates = library_.instances(sub.task, state_);
  //       if Candidates = ∅ then return Retry(σ)
  if (candidates.empty())
    return retry(stack, "no applicable method for " + sub.task.to_string());
  //       arbitrarily choose m' ∈ Candidates; return push((m[i], m', nil, ∅), σ)
  const std::size_t k = choose(stack, sub.task, candidates, stack.elements.size(), 0, false);
  StackElement e;  // `top` is invalid after the push
  e.task = std::move(sub.task);
  e.method = std::move(candidates[k]);
  e.goal = std::move(sub.goal);
  e.cost0 = stack.cost;
  stack.elements.push_back(std::move(e));
  return Result::running;
}

// The end of m: pop(σ). The parent resumes after its subtask on the next Progress.
Engine::Result Engine::pop(RefinementStack& stack) {
  StackElement& top = stack.elements.back();
  // A goal's method ended without achieving it: that method failed.
  if (top.goal && !top.goal(state_))
    return retry(stack, "goal " + top.task.to_string() + " not achieved");
  method_ended(stack, top, stack.elements.size() - 1, true, "");
  stack.elements.pop_back();
  if (stack.elements.empty()) {
    finish(stack, true, "");
    return Result::finished_success;
  }
  return Result::running;
}

// Retry(σ)
Engine::Result Engine::retry(RefinementStack& stack, const std::string& reason) {
  //   (τ, m, i, tried) ← pop(σ)
  StackElement failed = std::move(stack.elements.back());
  stack.elements.pop_back();
  ++stats_.retries;
  ++stack.retries;
  method_ended(stack, failed, stack.elements.size(), false, reason);
  for (Listener* l : listeners_) l->on_retry(stack.id, failed.task, failed.method, reason);
  if (options_.max_retries_per_stack > 0 && stack.retries > options_.max_retries_per_stack) {
    finish(stack, false, "failed to accomplish " + stack.task.to_string() + ": more than " +
                             std::to_string(options_.max_retries_per_stack) +
                             " retries (last: " + reason + ")");
    return Result::finished_failure;
  }
  //   tried ← tried ∪ {m}
  failed.tried.push_back(failed.method);
  //   Candidates ← Instances(M, τ, ξ) \ tried
  std::vector<MethodInstance> candidates;
  for (MethodInstance& c : library_.instances(failed.task, state_)) {
    bool was_tried = false;
    for (const MethodInstance& t : failed.tried) was_tried = was_tried || c.same_as(t);
    if (!was_tried) candidates.push_back(std::move(c));
  }
  //   if Candidates ≠ ∅ then
  //     arbitrarily choose m' ∈ Candidates; return push((τ, m', nil, tried), σ)
  if (!candidates.empty()) {
    const std::size_t k = choose(stack, failed.task, candidates, stack.elements.size(),
                                 failed.tried.size(), true);
    StackElement e;
    e.task = std::move(failed.task);
    e.method = std::move(candidates[k]);
    e.tried = std::move(failed.tried);
    e.goal = std::move(failed.goal);
    e.cost0 = stack.cost;
    stack.elements.push_back(std::move(e));
    return Result::running;
  }
  //   else if σ ≠ ∅ then return Retry(σ)
  const std::string why = failed.task.to_string() + " failed: " + reason;
  if (!stack.elements.empty()) return retry(stack, "subtask " + why);
  //   else output("failed to accomplish" τ); Agenda ← Agenda \ σ
  finish(stack, false, "failed to accomplish " + why);
  return Result::finished_failure;
}

std::size_t Engine::choose(RefinementStack& stack, const Task& task,
                           const std::vector<MethodInstance>& candidates, std::size_t depth,
                           std::size_t tried, bool in_retry) {
  ChoiceContext context;
  context.stack = stack.id;
  context.decision = stats_.decisions;
  context.depth = depth;
  context.tried = tried;
  context.retry = in_retry;
  const std::size_t k = selector_.choose(task, candidates, state_, context);
  if (k >= candidates.size())
    throw std::logic_error("method selector chose " + std::to_string(k) + " among " +
                           std::to_string(candidates.size()) + " candidates for " +
                           task.to_string());
  ++stats_.decisions;
  for (Listener* l : listeners_) l->on_decision(stack.id, task, candidates, k, context);
  return k;
}

void Engine::finish(RefinementStack& stack, bool success, std::string reason) {
  if (success) {
    ++stats_.stacks_succeeded;
  } else {
    ++stats_.stacks_failed;
  }
  // Methods still open end with their stack (an abort, or max_retries_per_stack), top first.
  for (std::size_t d = stack.elements.size(); d-- > 0;)
    method_ended(stack, stack.elements[d], d, false, reason);
  for (Listener* l : listeners_) l->on_stack_done(stack.id, stack.task, success, reason);
  Outcome o;
  o.id = stack.id;
  o.task = stack.task;
  o.is_event = stack.is_event;
  o.parent = stack.parent;
  o.success = success;
  o.reason = std::move(reason);
  o.finished_step = stats_.steps;
  o.retries = stack.retries;
  o.commands = stack.commands;
  o.cost = stack.cost;
  outcomes_.push_back(std::move(o));
}

void Engine::method_ended(const RefinementStack& stack, const StackElement& e, std::size_t depth,
                          bool success, const std::string& reason) {
  // The instance's finally update, on every way out (its end, its failure, its stack's end).
  if (e.method.finally) {
    const Context ctx{state_, e.task, e.method.params, nullptr};
    e.method.finally(state_, ctx);
  }
  for (Listener* l : listeners_)
    l->on_method_end(stack.id, e.task, e.method, depth, success, reason, stack.cost - e.cost0);
}

std::string describe(const RefinementStack& stack) {
  std::string out;
  for (const StackElement& e : stack.elements) {
    if (!out.empty()) out += " > ";
    out += e.task.to_string() + " / " + e.method.to_string();
    if (e.command) out += " [" + e.command->to_string() + "]";
  }
  return out;
}

std::optional<Outcome> Engine::outcome(StackId id) const {
  if (const Outcome* o = find_outcome(id)) return *o;
  return std::nullopt;
}

const Outcome* Engine::find_outcome(StackId id) const {
  // Latest first: a waiting parent asks about stacks that have just ended.
  for (auto it = outcomes_.rbegin(); it != outcomes_.rend(); ++it)
    if (it->id == id) return &*it;
  return nullptr;
}

}  // namespace raekit::acting
