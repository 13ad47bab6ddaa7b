#include "raekit/metrics/transfers.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "raekit/common/error.hpp"
#include "raekit/common/json_numbers.hpp"

namespace raekit::metrics {

namespace {

using nlohmann::json;

/// "move_above(1, 0.2, ...)" -> "move_above"; "get_part(1, gear_part)" -> "get_part".
std::string head_of(const std::string& call) { return call.substr(0, call.find('(')); }

/// The first argument of a call as an arm number (1, 2), or 0.
int first_arg_arm(const std::string& call) {
  const auto open = call.find('(');
  if (open == std::string::npos) return 0;
  std::size_t i = open + 1;
  while (i < call.size() && call[i] == ' ') ++i;
  if (i < call.size() && (call[i] == '1' || call[i] == '2') &&
      (i + 1 == call.size() || call[i + 1] == ',' || call[i + 1] == ')'))
    return call[i] - '0';
  return 0;
}

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

/// Decisions of a stack that start other work than the current transfer's.
bool ends_transfer(const std::string& task_head) {
  return task_head == "fill_slot" || task_head == "transfer" || task_head == "build_kit" ||
         task_head == "deliver_kit" || task_head == "fulfil_order";
}

bool is_transit(const std::string& c) {
  return c == "move_above" || c == "move_home" || c == "rail";
}

/// Where an arm is within one transfer: before its grasp's approach, holding, after its descent.
enum class Stage { Empty, Holding, Released };

struct Open {
  Transfer t;
  std::map<int, Stage> stage;  // per arm
  bool checking = false;       // after a check_part decision: arm commands are a discard
  int place_arm = 0;           // from the last place_part decision
  double command_time = 0.0;   // summed command durations (for idle)
};

struct Running {
  std::string phase;
  double start = 0.0;
  long stack = 0;
  int arm = 0;
  bool release = false;  // a suction of the placing arm after its descent
};

std::string phase_of(Open& o, const std::string& cmd, int arm, bool* release) {
  *release = false;
  if (cmd == "sense") return "qc";
  if (cmd == "wait") return "wait";
  if (o.checking && arm != 0) return "discard";
  Stage& st = o.stage[arm];
  if (cmd == "approach") {
    st = Stage::Holding;
    return "approach";
  }
  if (cmd == "descend_to") {
    st = Stage::Released;
    return "place";
  }
  if (cmd == "suction") {
    if (st == Stage::Released) {
      *release = (arm == o.place_arm);
      return "release";
    }
    return "grasp";
  }
  if (cmd == "retreat")
    return st == Stage::Holding ? "lift" : st == Stage::Released ? "retreat" : "transit_to_part";
  if (is_transit(cmd))
    return st == Stage::Holding ? "transit_to_tray"
           : st == Stage::Released ? "retreat"
                                   : "transit_to_part";
  return "wait";
}

}  // namespace

std::vector<Transfer> transfers_of_trace(std::istream& in, const std::string& name) {
  std::vector<Transfer> out;
  std::map<long, Open> open;          // stack -> its transfer in progress
  std::map<long, Running> running;    // command id -> what it counts as
  double last_t = 0.0;
  auto close = [&](long stack, double t) {
    auto it = open.find(stack);
    if (it == open.end()) return;
    Open& o = it->second;
    o.t.end = t;
    o.t.phases["idle"] = std::max(0.0, o.t.duration() - o.command_time);
    out.push_back(std::move(o.t));
    open.erase(it);
  };
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    json e;
    try {
      e = json::parse(line);
    } catch (const json::exception& ex) {
      throw InputError(name, line_no, fmt::format("not JSON: {}", ex.what()));
    }
    if (!e.is_object() || !e.contains("k") || !e["k"].is_string())
      throw InputError(name, line_no, "a trace event is a JSON object with a string \"k\"");
    const std::string k = e["k"];
    // A value of the wrong type (a string "t", a float id beyond long) is bad input, not a crash.
    try {
      const double t = e.value("t", last_t);
      last_t = t;
      const long stack = value_int(e, "stack", 0L);
      if (k == "decision") {
        const std::string task = e.value("task", "");
        const std::string chosen = e.value("chosen", "");
        const std::string head = head_of(task);
        if (ends_transfer(head)) close(stack, t);
        if (head == "transfer") {
          Open o;
          o.t.task = task;
          o.t.start = t;
          o.t.kind = starts_with(chosen, "m_relay") ? "relay" : "other";
          open[stack] = std::move(o);
          continue;
        }
        auto it = open.find(stack);
        if (it == open.end()) continue;
        Open& o = it->second;
        if (head == "get_part" && o.t.kind == "other") {
          if (starts_with(chosen, "m_from_bin")) o.t.kind = "bin";
          else if (starts_with(chosen, "m_from_belt") || starts_with(chosen, "m_await_belt"))
            o.t.kind = "belt";
          else if (starts_with(chosen, "m_from_tray")) o.t.kind = "tray";
        }
        if (head == "place_part") o.place_arm = first_arg_arm(task);
        if (head == "check_part") o.checking = true;
      } else if (k == "command_start") {
        auto it = open.find(stack);
        if (it == open.end()) continue;
        const std::string cmd = e.value("command", "");
        Running r;
        r.start = t;
        r.stack = stack;
        r.arm = first_arg_arm(cmd);
        r.phase = phase_of(it->second, head_of(cmd), r.arm, &r.release);
        running[value_int(e, "id", -1L)] = r;
      } else if (k == "command_end") {
        auto rit = running.find(value_int(e, "id", -1L));
        if (rit == running.end()) continue;
        const Running r = rit->second;
        running.erase(rit);
        auto it = open.find(r.stack);
        if (it == open.end()) continue;
        Open& o = it->second;
        const double d = std::max(0.0, t - r.start);
        o.t.phases[r.phase] += d;
        o.command_time += d;
        if (r.release && e.value("status", "") == "done") o.t.placed = true;
      } else if (k == "stack_done") {
        close(stack, t);
      }
    } catch (const std::exception& ex) {  // nlohmann's type errors, json_int's range errors
      throw InputError(name, line_no, fmt::format("bad trace event: {}", ex.what()));
    }
  }
  std::vector<long> left;
  for (const auto& [s, o] : open) left.push_back(s);
  for (long s : left) close(s, last_t);
  std::sort(out.begin(), out.end(),
            [](const Transfer& a, const Transfer& b) { return a.start < b.start; });
  return out;
}

Quantiles quantiles(std::vector<double> v) {
  Quantiles q;
  q.n = static_cast<int>(v.size());
  if (v.empty()) return q;
  std::sort(v.begin(), v.end());
  auto at = [&](double p) {
    const double idx = p * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(idx));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (idx - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  q.median = at(0.5);
  q.p95 = at(0.95);
  double s = 0.0;
  for (double x : v) s += x;
  q.mean = s / static_cast<double>(v.size());
  return q;
}

std::map<std::string, TransferStats> transfer_stats(const std::vector<Transfer>& transfers) {
  std::map<std::string, std::vector<const Transfer*>> by_kind;
  for (const auto& t : transfers)
    if (t.placed) by_kind[t.kind].push_back(&t);
  std::map<std::string, TransferStats> out;
  for (const auto& [kind, ts] : by_kind) {
    TransferStats s;
    std::vector<double> total;
    for (const Transfer* t : ts) total.push_back(t->duration());
    s.total = quantiles(total);
    for (const char* phase : kTransferPhases) {
      std::vector<double> v;
      for (const Transfer* t : ts) {
        const auto it = t->phases.find(phase);
        v.push_back(it == t->phases.end() ? 0.0 : it->second);
      }
      s.phases[phase] = quantiles(v);
    }
    out[kind] = std::move(s);
  }
  return out;
}

nlohmann::json to_json(const std::map<std::string, TransferStats>& stats) {
  json j = json::object();
  for (const auto& [kind, s] : stats) {
    json phases = json::object();
    for (const auto& [p, q] : s.phases)
      phases[p] = {{"median", q.median}, {"p95", q.p95}, {"mean", q.mean}};
    j[kind] = {{"n", s.total.n},
               {"median", s.total.median},
               {"p95", s.total.p95},
               {"mean", s.total.mean},
               {"phases", phases}};
  }
  return j;
}

}  // namespace raekit::metrics
