// Draft -> ARIAC 2019 trial YAML, laid out as ARIAC's own files are (two-space indents, flow
// lists for vectors, pi expressions quoted).
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <numbers>
#include <numeric>

#include "raekit/gen/draft.hpp"
#include "raekit/sim/layout.hpp"

namespace raekit::gen {

namespace L = sim::layout;

Angle Angle::pi_fraction(int num, int den) {
  const int g = std::gcd(num, den);
  if (g > 1) num /= g, den /= g;
  Angle a;
  a.value = num * std::numbers::pi / den;  // as the parser evaluates 'num*pi/den'
  if (num == 0) return a;
  std::string t = num == 1 ? "pi" : num == -1 ? "-pi" : fmt::format("{}*pi", num);
  if (den != 1) t += fmt::format("/{}", den);
  a.text = "'" + t + "'";
  return a;
}

Angle Angle::decimal(double value) {
  Angle a;
  const double r = std::round(value * 1e4) / 1e4;
  a.text = fmt::format("{:.4f}", r == 0.0 ? 0.0 : r);
  a.value = std::strtod(a.text.c_str(), nullptr);  // what the parser will read back
  return a;
}

std::vector<Eigen::Vector2d> DraftGrid::positions() const {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d d = end - start;
  const double sx = d.x() / std::max(1, nx - 1), sy = d.y() / std::max(1, ny - 1);
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) out.emplace_back(start.x() + ix * sx, start.y() + iy * sy);
  return out;
}

namespace {

/// Shortest text that reads back as `v` ("0.1", "-0.25", "0").
std::string num(double v) { return fmt::format("{}", v == 0.0 ? 0.0 : v); }
/// With at least one decimal, as ARIAC writes seconds ("0.0", "28.0").
std::string seconds(double v) { return std::floor(v) == v ? fmt::format("{:.1f}", v) : num(v); }
std::string vec3(double x, double y, double z) {
  return fmt::format("[{}, {}, {}]", num(x), num(y), num(z));
}

class Writer {
 public:
  explicit Writer(const Draft& d) : d_(d) {}

  std::string text() {
    for (const auto& h : d_.header) line(0, h.empty() ? "#" : "# " + h);
    blank();
    line(0, "time_limit: " + num(d_.time_limit));
    blank();
    options();
    orders();
    bins();
    spawns();
    belt();
    drops();
    blackout();
    faulty();
    if (d_.random_seed) line(0, fmt::format("random_seed: {}", *d_.random_seed));
    return out_;
  }

 private:
  void line(int indent, const std::string& s) {
    out_.append(static_cast<std::size_t>(indent) * 2, ' ');
    out_ += s;
    out_ += '\n';
  }
  void blank() { out_ += '\n'; }
  std::string type_text(const std::string& type) const {
    const auto it = d_.alias_of.find(type);
    return it == d_.alias_of.end() ? type : it->second;
  }
  void pose(int indent, const std::string& xyz, const std::string& rpy) {
    line(indent, "pose:");
    line(indent + 1, "xyz: " + xyz);
    line(indent + 1, "rpy: " + rpy);
  }

  void options() {
    line(0, "options:");
    line(1, "insert_models_over_bins: true");
    line(1, fmt::format("spawn_extra_models: {}", d_.spawn_extra_models ? "true" : "false"));
    if (!d_.belt.empty()) line(1, fmt::format("belt_population_cycles: {}", d_.belt_cycles));
    if (!d_.alias_of.empty()) {
      line(1, "model_type_aliases:");
      std::map<std::string, std::string> by_alias;  // written in alias order, as ARIAC does
      for (const auto& [type, alias] : d_.alias_of) by_alias[alias] = type;
      for (const auto& [alias, type] : by_alias) line(2, alias + ": " + type);
    }
    line(1, "gazebo_state_logging: true");
    blank();
  }

  void orders() {
    line(0, "orders:");
    for (const auto& o : d_.orders) {
      line(1, o.id + ":");
      line(2, "announcement_condition: " + o.condition);
      line(2, "announcement_condition_value: " + (o.condition == "time"
                                                      ? seconds(o.value)
                                                      : fmt::format("{}", std::lround(o.value))));
      line(2, fmt::format("shipment_count: {}", o.shipments));
      if (o.write_destinations)
        line(2, fmt::format("destinations: [{}]", fmt::join(o.destinations, ", ")));
      line(2, "products:");
      for (const auto& p : o.products) {
        line(3, p.name + ":");
        line(4, "type: " + type_text(p.type));
        pose(4, vec3(p.x, p.y, 0),
             fmt::format("[{}, 0, {}]", p.flipped ? "'pi'" : "0", p.yaw.text));
      }
    }
    blank();
  }

  void bins() {
    if (d_.grids.empty()) return;
    line(0, "models_over_bins:");
    for (int bin : d_.bin_order) {
      line(1, fmt::format("bin{}:", bin));
      line(2, "models:");
      for (const auto& g : d_.grids) {
        if (g.bin != bin) continue;
        line(3, g.type + ":");
        line(4, "xyz_start: " + vec3(g.start.x(), g.start.y(), 0.0));
        line(4, "xyz_end: " + vec3(g.end.x(), g.end.y(), 0.0));
        line(4, fmt::format("rpy: [0, 0, {}]", g.yaw.text));
        line(4, fmt::format("num_models_x: {}", g.nx));
        line(4, fmt::format("num_models_y: {}", g.ny));
      }
    }
    blank();
  }

  /// Loose parts in the world frame: the bin's corner plus the bin-frame offset, on the floor.
  void spawns() {
    if (d_.spawns.empty()) return;
    line(0, "models_to_spawn:");
    line(1, "world:");
    line(2, "models:");
    for (const auto& s : d_.spawns) {
      const Eigen::Vector3d c = L::bin_corner(s.bin);
      line(3, s.name + ":");
      line(4, "type: " + s.type);
      pose(4, vec3(round_mm(c.x() + s.x), round_mm(c.y() + s.y), L::kBinFloorZ),
           fmt::format("[0, 0, {}]", s.yaw.text));
    }
    blank();
  }
  static double round_mm(double v) { return std::round(v * 1000.0) / 1000.0; }

  void belt() {
    if (d_.belt.empty()) return;
    line(0, "belt_models:");
    std::vector<std::string> types;  // first appearance order
    for (const auto& a : d_.belt)
      if (std::find(types.begin(), types.end(), a.type) == types.end()) types.push_back(a.type);
    for (const auto& type : types) {
      line(1, type + ":");
      for (const auto& a : d_.belt) {
        if (a.type != type) continue;
        line(2, seconds(a.time) + ":");
        pose(3, "[0.0, 0.0, 0.1]", fmt::format("[0, 0, {}]", a.yaw.text));
      }
    }
    blank();
  }

  void drops() {
    if (d_.drops.empty()) return;
    line(0, "drops:");
    line(1, "drop_regions:");
    for (const auto& r : d_.drops) {
      line(2, r.name + ":");
      if (r.frame != "world") line(3, "frame: " + r.frame);
      line(3, "min:");
      line(4, "xyz: " + vec3(r.min.x(), r.min.y(), r.min.z()));
      line(3, "max:");
      line(4, "xyz: " + vec3(r.max.x(), r.max.y(), r.max.z()));
      line(3, "destination:");
      line(4, "xyz: " + vec3(r.destination.x(), r.destination.y(), r.destination.z()));
      line(4, fmt::format("rpy: [0, 0, {}]", r.destination_yaw.text));
      line(3, "product_type_to_drop: " + type_text(r.type));
    }
    blank();
  }

  void blackout() {
    if (!d_.blackout) return;
    line(0, "sensor_blackout:");
    line(1, fmt::format("product_count: {}", d_.blackout->first));
    line(1, "duration: " + num(d_.blackout->second));
    blank();
  }

  void faulty() {
    if (d_.faulty.empty()) return;
    line(0, "faulty_products:");
    for (const auto& f : d_.faulty) line(1, "- " + f);
    blank();
  }

  const Draft& d_;
  std::string out_;
};

}  // namespace

std::string emit_yaml(const Draft& d) { return Writer(d).text(); }

}  // namespace raekit::gen
