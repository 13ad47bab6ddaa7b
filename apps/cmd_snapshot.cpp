// `raekit snapshot ORDER -o cell.png [--camera NAME|all] [--size WxH] [--at SECONDS] [--no-ghosts]`:
// an off-screen picture of the populated cell (OSMesa: no display needed), after simulating `--at`
// seconds, with the target ghosts of the orders announced by then (render/ghosts.hpp).
#include <spdlog/spdlog.h>

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/orders/parse.hpp"
#include "raekit/render/ghosts.hpp"
#include "raekit/render/image.hpp"
#include "raekit/render/renderer.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

namespace {

struct SnapshotArgs {
  std::string order;
  std::string output = "cell.png";
  std::string camera = "overview";
  std::string size = "1280x720";
  double at = 0.0;
  std::uint64_t seed = 1;
  bool no_ghosts = false;
};

/// "WxH" -> (w, h); bad text is an InputError naming the option.
std::pair<int, int> parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > 8192 || h > 8192)
    throw raekit::InputError("--size", 0, "expected WxH between 16x16 and 8192x8192, got '" + s + "'");
  return {w, h};
}

/// out.png + camera -> out_camera.png (for --camera all).
std::string camera_path(const std::string& out, const std::string& cam) {
  std::filesystem::path p(out);
  std::string name = cam;
  for (char& c : name)
    if (c == ':') c = '_';
  return (p.parent_path() / (p.stem().string() + "_" + name + p.extension().string())).string();
}

int snapshot(const SnapshotArgs& a) {
  const auto [w, h] = parse_size(a.size);
  if (a.at < 0 || a.at > 3600)
    throw raekit::InputError("--at", 0, "expected 0..3600 seconds");
  const raekit::orders::Trial trial = raekit::orders::load_trial(a.order);
  for (const auto& warning : trial.warnings) std::cerr << warning << "\n";
  raekit::sim::Cell cell = raekit::sim::build_cell(trial, a.seed);
  raekit::sim::World world(cell.model, cell.parts, trial, raekit::sim::WorldOptions{.seed = a.seed});
  if (a.at > 0 && world.run_for(a.at) == raekit::sim::StepStatus::Unstable) {
    std::cerr << "raekit snapshot: the simulation became unstable before t=" << a.at << "\n";
    return 1;
  }
  raekit::render::RenderOptions ro;
  ro.width = w;
  ro.height = h;
  raekit::render::Renderer renderer(world.model(), ro);
  // The target ghosts of the orders announced by now. Before the first step (--at 0) the World
  // has announced nothing yet: what its announcer announces at this instant.
  std::vector<raekit::sim::Announcement> announced = world.announcements();
  if (announced.empty()) {
    raekit::sim::OrderAnnouncer announcer(trial.orders);
    announced = announcer.tick(world.time(), {});
  }
  raekit::metrics::ScoreOptions so;
  so.rules = raekit::metrics::rules_of_year(trial.year);
  const auto targets = raekit::render::target_ghosts(
      world, raekit::render::announced_shipments(announced), so, &announced);
  const std::vector<raekit::render::Ghost> ghosts = raekit::render::drawn(targets);
  std::vector<std::string> cameras;
  if (a.camera == "all") {
    cameras = raekit::render::camera_names(world.model());
  } else {
    cameras = {a.camera};
  }
  for (const auto& cam : cameras) {
    raekit::render::Image img;
    try {
      img = renderer.render(world.data(), cam, nullptr, a.no_ghosts ? nullptr : &ghosts);
    } catch (const std::invalid_argument& e) {
      throw raekit::InputError("--camera", 0, e.what());
    }
    const std::string path = a.camera == "all" ? camera_path(a.output, cam) : a.output;
    raekit::render::write_png(path, img);
    std::cout << path << ": " << img.width << "x" << img.height << " from camera '" << cam
              << "' at t=" << world.time() << " s\n";
  }
  if (!a.no_ghosts) {  // what the ghosts say, one line per tray
    for (int agv = 1; agv <= 2; ++agv) {
      std::map<std::string, int> by_state;
      std::string shipment;
      for (const auto& g : targets) {
        if (g.agv != agv) continue;
        ++by_state[raekit::render::to_string(g.state)];
        shipment = fmt::format("{} shipment {}", g.order, g.shipment);
      }
      if (by_state.empty()) continue;
      std::string counts;
      for (const auto& [state, n] : by_state) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, state);
      std::cout << fmt::format("ghosts on tray {}: {} ({})\n", agv, shipment, counts);
    }
  }
  for (const auto& warning : world.warnings()) std::cerr << "warning: " << warning << "\n";
  return 0;
}

}  // namespace

RAEKIT_COMMAND("snapshot", "Render the populated cell off-screen to PNG (no display needed)",
               [](CLI::App& sub) -> std::function<int()> {
                 auto a = std::make_shared<SnapshotArgs>();
                 sub.add_option("order", a->order, "ARIAC trial YAML file")->required();
                 sub.add_option("-o,--output", a->output, "output PNG file")->capture_default_str();
                 sub.add_option("--camera", a->camera,
                                "camera name (overview, trays, bins_1_3, bins_4_6, belt, tray1, "
                                "tray2, tray1_top, arm1, arm2, free:overview, ...) or 'all'")
                     ->capture_default_str();
                 sub.add_option("--size", a->size, "image size WxH")->capture_default_str();
                 sub.add_option("--at", a->at, "simulate this many seconds first")
                     ->capture_default_str();
                 sub.add_option("--seed", a->seed, "run seed")->capture_default_str();
                 sub.add_flag("--no-ghosts", a->no_ghosts,
                              "no target ghosts (each wanted product of the announced orders "
                              "drawn translucent at its target pose on its tray)");
                 return [a] { return snapshot(*a); };
               });
