// `raekit parts ORDER.yaml [--json] [--seed N]`: every part instance of a trial, with ARIAC's
// model name (what `faulty_products` names) beside raekit's body id, where it starts, and whether
// it is faulty in the run of that seed.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.hpp"
#include "raekit/common/error.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

namespace {

using raekit::orders::PartInstance;

struct PartsArgs {
  std::string file;
  bool json = false;
  std::uint64_t seed = 1;
};

/// `where`: the bin, the belt, or the models_to_spawn reference frame.
std::string where(const PartInstance& p) {
  if (p.source == PartInstance::Source::Bin) return fmt::format("bin{}", p.bin);
  if (p.source == PartInstance::Source::Belt) return "belt";
  return p.spawn_frame.empty() ? p.frame : p.spawn_frame;
}

nlohmann::json to_json(const PartInstance& p) {
  nlohmann::json j;
  j["name"] = p.ariac_name.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.ariac_name);
  j["id"] = p.name;
  j["type"] = p.type;
  j["where"] = where(p);
  if (p.source == PartInstance::Source::Bin) j["grid"] = {p.grid_x, p.grid_y};
  if (p.source == PartInstance::Source::Belt) {
    j["belt_index"] = p.belt_index;
    j["spawn_time"] = p.spawn_time;
  }
  if (p.source == PartInstance::Source::Spawn) j["spawn"] = p.spawn;
  j["faulty"] = p.faulty;
  return j;
}

int run(const PartsArgs& a) {
  try {
    const auto t = raekit::orders::load_trial(a.file);
    for (const auto& w : t.warnings) std::cerr << "warning: " << w << "\n";
    const auto parts = raekit::orders::plan_parts(t, a.seed);
    if (a.json) {
      for (const auto& p : parts) std::cout << to_json(p).dump() << "\n";
      return 0;
    }
    std::cout << fmt::format("{:<22} {:<20} {:<16} {:<18} {:>8} {}\n", "name (ARIAC)", "id",
                             "type", "where", "time", "faulty");
    for (const auto& p : parts) {
      std::string at = where(p);
      if (p.source == PartInstance::Source::Bin) at += fmt::format(" ({},{})", p.grid_x, p.grid_y);
      if (p.source == PartInstance::Source::Spawn) at += " " + p.spawn;
      const std::string time =
          p.source == PartInstance::Source::Belt ? fmt::format("{:.2f}", p.spawn_time) : "";
      std::cout << fmt::format("{:<22} {:<20} {:<16} {:<18} {:>8} {}\n",
                               p.ariac_name.empty() ? "-" : p.ariac_name, p.name, p.type, at, time,
                               p.faulty ? "faulty" : "");
    }
    return 0;
  } catch (const raekit::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

}  // namespace

RAEKIT_COMMAND("parts",
               "List every part instance of a trial: ARIAC's name, raekit's id, where, faulty",
               [](CLI::App& sub) -> std::function<int()> {
                 auto args = std::make_shared<PartsArgs>();
                 sub.add_option("ORDER", args->file, "Order file (ARIAC trial YAML)")->required();
                 sub.add_flag("--json", args->json, "One JSON object per part and line");
                 sub.add_option("--seed", args->seed,
                                "Run seed: decides raekit.faulty_fraction's extra faulty parts "
                                "and the belt jitter (default 1)")
                     ->check(raekit::app::at_least(0));
                 return [args] { return run(*args); };
               });
