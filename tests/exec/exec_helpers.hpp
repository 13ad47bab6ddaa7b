#pragma once
// Helpers of the exec tests: a cell with one gasket in the middle of each bin, a World over it and
// a CellPlatform + RunLoop. The tests read the ground truth; the platform never does.
#include <memory>
#include <string>
#include <vector>

#include "raekit/exec/platform.hpp"
#include "raekit/exec/run_loop.hpp"
#include "raekit/sim/layout.hpp"
#include "raekit/sim/scene.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::exec::exectest {

namespace L = sim::layout;

/// Where the part of bin b (1..6) lies (world, origin = bottom centre).
inline Eigen::Vector3d part_xyz(int bin) { return {L::kBinX, L::kBinY[bin - 1], L::kBinFloorZ}; }
inline std::string part_name(int bin) { return "gasket_part_" + std::to_string(bin); }

/// The arm (0, 1) that reaches bin b: arm1 (y > 0) bins 4..6, arm2 bins 1..3.
inline int arm_for_bin(int bin) { return bin >= 4 ? 0 : 1; }

struct Cell {
  sim::Cell cell;
  orders::Trial trial;
  std::unique_ptr<sim::World> world;
  std::unique_ptr<CellPlatform> platform;
  std::unique_ptr<RunLoop> loop;

  /// The compiled cell, built once per process (compiling takes seconds; the model is immutable).
  static const sim::Cell& shared_cell() {
    static const sim::Cell c = [] {
      std::vector<sim::PartSpec> parts;
      for (int b = 1; b <= 6; ++b) {
        sim::PartSpec p;
        p.name = part_name(b);
        p.type = "gasket_part";
        p.pose.xyz = part_xyz(b);
        parts.push_back(p);
      }
      return sim::build_cell(parts);
    }();
    return c;
  }

  explicit Cell(PlatformOptions po = {}, std::uint64_t world_seed = 1)
      : Cell(shared_cell(), std::move(po), world_seed) {}

  /// The same over another cell (other parts).
  Cell(sim::Cell c, PlatformOptions po, std::uint64_t world_seed = 1) {
    cell = std::move(c);
    trial.time_limit = 1000;
    sim::WorldOptions wo;
    wo.seed = world_seed;
    world = std::make_unique<sim::World>(cell.model, cell.parts, trial, wo);
    platform = std::make_unique<CellPlatform>(*world, po);
    loop = std::make_unique<RunLoop>(*world, *platform);
  }

  acting::CommandStatus run(const acting::Command& c, double max_seconds = 60.0) {
    const auto id = platform->start(c);
    return loop->wait_for(id, max_seconds);
  }
};

}  // namespace raekit::exec::exectest
