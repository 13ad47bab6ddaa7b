#include "raekit/motion/stand_in_cell.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "raekit/sim/layout.hpp"

namespace raekit::motion {
namespace L = sim::layout;
namespace {

std::string read_template(const std::string& file) {
  const std::string path = std::string(RAEKIT_SOURCE_DIR) + "/scenes/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read arm template " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string substitute(std::string text, int arm) {
  const std::string name = L::arm_name(arm), y = fmt::format("{}", L::kArmBaseY[arm]);
  for (auto [key, value] : {std::pair<std::string, std::string>{"@A@", name}, {"@Y@", y}}) {
    for (auto p = text.find(key); p != std::string::npos; p = text.find(key, p + value.size()))
      text.replace(p, key.size(), value);
  }
  return text;
}

std::string box(const std::string& name, double x, double y, double z, double hx, double hy,
                double hz) {
  return fmt::format(R"(<geom name="{}" type="box" pos="{} {} {}" size="{} {} {}"/>)", name, x, y,
                     z, hx, hy, hz);
}

}  // namespace

std::string arm_mjcf(int arm) { return substitute(read_template("arm.xml.in"), arm); }
std::string arm_actuators_mjcf(int arm) {
  return substitute(read_template("arm_actuators.xml.in"), arm);
}

std::string stand_in_cell_mjcf(const StandInCellOptions& o) {
  std::string w;
  if (o.with_cell) {
    w += R"(<geom name="floor" type="plane" size="10 10 0.1"/>)";
    // One rail under both carriages (carriage bottom at z = base - 0.08).
    const double rail_top = L::kArmBaseZ - 0.08;
    w += fmt::format(R"(<body name="rail">{}</body>)",
                     box("rail", L::kArmBaseX, 0, rail_top / 2, 0.08, 2.4, rail_top / 2));
    const double wall = 0.02, top = L::kBinFloorZ + o.bin_wall_height, h = L::kBinSize / 2;
    for (int b = 1; b <= L::kNumBins; ++b) {
      const double x = L::kBinX, y = L::kBinY[b - 1], fz = L::kBinFloorZ;
      std::string g = box(fmt::format("bin{}_floor", b), x, y, fz / 2, h, h, fz / 2);
      g += box(fmt::format("bin{}_wall_n", b), x + h - wall / 2, y, (fz + top) / 2, wall / 2, h,
               (top - fz) / 2);
      g += box(fmt::format("bin{}_wall_s", b), x - h + wall / 2, y, (fz + top) / 2, wall / 2, h,
               (top - fz) / 2);
      g += box(fmt::format("bin{}_wall_e", b), x, y + h - wall / 2, (fz + top) / 2, h, wall / 2,
               (top - fz) / 2);
      g += box(fmt::format("bin{}_wall_w", b), x, y - h + wall / 2, (fz + top) / 2, h, wall / 2,
               (top - fz) / 2);
      w += fmt::format(R"(<body name="bin{}">{}</body>)", b, g);
    }
    w += fmt::format(R"(<body name="belt">{}</body>)",
                     box("belt", L::kBeltX, 0, L::kBeltTopZ / 2, L::kBeltWidth / 2,
                         (L::kBeltYStart - L::kBeltYEnd) / 2, L::kBeltTopZ / 2));
    for (int a = 1; a <= L::kNumAgvs; ++a) {
      const auto t = L::tray_origin(a);
      w += fmt::format(R"(<body name="agv{}">{}</body>)", a,
                       box(fmt::format("agv{}_tray", a), t.x(), t.y(), t.z() / 2,
                           L::kTraySizeX / 2, L::kTraySizeY / 2, t.z() / 2));
    }
  }
  std::string act;
  if (o.with_arms) {
    for (int i = 0; i < L::kNumArms; ++i) {
      w += arm_mjcf(i);
      act += arm_actuators_mjcf(i);
    }
  }
  w += o.extra_worldbody;
  return fmt::format(R"(<mujoco model="motion_stand_in_cell">
<compiler autolimits="true" angle="radian"/>
<option timestep="0.002"/>
<asset>
{}
</asset>
<worldbody>
{}
</worldbody>
<actuator>
{}
</actuator>
</mujoco>
)",
                     o.extra_assets, w, act);
}

}  // namespace raekit::motion
