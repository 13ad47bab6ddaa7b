// `raekit scene ORDER.yaml -o cell.xml`: the populated cell as ONE self-contained MJCF file that
// mujoco-compile, mujoco-testspeed and mujoco-simulate load as is.
#include <spdlog/spdlog.h>

#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "raekit/common/atomic_file.hpp"
#include "raekit/domain/run.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/sim/scene.hpp"

namespace {

struct SceneArgs {
  std::string order;
  std::string output = "cell.xml";
  std::uint64_t seed = 1;
  bool no_check = false;
  double timestep = raekit::domain::PhysicsOptions::kSceneTimestep;
};

}  // namespace

RAEKIT_COMMAND("scene", "Write the populated MuJoCo cell of an order file (one MJCF file)",
               [](CLI::App& sub) -> std::function<int()> {
                 auto a = std::make_shared<SceneArgs>();
                 sub.add_option("order", a->order, "ARIAC trial YAML file")->required();
                 sub.add_option("-o,--output", a->output, "output MJCF file")
                     ->capture_default_str();
                 sub.add_option("--seed", a->seed, "run seed (faulty parts, belt jitter)")
                     ->capture_default_str();
                 sub.add_option("--timestep", a->timestep,
                                "MuJoCo timestep in s (raekit run's --timestep; the default is "
                                "the scene's and a run's)")
                     ->capture_default_str();
                 sub.add_flag("--no-check", a->no_check,
                              "skip compiling the result with MuJoCo before writing");
                 return [a]() -> int {
                   const raekit::orders::Trial trial = raekit::orders::load_trial(a->order);
                   for (const auto& w : trial.warnings) std::cerr << w << "\n";
                   raekit::domain::PhysicsOptions physics;
                   physics.timestep = a->timestep;
                   physics.validate();  // InputError (exit 2) unless it divides 10 ms
                   raekit::sim::SceneOptions so;
                   so.timestep = a->timestep;
                   const raekit::sim::Scene scene = raekit::sim::build_scene(trial, a->seed, so);
                   if (!a->no_check) (void)raekit::sim::compile_mjcf(scene.xml, a->output);
                   raekit::write_file_atomic(a->output, scene.xml);
                   std::cout << a->output << ": " << scene.parts.parts.size() << " parts\n";
                   return 0;
                 };
               });
