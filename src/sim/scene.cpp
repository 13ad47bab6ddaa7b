#include "raekit/sim/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "raekit/common/error.hpp"
#include "raekit/sim/events.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::sim {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read scene file {}", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size())
    s.replace(pos, from.size(), to);
}

void replace_once(std::string& s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos)
    throw std::runtime_error(fmt::format("scenes/cell.xml: marker '{}' missing", from));
  s.replace(pos, from.size(), to);
}

std::string quat_text(const Pose& p) {
  const Eigen::Quaterniond q = p.quaternion().normalized();
  return fmt::format("{:.9g} {:.9g} {:.9g} {:.9g}", q.w(), q.x(), q.y(), q.z());
}

std::string part_geoms(const std::string& name, const std::string& type,
                       const std::string& colour) {
  using namespace layout;
  // A geom's explicit rgba takes precedence over its material's colour in MuJoCo, so a coloured
  // part keeps its type's material (specular, shininess) in its own colour.
  const std::string rgba = colour.empty() ? "" : fmt::format(" rgba=\"{}\"", colour_rgba(colour));
  const auto cyl = [&](int k, double r, double h, double z, double mass) {
    return fmt::format(
        "      <geom name=\"{}_g{}\" class=\"part\" type=\"cylinder\" size=\"{:g} {:g}\" "
        "pos=\"0 0 {:g}\" mass=\"{:g}\" material=\"{}\"{}/>\n",
        name, k, r, h / 2, z, mass, type.substr(0, type.size() - 5), rgba);
  };
  const auto box = [&](double x, double y, double h, double mass) {
    return fmt::format(
        "      <geom name=\"{}_g0\" class=\"part\" type=\"box\" size=\"{:g} {:g} {:g}\" "
        "pos=\"0 0 {:g}\" mass=\"{:g}\" material=\"{}\"{}/>\n",
        name, x / 2, y / 2, h / 2, h / 2, mass, type.substr(0, type.size() - 5), rgba);
  };
  if (type == "gear_part") return cyl(0, kGearRadius, kGearHeight, kGearHeight / 2, 0.08);
  if (type == "piston_rod_part") return box(kPistonRodX, kPistonRodY, kPistonRodHeight, 0.1);
  if (type == "gasket_part") return box(kGasketX, kGasketY, kGasketHeight, 0.15);
  if (type == "disk_part") return cyl(0, kDiskRadius, kDiskHeight, kDiskHeight / 2, 0.2);
  if (type == "pulley_part") {
    // Flanged: two wide discs and a narrower hub.
    const double flange = 0.012, hub = kPulleyHeight - 2 * flange;
    return cyl(0, kPulleyRadius, flange, flange / 2, 0.2) +
           cyl(1, kPulleyHubRadius, hub, flange + hub / 2, 0.2) +
           cyl(2, kPulleyRadius, flange, kPulleyHeight - flange / 2, 0.2);
  }
  throw std::invalid_argument(fmt::format("unknown part type '{}'", type));
}

}  // namespace

std::string colour_rgba(const std::string& colour) {
  // ARIAC 2020's part colours, saturated enough to tell apart in the overview camera.
  if (colour == "red") return "0.85 0.12 0.1 1";
  if (colour == "green") return "0.15 0.7 0.2 1";
  if (colour == "blue") return "0.12 0.3 0.85 1";
  throw std::invalid_argument(fmt::format("unknown part colour '{}' (red, green or blue)", colour));
}

SceneOptions SceneOptions::auto_sizes(std::size_t n_parts) const {
  // Measured peaks (maxuse_con / maxuse_efc / maxuse_stack over whole runs): at most ~7
  // contacts per part plus the arms (ARIAC qual_b_1, 37 parts: 175 contacts, 1051 rows,
  // 0.3 M stack), ~6 rows per elliptic contact, ~300 stack numbers per row. About 3x margin.
  SceneOptions o = *this;
  const int n = static_cast<int>(std::min<std::size_t>(n_parts, 2000));
  if (o.nconmax == 0) o.nconmax = 100 + 12 * n;
  if (o.njmax == 0) o.njmax = 6 * o.nconmax;
  if (o.nstack == 0) o.nstack = std::max(500000, 400 * o.njmax);
  return o;
}

void SceneOptions::validate() const {
  if (!(timestep > 0) || timestep > 0.01)
    throw std::invalid_argument(fmt::format("scene timestep {} outside (0, 0.01]", timestep));
  if (nconmax < 0 || njmax < 0 || nstack < 0)
    throw std::invalid_argument("scene nconmax, njmax and nstack must be >= 0 (0: auto)");
  if (scene_dir.empty()) throw std::invalid_argument("scene_dir is empty");
}

int PartRegistry::find(const std::string& name) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return static_cast<int>(i);
  return -1;
}

Pose frame_to_world(const std::string& frame, const Pose& pose) {
  Pose f;
  if (frame == "belt") {
    f.xyz = layout::belt_origin();
  } else {
    f = resolve_frame(frame);  // throws InputError for an unknown frame
  }
  return Pose::from_isometry(f.isometry() * pose.isometry());
}

Pose in_bin(const std::string& type, const Pose& pose) {
  // The part's footprint radius, capped at 0.1 m: 2019's grids put pulleys (0.1125) 0.1 m from
  // the wall and run as they are; 2017/2018's bins had other sizes and some grids start at 0,
  // which put parts inside our bin walls (MuJoCo went unstable within seconds).
  double r = 0.1;
  if (type == "gear_part") r = layout::kGearRadius;
  else if (type == "piston_rod_part") r = layout::kPistonRodX / 2;
  else if (type == "gasket_part") r = layout::kGasketY / 2;
  else if (type == "disk_part") r = layout::kDiskRadius;
  Pose out = pose;
  for (int i = 0; i < 2; ++i) out.xyz[i] = std::clamp(out.xyz[i], r, layout::kBinSize - r);
  return out;
}

std::vector<PartSpec> parts_from_instances(const std::vector<orders::PartInstance>& instances) {
  std::vector<PartSpec> out;
  out.reserve(instances.size());
  for (const auto& in : instances) {
    PartSpec p;
    p.name = in.name;
    p.type = in.type;
    p.colour = in.colour;
    p.faulty = in.faulty;
    p.spawn_time = in.spawn_time;
    switch (in.source) {
      case orders::PartInstance::Source::Bin: {
        Pose f;
        f.xyz = layout::bin_corner(in.bin);
        p.pose = Pose::from_isometry(f.isometry() * in_bin(in.type, in.pose).isometry());
        break;
      }
      case orders::PartInstance::Source::Belt:
        p.pose = frame_to_world("belt", in.pose);
        p.from_belt = true;
        break;
      case orders::PartInstance::Source::Spawn:
        p.pose = frame_to_world(in.frame.empty() ? "world" : in.frame, in.pose);
        break;
    }
    out.push_back(std::move(p));
  }
  return out;
}

Pose park_pose(int index) {
  Pose p;
  p.xyz = {layout::kStagingX - layout::kStagingSpacing * (index % layout::kStagingColumns),
           layout::kStagingY + layout::kStagingSpacing * (index / layout::kStagingColumns), 0.0};
  return p;
}

std::string part_body_xml(const std::string& name, const std::string& type, const Pose& pose,
                          const std::string& colour) {
  return fmt::format(
      "    <body name=\"{}\" pos=\"{:.9g} {:.9g} {:.9g}\" quat=\"{}\">\n"
      "      <freejoint name=\"{}_joint\"/>\n{}    </body>\n",
      name, pose.xyz.x(), pose.xyz.y(), pose.xyz.z(), quat_text(pose), name,
      part_geoms(name, type, colour));
}

Scene build_scene(const std::vector<PartSpec>& parts, const SceneOptions& options) {
  options.validate();
  const SceneOptions opts = options.auto_sizes(parts.size());
  Scene scene;
  std::string xml = read_text(opts.scene_dir + "/cell.xml");
  const std::string arm_t = read_text(opts.scene_dir + "/arm.xml.in");
  const std::string act_t = read_text(opts.scene_dir + "/arm_actuators.xml.in");

  std::string arms, acts;
  for (int i = 0; i < layout::kNumArms; ++i) {
    std::string a = arm_t, c = act_t;
    replace_all(a, "@A@", layout::arm_name(i));
    replace_all(a, "@Y@", fmt::format("{:g}", layout::kArmBaseY[i]));
    replace_all(c, "@A@", layout::arm_name(i));
    arms += a + "\n";
    acts += c + "\n";
  }

  std::set<std::string> names;
  std::string bodies;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const PartSpec& p = parts[i];
    if (!orders::is_part_type(p.type))
      throw std::invalid_argument(fmt::format("part '{}': unknown type '{}'", p.name, p.type));
    if (p.name.empty() || !names.insert(p.name).second)
      throw std::invalid_argument(fmt::format("part name '{}' empty or duplicate", p.name));
    PartEntry e;
    e.name = p.name;
    e.type = p.type;
    e.colour = p.colour;
    e.spawn_pose = p.pose;
    e.park_pose = park_pose(static_cast<int>(i));
    e.spawn_time = p.spawn_time;
    e.from_belt = p.from_belt;
    e.faulty = p.faulty;
    e.starts_parked = p.from_belt && p.spawn_time > 0.0;
    bodies += part_body_xml(p.name, p.type, e.starts_parked ? e.park_pose : e.spawn_pose,
                            p.colour);
    scene.parts.parts.push_back(std::move(e));
  }

  replace_once(xml, "<!-- @ARMS@ -->", arms);
  replace_once(xml, "<!-- @PARTS@ -->", bodies);
  replace_once(xml, "<!-- @ACTUATORS@ -->", acts);
  // Sizes and timestep from the options.
  const auto s0 = xml.find("<size ");
  const auto s1 = xml.find("/>", s0);
  if (s0 == std::string::npos || s1 == std::string::npos)
    throw std::runtime_error("scenes/cell.xml: <size .../> missing");
  xml.replace(s0, s1 + 2 - s0,
              fmt::format("<size nconmax=\"{}\" njmax=\"{}\" nstack=\"{}\"/>", opts.nconmax,
                          opts.njmax, opts.nstack));
  const auto t0 = xml.find("timestep=\"");
  if (t0 == std::string::npos) throw std::runtime_error("scenes/cell.xml: timestep missing");
  const auto t1 = xml.find('"', t0 + 10);
  xml.replace(t0, t1 + 1 - t0, fmt::format("timestep=\"{:g}\"", opts.timestep));
  scene.xml = std::move(xml);
  return scene;
}

Scene build_scene(const orders::Trial& trial, std::uint64_t seed, const SceneOptions& opts) {
  return build_scene(parts_from_instances(orders::plan_parts(trial, seed)), opts);
}

Cell build_cell(const std::vector<PartSpec>& parts, const SceneOptions& opts) {
  Scene s = build_scene(parts, opts);
  Cell c;
  c.model = compile_mjcf(s.xml, "cell.xml");
  c.parts = std::move(s.parts);
  c.xml = std::move(s.xml);
  return c;
}

Cell build_cell(const orders::Trial& trial, std::uint64_t seed, const SceneOptions& opts) {
  return build_cell(parts_from_instances(orders::plan_parts(trial, seed)), opts);
}

}  // namespace raekit::sim
