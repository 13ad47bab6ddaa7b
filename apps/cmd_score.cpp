// `raekit score FILE... [--action A]...`: replay one of ARIAC's own scoring tests. The files are
// merged as `gear.py -f a b` merges them (text concatenated; a repeated top-level key: the later
// wins), the fill's models_to_spawn are spawned onto the trays in the physics, the actions run in
// order (wait:SECONDS, submit_agv1:SHIPMENT, submit_agv2:SHIPMENT, collide_arms:), and the result
// JSON (`score`: the game total) goes to stdout. Bad input: `file:line: message`, exit 2.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/result.hpp"
#include "raekit/metrics/scorer.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

namespace {

using raekit::InputError;
namespace metrics = raekit::metrics;
namespace orders = raekit::orders;
namespace sim = raekit::sim;

/// ARIAC's time limit when a file has none (gear.py default_time_limit).
constexpr double kDefaultTimeLimit = 500.0;

struct ScoreArgs {
  std::vector<std::string> files;
  std::vector<std::string> actions;
  std::string rules = "auto";
  std::uint64_t seed = 1;
  double settle = 1.5;
};

// ---- merging the files as gear.py -f does ----

/// The files' text concatenated, and where each line came from.
struct Merged {
  std::string text;
  std::vector<std::pair<std::string, int>> origin;  ///< per line (0-based): file, 1-based line
  [[nodiscard]] InputError locate(const InputError& e) const {
    if (e.line() < 1 || e.line() > static_cast<int>(origin.size()))
      return InputError(name(), 0, e.message());
    const auto& [file, line] = origin[static_cast<size_t>(e.line() - 1)];
    return InputError(file, line, e.message());
  }
  [[nodiscard]] std::string name() const {
    std::string n;
    for (const auto& [file, line] : origin)
      if (n.find(file) == std::string::npos) n += (n.empty() ? "" : " + ") + file;
    return n;
  }
};

/// The top-level key a line opens, or "" (indented, comment, list item, blank, document marker).
std::string top_level_key(const std::string& line) {
  if (line.empty() || std::isspace(static_cast<unsigned char>(line[0])) || line[0] == '#' ||
      line[0] == '-' || line[0] == '.')
    return {};
  const auto colon = line.find(':');
  return colon == std::string::npos ? std::string() : line.substr(0, colon);
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

/// Concatenate the files; a top-level key that appears again later is blanked out where it
/// appeared first (PyYAML keeps the last value of a repeated key). Blank lines keep the line
/// numbers, so errors point into the right file.
Merged merge_files(const std::vector<std::string>& files) {
  std::vector<std::string> lines;
  Merged m;
  for (const auto& f : files) {
    const auto ls = read_lines(f);
    for (size_t i = 0; i < ls.size(); ++i) {
      lines.push_back(ls[i]);
      m.origin.emplace_back(f, static_cast<int>(i) + 1);
    }
  }
  std::map<std::string, std::vector<size_t>> starts;  // key -> block starts
  std::vector<size_t> all_starts;
  for (size_t i = 0; i < lines.size(); ++i)
    if (const std::string k = top_level_key(lines[i]); !k.empty()) {
      starts[k].push_back(i);
      all_starts.push_back(i);
    }
  for (const auto& [key, st] : starts)
    for (size_t b = 0; b + 1 < st.size(); ++b) {  // every block but the last
      const auto next = std::upper_bound(all_starts.begin(), all_starts.end(), st[b]);
      const size_t end = next == all_starts.end() ? lines.size() : *next;
      for (size_t i = st[b]; i < end; ++i) lines[i].clear();
    }
  for (const auto& l : lines) m.text += l + "\n";
  return m;
}

/// `trial` warnings carry the merged text's name and line: point them into the files.
std::string relocate_warning(const Merged& m, const std::string& w) {
  static const std::regex located(R"(^merged:(\d+): (.*)$)");
  std::smatch sm;
  if (!std::regex_match(w, sm, located)) return w;
  return m.locate(InputError("merged", std::stoi(sm[1].str()), sm[2].str())).what();
}

// ---- the actions ----

struct Action {
  enum Kind { Wait, Submit, Collide } kind = Wait;
  double seconds = 0.0;
  int agv = 0;
  std::string shipment;
  std::string text;
};

Action parse_action(const std::string& a) {
  const auto colon = a.find(':');
  const auto bad = [&](const std::string& why) {
    return InputError("--action", 0, fmt::format("'{}': {}", a, why));
  };
  if (colon == std::string::npos)
    throw bad("expected wait:SECONDS, submit_agv1:SHIPMENT, submit_agv2:SHIPMENT or collide_arms:");
  const std::string op = a.substr(0, colon), arg = a.substr(colon + 1);
  Action act;
  act.text = a;
  if (op == "wait") {
    std::size_t used = 0;
    try {
      act.seconds = std::stod(arg, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != arg.size() || !std::isfinite(act.seconds) || act.seconds < 0)
      throw bad("the wait must be a finite number of seconds >= 0");
    return act;
  }
  if (op == "submit_agv1" || op == "submit_agv2") {
    if (arg.empty()) throw bad("no shipment type");
    act.kind = Action::Submit;
    act.agv = op == "submit_agv1" ? 1 : 2;
    act.shipment = arg;
    return act;
  }
  if (op == "collide_arms") {
    if (!arg.empty()) throw bad("collide_arms takes no argument");
    act.kind = Action::Collide;
    return act;
  }
  throw bad("unknown action (wait, submit_agv1, submit_agv2, collide_arms)");
}

// ---- the cell ----

/// ARIAC's tray frames of other years, on our two AGV trays: 2017's tray link
/// "agvN::kit_tray_N::kit_tray_N::tray" and 2018's shipping boxes ("shipping_box_K::box_base",
/// box K on AGV K+1, as the 2018 tests submit box 0 then box 1).
std::string map_frame(const std::string& frame, std::vector<std::string>& warnings) {
  static const std::regex link(R"(^(agv([12])::kit_tray_\2)::kit_tray_\2::tray$)");
  static const std::regex box(R"(^shipping_box_([01])::box_base$)");
  std::smatch m;
  if (std::regex_match(frame, m, link)) return m[1].str();
  if (std::regex_match(frame, m, box)) {
    const int agv = std::stoi(m[1].str()) + 1;
    const std::string to = fmt::format("agv{0}::kit_tray_{0}", agv);
    warnings.push_back(fmt::format("frame '{}' (2018 shipping box) is {}'s tray here", frame, to));
    return to;
  }
  return frame;
}

/// gear.py's fill_demo_tray (2017) / fill_demo_shipment (2018, 2019): the first order's products
/// on the first tray at competition start.
bool fill_demo(const std::string& merged_text) {
  const YAML::Node root = YAML::Load(merged_text);
  const YAML::Node opt = root["options"];
  if (!opt || !opt.IsMap()) return false;
  for (const char* k : {"fill_demo_tray", "fill_demo_shipment"})
    if (opt[k] && opt[k].IsScalar() && opt[k].as<bool>(false)) return true;
  return false;
}

void add_demo_fill(orders::Trial& t, std::vector<std::string>& warnings) {
  if (t.orders.empty()) return;
  for (const auto& p : t.orders.front().products) {
    orders::SpawnModel s;
    s.frame = "agv1::kit_tray_1";
    s.name = "demo_" + p.name;
    s.type = p.type;
    s.pose = p.pose;
    t.spawns.push_back(s);
  }
  warnings.push_back(fmt::format("options: the demo fill puts {}'s {} products on agv1's tray",
                                 t.orders.front().id, t.orders.front().products.size()));
}

struct Replay {
  std::vector<metrics::Delivery> submissions;
  bool collision = false;
  std::vector<std::string> warnings;
};

metrics::Delivery to_submission(const sim::Delivery& d, const std::string& shipment,
                                const std::map<std::string, std::string>& colours) {
  metrics::Delivery s;
  s.agv = d.agv;
  s.time = d.time;
  s.shipment_type = shipment;
  for (const auto& p : d.parts) {
    const auto c = colours.find(p.name);
    s.parts.push_back({p.type, p.pose, p.faulty, c == colours.end() ? "" : c->second});
  }
  return s;
}

std::vector<metrics::OrderEvent> order_events(const sim::World& w, metrics::ScoreRules rules) {
  std::vector<metrics::OrderEvent> ev;
  for (const auto& a : w.announcements()) ev.push_back({a.time, metrics::scored_order(a.order, rules)});
  return ev;
}

/// ARIAC's task manager ends an order once all its shipments are submitted; then the next order
/// waiting for "no order in progress" may come.
void mark_completed_orders(sim::World& w, const Replay& r, const metrics::ScoreOptions& opt) {
  const metrics::TrialScore s = metrics::score_game(order_events(w, opt.rules), r.submissions,
                                                    r.collision, opt);
  for (const auto& o : s.orders)
    if (o.all_submitted()) (void)w.mark_order_completed(o.id);
}

void submit(sim::World& w, const Action& a, double time_limit,
            const std::map<std::string, std::string>& colours, const metrics::ScoreOptions& opt,
            Replay& r) {
  if (w.time() > time_limit) {
    r.warnings.push_back(fmt::format("t={:.3f}: '{}' ignored: the trial ended at {:.0f} s",
                                     w.time(), a.text, time_limit));
    return;
  }
  sim::Delivery d;
  if (w.deliver(a.agv)) {
    d = w.ground_truth().deliveries.back();
  } else {
    // The AGV is away with the parts locked to its tray. ARIAC's task manager reads the tray
    // contents (contacting + locked models) at the call; its 2019 wrong_agv case counts a second
    // submission made 5 s after the first, so it is recorded here too.
    d = w.read_tray(a.agv);
    r.warnings.push_back(fmt::format(
        "t={:.3f}: agv{} is not at its station; '{}' is recorded with the {} parts on its tray",
        w.time(), a.agv, a.text, d.parts.size()));
  }
  r.submissions.push_back(to_submission(d, a.shipment, colours));
  mark_completed_orders(w, r, opt);
}

metrics::ScoreRules rules_of(const std::string& s) {
  try {
    return metrics::parse_score_rules(s);
  } catch (const std::invalid_argument& e) {
    throw InputError("--rules", 0, e.what());
  }
}

int run_score(const ScoreArgs& args) {
  // stdout carries the JSON: the simulation's log goes to stderr.
  if (!spdlog::get("raekit-score"))
    spdlog::set_default_logger(spdlog::stderr_color_mt("raekit-score"));
  spdlog::set_level(spdlog::level::warn);

  if (args.rules != "auto") (void)rules_of(args.rules);  // refuse a bad value before any work
  if (!(args.settle >= 0) || !std::isfinite(args.settle))
    throw InputError("--settle", 0, "must be a finite number of seconds >= 0");
  std::vector<Action> actions;
  for (const auto& a : args.actions) actions.push_back(parse_action(a));

  const Merged merged = merge_files(args.files);
  orders::Trial trial;
  try {
    trial = orders::parse_trial(merged.text, "merged");
  } catch (const InputError& e) {
    throw merged.locate(e);
  }
  metrics::ScoreOptions opt;
  opt.rules = rules_of(args.rules == "auto" ? std::to_string(trial.year) : args.rules);
  Replay r;
  for (const auto& w : trial.warnings) r.warnings.push_back(relocate_warning(merged, w));
  if (fill_demo(merged.text)) add_demo_fill(trial, r.warnings);
  for (auto& s : trial.spawns) s.frame = map_frame(s.frame, r.warnings);
  const double time_limit = trial.time_limit > 0 ? trial.time_limit : kDefaultTimeLimit;

  std::vector<orders::PartInstance> parts = orders::plan_parts(trial, args.seed);
  std::map<std::string, std::string> colours;
  for (auto& p : parts) {
    p.frame = map_frame(p.frame, r.warnings);
    if (!p.colour.empty()) colours[p.name] = p.colour;
  }
  std::vector<sim::PartSpec> specs;
  try {
    specs = sim::parts_from_instances(parts);
  } catch (const InputError& e) {
    throw InputError(merged.name(), 0, e.message());
  }
  const sim::Cell cell = sim::build_cell(specs);
  sim::WorldOptions wo;
  wo.seed = args.seed;
  wo.sensors = false;  // nobody looks: the replay only reads the trays
  sim::World w(cell.model, cell.parts, trial, wo);

  // gear.py's competition start spawns the fill; the test harness waits before its actions.
  w.run_for(args.settle);
  for (const Action& a : actions) {
    switch (a.kind) {
      case Action::Wait:
        w.run_for(a.seconds);
        mark_completed_orders(w, r, opt);
        break;
      case Action::Submit: submit(w, a, time_limit, colours, opt, r); break;
      case Action::Collide: r.collision = true; break;
    }
  }

  const metrics::TrialScore score =
      metrics::score_game(order_events(w, opt.rules), r.submissions, r.collision, opt);
  metrics::RunResult res;
  res.order = merged.name();
  res.engine = "score";
  res.seed = args.seed;
  res.sim_time = w.time();
  res.cost = 0.0;
  res.warnings = r.warnings;
  metrics::apply_score(res, score);
  nlohmann::json j = metrics::to_json(res);
  j["files"] = args.files;
  j["actions"] = args.actions;
  j["game"] = metrics::to_json(score);
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

RAEKIT_COMMAND(
    "score",
    "Replay an ARIAC scoring test: merge the files as gear.py -f does, spawn the fill onto the "
    "trays, run the actions, print the result JSON",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<ScoreArgs>();
      sub.add_option("FILE", a->files, "ARIAC trial YAML files, merged in this order")->required();
      sub.add_option("-a,--action", a->actions,
                     "wait:SECONDS, submit_agv1:SHIPMENT, submit_agv2:SHIPMENT or collide_arms: "
                     "(repeatable, run in order)");
      sub.add_option("--rules", a->rules,
                     "ARIAC year whose scorer scores it: 2017 .. 2020, or auto (the year the "
                     "file's format says)")
          ->capture_default_str();
      sub.add_option("--seed", a->seed, "run seed (faulty fraction, belt jitter)")
          ->capture_default_str();
      sub.add_option("--settle", a->settle,
                     "simulated seconds between the start (the fill is spawned) and the first "
                     "action, as the upstream test harness waits")
          ->capture_default_str();
      return [a] { return run_score(*a); };
    });
