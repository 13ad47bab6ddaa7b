#include "raekit/acting/program.hpp"

#include <stdexcept>

namespace raekit::acting {

namespace detail {

/// A statement: a block (seq, if, while) or a leaf producing one step.
struct StmtNode {
  enum class Kind { seq, if_, while_, leaf };
  Kind kind = Kind::leaf;
  Cond cond;                               // if_, while_
  std::vector<Stmt> body;  // seq: the statements; if_: {then, else} seqs; while_: {body} seq
  std::function<Step(const Context&)> leaf;  // leaf
};

}  // namespace detail

using detail::StmtNode;

namespace {

Stmt make(StmtNode node) { return Stmt(std::make_shared<const StmtNode>(std::move(node))); }

Stmt leaf(std::function<Step(const Context&)> fn) {
  StmtNode n;
  n.kind = StmtNode::Kind::leaf;
  n.leaf = std::move(fn);
  return make(std::move(n));
}

Values eval_all(const std::vector<Arg>& args, const Context& ctx) {
  Values out;
  out.reserve(args.size());
  for (const Arg& a : args) out.push_back(a.eval(ctx));
  return out;
}

}  // namespace

const Value& Context::param(std::size_t i) const {
  if (i >= params.size())
    throw std::out_of_range("parameter " + std::to_string(i) + " of a method with " +
                            std::to_string(params.size()) + " parameters");
  return params[i];
}

const Value& Context::arg(std::size_t i) const {
  if (i >= task.args.size())
    throw std::out_of_range("argument " + std::to_string(i) + " of task " + task.to_string());
  return task.args[i];
}

Arg param(std::size_t i) {
  return Arg(Expr([i](const Context& c) { return c.param(i); }));
}
Arg arg(std::size_t i) {
  return Arg(Expr([i](const Context& c) { return c.arg(i); }));
}
Arg expr(Expr e) { return Arg(std::move(e)); }

Stmt seq(std::vector<Stmt> body) {
  StmtNode n;
  n.kind = StmtNode::Kind::seq;
  n.body = std::move(body);
  return make(std::move(n));
}

Stmt cmd(std::string name, std::vector<Arg> args) {
  return leaf([name = std::move(name), args = std::move(args)](const Context& c) -> Step {
    return Command{name, eval_all(args, c)};
  });
}

Stmt try_cmd(std::string name, std::vector<Arg> args) {
  return leaf([name = std::move(name), args = std::move(args)](const Context& c) -> Step {
    return TryCommand{Command{name, eval_all(args, c)}};
  });
}

Stmt concurrent(std::vector<TaskSpec> tasks) {
  return leaf([tasks = std::move(tasks)](const Context& c) -> Step {
    Concurrent out;
    for (const TaskSpec& t : tasks) out.tasks.push_back(Task{t.name, eval_all(t.args, c)});
    return out;
  });
}

Stmt concurrent_of(std::function<std::vector<Task>(const Context&)> tasks) {
  if (!tasks) throw std::invalid_argument("concurrent_of: no task list");
  return leaf([tasks = std::move(tasks)](const Context& c) -> Step { return Concurrent{tasks(c)}; });
}

Stmt subtask(std::string name, std::vector<Arg> args) {
  return leaf([name = std::move(name), args = std::move(args)](const Context& c) -> Step {
    return Subtask{Task{name, eval_all(args, c)}, {}};
  });
}

Stmt achieve(std::string name, std::vector<Arg> args,
             std::function<bool(const State&, const Context&)> goal) {
  if (!goal) throw std::invalid_argument("achieve(" + name + "): no goal");
  return leaf([name = std::move(name), args = std::move(args),
               goal = std::move(goal)](const Context& c) -> Step {
    // The goal is checked later, against later states: bind copies of what it may read.
    Task task{name, eval_all(args, c)};
    auto g = [goal, parent = c.task, params = c.params](const State& s) {
      return goal(s, Context{s, parent, params, nullptr});
    };
    return Subtask{std::move(task), std::move(g)};
  });
}

Stmt assign(std::string label, AssignFn fn) {
  if (!fn) throw std::invalid_argument("assign(" + label + "): no update");
  return leaf([label = std::move(label), fn = std::move(fn)](const Context& c) -> Step {
    return Assign{label, [fn, task = c.task, params = c.params](State& s) {
                    fn(s, Context{s, task, params, nullptr});
                  }};
  });
}

Stmt if_(Cond cond, std::vector<Stmt> then_body, std::vector<Stmt> else_body) {
  if (!cond) throw std::invalid_argument("if_: no condition");
  StmtNode n;
  n.kind = StmtNode::Kind::if_;
  n.cond = std::move(cond);
  n.body = {seq(std::move(then_body)), seq(std::move(else_body))};
  return make(std::move(n));
}

Stmt while_(Cond cond, std::vector<Stmt> body) {
  if (!cond) throw std::invalid_argument("while_: no condition");
  StmtNode n;
  n.kind = StmtNode::Kind::while_;
  n.cond = std::move(cond);
  n.body = {seq(std::move(body))};
  return make(std::move(n));
}

Stmt fail(std::string reason) {
  return leaf([reason = std::move(reason)](const Context&) -> Step { return Fail{reason}; });
}

Stmt done() {
  return leaf([](const Context&) -> Step { return Done{}; });
}

Stmt step(std::function<Step(const Context&)> fn) {
  if (!fn) throw std::invalid_argument("step: no function");
  return leaf(std::move(fn));
}

Program::Program(Stmt root) : root_(std::move(root)) { frames_.push_back({&root_.node(), 0}); }

// The program counter is a stack of frames (node, pc). A seq frame's pc is the next child to
// enter; an if_ frame's pc says whether its branch was entered; a while_ frame re-evaluates its
// condition each time control comes back to it. Leaves are popped as they yield their step.
// Control structures never yield: the loop runs until a leaf does.
Step Program::operator()(const Context& ctx) {
  std::size_t silent = 0;
  while (!finished_ && !frames_.empty()) {
    Frame& f = frames_.back();
    const StmtNode& n = *f.node;
    switch (n.kind) {
      case StmtNode::Kind::seq:
        if (f.pc < n.body.size()) {
          const StmtNode* child = &n.body[f.pc].node();
          ++f.pc;
          frames_.push_back({child, 0});  // invalidates f
        } else {
          frames_.pop_back();
        }
        break;
      case StmtNode::Kind::if_:
        if (f.pc == 0) {
          f.pc = 1;
          const StmtNode* branch = &n.body[n.cond(ctx) ? 0 : 1].node();
          frames_.push_back({branch, 0});
        } else {
          frames_.pop_back();
        }
        break;
      case StmtNode::Kind::while_:
        if (n.cond(ctx)) {
          if (++silent > kMaxSilentIterations) {
            finished_ = true;
            return Fail{"while_ loop iterated " + std::to_string(kMaxSilentIterations) +
                        " times without a step"};
          }
          frames_.push_back({&n.body[0].node(), 0});
        } else {
          frames_.pop_back();
        }
        break;
      case StmtNode::Kind::leaf: {
        frames_.pop_back();
        Step s = n.leaf(ctx);
        if (std::holds_alternative<Done>(s) || std::holds_alternative<Fail>(s)) finished_ = true;
        return s;
      }
    }
  }
  finished_ = true;
  return Done{};
}

Body program(std::vector<Stmt> body) { return Program(seq(std::move(body))); }

}  // namespace raekit::acting
