// `raekit run ORDER [--engine rae|rae-plan|upom] [--seed N] [--out result.json] [--trace trace.jsonl]
// [--quiet] [--max-time S] [--frames DIR] [--video out.mp4] [--fps N] [--camera NAME|all]
// [--size WxH] [--no-ghosts] [--tray-shots DIR] [--threads N --samples K --breadth B --horizon S --depth D --budget S
// --strict-budget --max-rollouts N --utility U --no-belt-prior --drop-prior P]`: one run of RAE
// (or RAE-Plan) on the simulated cell; prints a short summary and writes the result JSON.
// Exit 0 when the run completed (succeeded or not), 2 for bad input, 1 for an internal failure
// (main() maps the exceptions). Rendering only reads the simulation: metrics are the same with
// or without frames.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "raekit/common/error.hpp"
#include "raekit/common/params.hpp"
#include "raekit/domain/engines.hpp"
#include "raekit/domain/run.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/metrics/result.hpp"
#include "raekit/render/ghosts.hpp"
#include "raekit/render/image.hpp"
#include "raekit/render/recorder.hpp"

namespace {

namespace fs = std::filesystem;

struct RunArgs {
  raekit::domain::RunOptions opts;
  std::string out;
  raekit::render::RecorderOptions rec;
  std::string size = "640x480";
  std::vector<std::string> params;  ///< --param NAME=VALUE, set through the engine's ParamSet
  /// Flags shared by the planning engines (--threads, --depth, ...) as (flag, param, value):
  /// set through the chosen engine's ParamSet when it declares the parameter (rae-plan's are
  /// also bound to RunOptions::plan directly; upom's live in RunOptions::upom).
  struct Alias {
    std::string flag, param, value;
  };
  std::vector<Alias> aliases;
  bool no_ghosts = false;           ///< --no-ghosts: frames without target ghosts
  std::string tray_shots;           ///< --tray-shots DIR: a PNG of each tray at each delivery
};

/// The size of a tray shot: portrait, like the tray (0.5 x 0.7 m) under its tray{N}_top camera.
constexpr int kTrayShotWidth = 240, kTrayShotHeight = 360;

/// Records a flag shared by the planning engines, to be set through the engine's parameters.
void add_alias(RunArgs& a, const char* flag, const char* param, const std::string& value) {
  a.aliases.push_back({flag, param, value});
}
/// A CLI11 `each` callback recording flag `flag` as parameter `param`.
std::function<void(const std::string&)> alias_of(std::shared_ptr<RunArgs> a, const char* flag,
                                                 const char* param) {
  return [a = std::move(a), flag, param](const std::string& v) { add_alias(*a, flag, param, v); };
}

/// The engine's declared parameters set from --param (InputError naming a bad one: exit 2,
/// before the cell is built).
void apply_params(RunArgs& a) {
  if (a.opts.plan.strict_budget) add_alias(a, "--strict-budget", "strict_budget", "true");
  if (a.params.empty() && a.aliases.empty()) return;
  const raekit::ParamSet ps = a.opts.engine_params();
  for (const auto& al : a.aliases) {
    if (!ps.has(al.param)) continue;  // an engine without it ignores the flag (rae)
    try {
      ps.set(al.param, al.value);
    } catch (const std::invalid_argument& e) {
      throw raekit::InputError(al.flag, 0, fmt::format("engine {}: {}", a.opts.engine, e.what()));
    }
  }
  for (const auto& p : a.params) {
    try {
      ps.set(p);
    } catch (const std::invalid_argument& e) {
      throw raekit::InputError("--param", 0, fmt::format("engine {}: {}", a.opts.engine, e.what()));
    }
  }
}

/// The name of "name(args...)".
std::string head(const std::string& call) { return call.substr(0, call.find('(')); }

/// "get_part(1, gear_part) > m_from_bin > move_above", "waits for deliver(2)" (its stack runs a
/// command for no arm) or "idle": short enough for a 640 px frame.
std::string arm_line(const raekit::domain::ArmActivity& act) {
  if (act.task.empty()) return act.waits_for.empty() ? "idle" : "waits for " + act.waits_for;
  std::string s = fmt::format("{} > {} > {}", act.task, head(act.method), head(act.command));
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

raekit::render::OverlayInfo overlay_of(const raekit::domain::RunStatus& st) {
  raekit::render::OverlayInfo info;
  info.arm1 = arm_line(st.arms[0]);
  info.arm2 = arm_line(st.arms[1]);
  info.score = fmt::format("{}/{} ({} deliver{})", st.score, st.max_score, st.deliveries,
                           st.deliveries == 1 ? "y" : "ies");
  info.status = st.order.empty() ? "idle" : st.order;
  return info;
}

/// The agent's kits as a viewer's shipments (render::target_ghosts' input).
std::vector<raekit::render::ShipmentView> shipments_of(const raekit::domain::RunStatus& st) {
  std::vector<raekit::render::ShipmentView> v;
  v.reserve(st.kits.size());
  for (const auto& k : st.kits)
    v.push_back({k.order, k.shipment, k.destination, k.agv, k.delivered, k.cancelled});
  return v;
}

/// The target ghosts now: the agent's kits on the trays, judged by the trial year's scorer.
std::vector<raekit::render::TargetGhost> ghosts_now(const raekit::sim::World& w,
                                                    const raekit::domain::RunStatus& st) {
  raekit::metrics::ScoreOptions so;
  so.rules = raekit::metrics::rules_of_year(st.year);
  return raekit::render::target_ghosts(w, shipments_of(st), so);
}

/// "ariac2019_final_01" of "../shared/ariac/ariac2019_final_01.yaml".
std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

/// Takes a PNG of each tray at each delivery (--tray-shots DIR), ghosts included: what was
/// scored, next to where the parts should have been. Names are unique per run within a
/// directory (a sweep's runs may share one): <order>_<engine>_s<seed>_<n>_agv<N>.png.
class TrayShots {
 public:
  explicit TrayShots(const RunArgs& a) : a_(a) {}

  void on_tick(const raekit::sim::World& w, const raekit::domain::RunStatus& st) {
    const auto deliveries = w.delivery_count();
    if (deliveries <= seen_) return;
    const raekit::sim::GroundTruth truth = w.ground_truth();
    for (; seen_ < deliveries; ++seen_) {
      const int agv = truth.deliveries[seen_].agv;
      if (!renderer_) {
        raekit::render::RenderOptions ro = raekit::render::fast_render_options();
        ro.width = kTrayShotWidth;
        ro.height = kTrayShotHeight;
        renderer_ = std::make_unique<raekit::render::Renderer>(w.model(), ro);
        // The arms are not drawn: one often still stands over the tray it just filled.
        std::vector<int> arms;
        for (const char* b : {"arm1_base", "arm2_base"})
          arms.push_back(mj_name2id(w.model(), mjOBJ_BODY, b));
        renderer_->set_hidden_bodies(arms);
      }
      const auto ghosts = ghosts_now(w, st);
      std::vector<raekit::render::Ghost> drawn;
      nlohmann::json states = nlohmann::json::object();  // what the ghosts say: {"right": 3, ...}
      for (const auto& g : ghosts) {
        if (g.agv != agv) continue;
        drawn.push_back(g.drawn);
        const char* k = raekit::render::to_string(g.state);
        states[k] = states.value(k, 0) + 1;
      }
      // The shipment delivered: the one the tray showed (its kit is still undelivered while
      // the AGV drives off).
      std::string order;
      int shipment = -1;
      for (const auto& k : st.kits)
        if (!k.cancelled && k.agv == agv && !k.delivered) {
          order = k.order;
          shipment = k.shipment;
          break;
        }
      const raekit::render::Image img = renderer_->render(
          w.data(), fmt::format("tray{}_top", agv), nullptr, a_.no_ghosts ? nullptr : &drawn);
      const fs::path path =
          fs::path(a_.tray_shots) / fmt::format("{}_{}_s{}_{}_agv{}.png", stem_of(a_.opts.order),
                                                a_.opts.engine, a_.opts.seed, seen_ + 1, agv);
      raekit::render::write_png(path.string(), img);
      shots_.push_back({{"agv", agv},
                        {"order", order},
                        {"shipment", shipment},
                        {"time", truth.deliveries[seen_].time},
                        {"path", path.string()},
                        {"ghosts", states}});
    }
  }
  [[nodiscard]] const nlohmann::json& shots() const { return shots_; }

 private:
  const RunArgs& a_;
  std::unique_ptr<raekit::render::Renderer> renderer_;
  std::size_t seen_ = 0;
  nlohmann::json shots_ = nlohmann::json::array();
};

/// --tray-shots DIR: created now (InputError naming the option if it cannot be).
void prepare_tray_shots(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw raekit::InputError("--tray-shots", 0,
                             fmt::format("cannot create the directory '{}'{}", dir,
                                         ec ? ": " + ec.message() : std::string()));
}

int run(RunArgs& a) {
  raekit::domain::RunHooks hooks;
  std::unique_ptr<raekit::render::RunRecorder> recorder;
  std::unique_ptr<TrayShots> trays;
  if (a.rec.enabled()) {
    std::tie(a.rec.width, a.rec.height) = raekit::render::parse_size(a.size);
    raekit::render::preflight(a.rec);  // options, video dir, ffmpeg: before the cell is built
  }
  if (!a.tray_shots.empty()) {
    prepare_tray_shots(a.tray_shots);
    trays = std::make_unique<TrayShots>(a);
  }
  if (a.rec.enabled() || trays) {
    hooks.on_tick = [&](const raekit::sim::World& w, const raekit::domain::RunStatus& st) {
      if (a.rec.enabled()) {
        if (!recorder)  // camera and size checks need the model: first tick, before any frame
          recorder = std::make_unique<raekit::render::RunRecorder>(w.model(), a.rec);
        if (recorder->due(w.time())) {
          std::vector<raekit::render::Ghost> ghosts;
          if (!a.no_ghosts) ghosts = raekit::render::drawn(ghosts_now(w, st));
          (void)recorder->on_tick(w, overlay_of(st), &ghosts);
        }
      }
      if (trays) trays->on_tick(w, st);
    };
  }
  apply_params(a);
  raekit::metrics::RunResult r = raekit::domain::run_order(a.opts, hooks);
  if (recorder) std::cerr << recorder->finish().describe() << "\n";
  // The files written besides the result (a new field: runs without any have none).
  if (!a.opts.trace.empty()) r.artifacts["trace"] = a.opts.trace;
  if (!a.rec.video_path.empty()) r.artifacts["video"] = a.rec.video_path;
  if (!a.rec.frames_dir.empty()) r.artifacts["frames"] = a.rec.frames_dir;
  if (trays) r.artifacts["tray_shots"] = trays->shots();
  if (!a.out.empty()) raekit::metrics::write_result_atomic(a.out, r);
  std::cout << fmt::format(
      "{}: score {}/{} {} | sim {:.1f} s, wall {:.1f} s | cost {:.1f} | retries {}, "
      "failed commands {}{}\n",
      r.order, r.score, r.max_score, r.success ? "SUCCESS" : "incomplete", r.sim_time,
      r.wall_time, r.cost, r.retries, r.failed_commands,
      r.rollouts > 0 ? fmt::format(" | planning {:.1f} s, {} rollouts", r.planning_time,
                                   r.rollouts)
                     : std::string());
  for (const auto& l : r.lost) std::cout << "  lost: " << l << "\n";
  return 0;
}

}  // namespace

RAEKIT_COMMAND(
    "run", "Run an order on the simulated cell with RAE and score it",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<RunArgs>();
      sub.add_option("ORDER", a->opts.order, "Order file (ARIAC trial YAML)")->required();
      sub.add_option("--engine", a->opts.engine, "Method selector (rae, rae-plan, upom; `raekit engines`)")
          ->capture_default_str();
      sub.add_option("--seed", a->opts.seed, "Seed of the world, sensors, planner and selector")
          ->capture_default_str()
          ->check(raekit::app::at_least(0));
      sub.add_option("--out", a->out, "Write the result JSON here");
      sub.add_option("--trace", a->opts.trace, "Write a JSONL trace of decisions and commands");
      sub.add_flag("-q,--quiet", a->opts.quiet, "No progress on stderr");
      sub.add_option("--max-time", a->opts.max_time,
                     "Maximum simulated seconds (0: the time limit + 5 s, or 1500 s)")
          ->capture_default_str();
      sub.add_option("--max-wall", a->opts.max_wall,
                     "Stop the run after this many wall-clock seconds (0: never); the result "
                     "says stopped: max_wall")
          ->capture_default_str();
      sub.add_option("--frames", a->rec.frames_dir, "Write numbered PNG frames to this directory");
      sub.add_option("--video", a->rec.video_path, "Write an H.264 MP4 of the run (needs ffmpeg)");
      sub.add_option("--fps", a->rec.fps, "Frames per simulated second")->capture_default_str();
      sub.add_option("--camera", a->rec.camera,
                     "Camera for frames/video (overview, bins_1_3, belt, tray1, arm1, "
                     "free:overview, ...) or 'all'")
          ->capture_default_str();
      sub.add_option("--size", a->size, "Frame size WxH")->capture_default_str();
      sub.add_flag("--no-ghosts", a->no_ghosts,
                   "Frames and tray shots without the target ghosts (each wanted product drawn "
                   "translucent at its target pose: green when a right part lies there within "
                   "ARIAC's tolerance, red a wrong or faulty one, amber misaligned)");
      sub.add_option("--tray-shots", a->tray_shots,
                     "Write a PNG of each tray at each delivery to this directory (its paths go "
                     "to the result's artifacts.tray_shots)");
      // Look-ahead options of planning engines (rae-plan); other engines ignore them.
      auto& p = a->opts.plan;
      // The flags rae-plan and upom share: bound to RunOptions::plan and also applied through
      // the chosen engine's parameters (apply_params), which is how upom gets them.
      sub.add_option("--threads", p.threads,
                     "rae-plan, upom: rollout worker threads (default: cores)")
          ->check(raekit::app::at_least(1))
          ->each(alias_of(a, "--threads", "threads"));
      sub.add_option("--samples", p.samples, "rae-plan: rollouts per candidate method (k)")
          ->capture_default_str()
          ->check(raekit::app::at_least(1));
      sub.add_option("--breadth", p.breadth,
                     "rae-plan: candidates evaluated per decision, in method order (b; 0 = all)")
          ->capture_default_str()
          ->check(raekit::app::at_least(0));
      sub.add_option("--horizon", p.horizon_s,
                     "rae-plan: simulated seconds per rollout (0 = to the method's end)")
          ->capture_default_str()
          ->check(raekit::app::finite_non_negative())
          ->each(alias_of(a, "--horizon", "horizon"));
      sub.add_option("--depth", p.depth,
                     "rae-plan: refinement depth limit of a rollout; upom: refinements before "
                     "the cut (d_max)")
          ->capture_default_str()
          ->check(raekit::app::at_least(1))
          ->each(alias_of(a, "--depth", "depth"));
      sub.add_option("--budget", p.decision_budget_s,
                     "rae-plan: wall seconds per decision (0 = none; reported unless "
                     "--strict-budget)")
          ->capture_default_str()
          ->check(raekit::app::finite_non_negative())
          ->each(alias_of(a, "--budget", "budget"));
      sub.add_flag("--strict-budget", p.strict_budget,
                   "rae-plan: past the budget, take RAE's choice; upom: start no batch (results "
                   "then depend on load)");
      sub.add_option("--max-rollouts", p.max_rollouts,
                     "rae-plan: deterministic cap on rollouts per decision (0 = none)")
          ->capture_default_str()
          ->check(raekit::app::at_least(0));
      sub.add_option_function<std::string>(
             "--physics",
             // Defined before --timestep and --no-sleep: CLI11 runs the callbacks in that
             // order, so those refine the preset whatever their place on the line.
             [a](const std::string& v) {
               a->opts.physics = v == "fast" ? raekit::domain::PhysicsOptions::fast()
                                             : raekit::domain::PhysicsOptions::full();
             },
             "fast (default: resting parts asleep, about 2.5x cheaper) or full (every part "
             "integrated, the reference fast is tested against); docs/physics.md")
          ->check(CLI::IsMember({"fast", "full"}));
      sub.add_option("--timestep", a->opts.physics.timestep,
                     "MuJoCo timestep in s (divides the 10 ms control period; coarser ones were measured "
                     "less exact, docs/physics.md)")
          ->capture_default_str();
      sub.add_flag("--no-sleep", [a](std::int64_t) { a->opts.physics.sleep = false; },
                   "Integrate every part, also those at rest");
      sub.add_flag("--sleep", [a](std::int64_t) { a->opts.physics.sleep = true; },
                   "Parts at rest sleep (what --physics fast sets)");
      sub.add_option_function<std::string>(
             "--kits",
             [a](const std::string& v) { a->opts.methods.kits_at_once = v == "at-once"; },
             "at-once (default: an order's kits on both AGVs built at once, an arm each) or "
             "one-at-a-time")
          ->check(CLI::IsMember({"at-once", "one-at-a-time"}));
      sub.add_option("--stock-spare", a->opts.methods.stock_spare,
                     "Belt parts of a type no live kit wants that an idle arm stores in a bin (a "
                     "belt part passes once; a later order may want it); 0: never")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--flip-tries", a->opts.methods.flip_tries,
                     "Two-arm flips (hand-overs) of an upside-down target before a part is placed "
                     "upright (presence and bonus kept); 0: never flip")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      sub.add_flag("--no-reclaim", [a](std::int64_t) { a->opts.methods.reclaim = false; },
                   "A slot with no part left never takes one from another kit's tray (m_reclaim; "
                   "an ablation)");
      sub.add_flag("--no-belt-prior", [a](std::int64_t) { a->opts.rollout_arrivals = false; },
                   "rae-plan: rollouts do not sample future belt arrivals (an ablation)");
      sub.add_option_function<std::string>(
             "--rollout-physics", [](const std::string&) {},
             "rae-plan/upom: rollouts' physics, full (default: as the cell) or kinematic (arm "
             "transits followed kinematically while nothing else can move; docs/rae_plan.md)")
          ->check(CLI::IsMember({"full", "kinematic"}))
          ->each(alias_of(a, "--rollout-physics", "rollout_physics"));
      sub.add_option("--drop-prior", a->opts.drop_region_prior,
                     "rae-plan: probability that a spot where a grip was lost is a drop region "
                     "in a rollout")
          ->capture_default_str()
          ->check(CLI::Range(0.0, 1.0));
      sub.add_option_function<std::string>(
             "--utility",
             [a](const std::string& u) {
               // rae-plan's names set RunOptions::plan; upom's (efficiency, success) reach
               // upom through its parameters; a name neither knows is refused here.
               if (u == "efficiency" || u == "success") {
                 add_alias(*a, "--utility", "utility", u);
                 return;
               }
               try {
                 a->opts.plan.utility = raekit::planning::utility_from_string(u);
               } catch (const std::invalid_argument& e) {
                 throw CLI::ValidationError(
                     "--utility", std::string(e.what()) + "; upom: efficiency or success");
               }
               add_alias(*a, "--utility", "utility", u);
             },
             "rae-plan: success_then_efficiency (default) or expected_efficiency; upom: "
             "efficiency (default) or success");
      // UPOM's own (docs/upom.md); other engines ignore them.
      auto& u = a->opts.upom;
      sub.add_option("--rollouts", u.rollouts, "upom: rollouts per decision (n_ro)")
          ->capture_default_str()
          ->check(raekit::app::at_least(1));
      sub.add_option("--exploration", u.exploration,
                     "upom: UCB1 constant C (values scaled by the node's best mean)")
          ->capture_default_str()
          ->check(raekit::app::finite_non_negative());
      sub.add_option("--batch", u.batch,
                     "upom: rollouts run against the same tree (the determinism unit)")
          ->capture_default_str()
          ->check(raekit::app::at_least(1));
      sub.add_option_function<std::string>(
             "--heuristic",
             [a](const std::string& h) {
               try {
                 a->opts.upom.heuristic = raekit::planning::upom_heuristic_from_string(h);
               } catch (const std::invalid_argument& e) {
                 throw CLI::ValidationError("--heuristic", e.what());
               }
             },
             "upom: the value at the depth cut: none (default) or cost-to-go");
      sub.add_option("--param", a->params,
                     "An engine parameter NAME=VALUE (repeatable), as the engine declares it "
                     "(`raekit engines` lists them); the flags above are its aliases");
      return [a] { return run(*a); };
    });
