// ARIAC trial YAML -> Trial. yaml-cpp builds the tree; this file checks every key and value and
// reports `file:line:` with 1-based lines (yaml-cpp's Mark::line is 0-based).
#include "raekit/orders/parse.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "raekit/common/error.hpp"
#include "raekit/orders/ariac_names.hpp"
#include "raekit/orders/expr.hpp"
#include "raekit/orders/instances.hpp"

namespace raekit::orders {
namespace {

// Limits beyond which a value is certainly a mistake (an "absurd" count or size).
constexpr long kMaxShipments = 20;
constexpr long kMaxGridSide = 10;  // a 0.6 m bin holds at most a few parts per side
constexpr long kMaxBeltCycles = 100;
constexpr std::size_t kMaxProducts = 50;
constexpr std::size_t kMaxBeltArrivals = 200;
constexpr long kMaxCount = 1000;
constexpr double kMaxCoordinate = 100.0;  // metres / radians
constexpr double kMaxSeconds = 1e6;
// Bounds on what one file can make us allocate. YAML anchors let a short file name one mapping
// many times (F frames each `*models` of M models is F x M spawns), so a file-size bound alone
// does not bound the Trial: each list we build is bounded too, far above any ARIAC trial (of
// 2017-2020's the largest file is 6.8 kB; at most 3 orders and 71 parts, belt cycles included).
constexpr std::size_t kMaxFileBytes = 1u << 20;
constexpr std::size_t kMaxOrders = 50;
constexpr std::size_t kMaxSpawns = 200;
constexpr std::size_t kMaxDropRegions = 100;
constexpr std::size_t kMaxAliases = 100;
constexpr std::size_t kMaxFaulty = 1000;
constexpr std::size_t kMaxGrids = 100;     // bin grids over all bins
constexpr long kMaxParts = 2000;           // bins + spawns + belt parts over all cycles
// The bins of each year's cell (2018 and 2019: six; 2017: eight; 2020: sixteen).
int bins_of_year(int year) { return year == 2017 ? 8 : year == 2020 ? 16 : 6; }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

int line_of(const YAML::Node& n, int fallback) {
  if (!n.IsDefined()) return fallback;
  const int l = n.Mark().line;
  return l >= 0 ? l + 1 : fallback;
}

struct Entry {
  std::string key;
  int line = 0;  // of the key
  YAML::Node value;
  /// Line of the value itself (falls back to the key's line, e.g. for an empty value).
  [[nodiscard]] int vline() const { return line_of(value, line); }
};

class Ctx;

/// A YAML mapping as a list of entries in file order (duplicates rejected), with the line of
/// the key that named it (for "missing key" messages).
class Map {
 public:
  Map(const Ctx& ctx, const YAML::Node& node, int line, std::string what);
  [[nodiscard]] const Entry* find(const std::string& key) const {
    for (const auto& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }
  [[nodiscard]] const Entry& need(const std::string& key) const;
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] int line() const { return line_; }
  Entry* find_mut(const std::string& key) {
    for (auto& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }
  [[nodiscard]] const std::string& what() const { return what_; }
  /// Unknown keys are errors; keys in `unmodelled` become warnings.
  void check_keys(const std::vector<std::string>& known,
                  const std::vector<std::string>& unmodelled = {},
                  const std::vector<std::string>& ignored = {}) const;

 private:
  const Ctx& ctx_;
  std::vector<Entry> entries_;
  int line_;
  std::string what_;
};

class Ctx {
 public:
  Ctx(std::string file, Trial& t) : file_(std::move(file)), t_(t) {}
  [[noreturn]] void fail(int line, const std::string& msg) const {
    throw InputError(file_, line, msg);
  }
  void warn(int line, const std::string& msg) const {
    t_.warnings.push_back(line > 0 ? fmt::format("{}:{}: {}", file_, line, msg)
                                   : fmt::format("{}: {}", file_, msg));
  }
  [[nodiscard]] const std::string& file() const { return file_; }

  // ---- scalar values ----
  [[nodiscard]] std::string scalar(const Entry& e, const std::string& what) const {
    if (!e.value.IsScalar())
      fail(e.vline(), fmt::format("{} must be a single value, not {}", what, kind(e.value)));
    return e.value.Scalar();
  }
  [[nodiscard]] double number(const Entry& e, const std::string& what) const {
    const std::string s = scalar(e, what);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
      fail(e.vline(), fmt::format("{} must be a number, got '{}'", what, s));
    return v;
  }
  [[nodiscard]] long integer(const Entry& e, const std::string& what, long lo, long hi) const {
    const std::string s = scalar(e, what);
    long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(e.vline(), fmt::format("{} must be an integer, got '{}'", what, s));
    if (v < lo) fail(e.vline(), fmt::format("{} = {} must be >= {}", what, v, lo));
    if (v > hi) fail(e.vline(), fmt::format("{} = {} is absurd (at most {})", what, v, hi));
    return v;
  }
  [[nodiscard]] bool boolean(const Entry& e, const std::string& what) const {
    const std::string s = scalar(e, what);
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
    fail(e.vline(), fmt::format("{} must be true or false, got '{}'", what, s));
  }
  /// A pose coordinate: a number or an arithmetic expression over pi.
  [[nodiscard]] double coordinate(const YAML::Node& n, int line, const std::string& what) const {
    const int l = line_of(n, line);
    if (!n.IsScalar()) fail(l, fmt::format("{} must be a number, not {}", what, kind(n)));
    const std::string& s = n.Scalar();
    double v = 0;
    try {
      v = eval_expression(s);
    } catch (const ExpressionError& ex) {
      fail(l, fmt::format("{}: bad number or expression '{}': {} (column {})", what, s, ex.what(),
                          ex.column()));
    }
    if (std::abs(v) > kMaxCoordinate)
      fail(l, fmt::format("{} = {} is absurd (|value| at most {})", what, v, kMaxCoordinate));
    return v;
  }
  /// `yaw_may_miss`: a list of 2 is [roll, pitch] with yaw 0 and a warning. ARIAC 2018's
  /// final14 writes `rpy: [0, 0, ]`, which YAML reads as two numbers, and ran in the finals.
  [[nodiscard]] Eigen::Vector3d vec3(const Entry& e, const std::string& what,
                                     bool yaw_may_miss = false) const {
    if (!e.value.IsSequence())
      fail(e.vline(), fmt::format("{} must be a list of 3 numbers [x, y, z], not {}", what,
                                  kind(e.value)));
    const bool two = yaw_may_miss && e.value.size() == 2;
    if (e.value.size() != 3 && !two)
      fail(e.vline(), fmt::format("{} must be a list of 3 numbers, got {}", what, e.value.size()));
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    if (two) warn(e.vline(), fmt::format("{} has 2 numbers: read as [roll, pitch] with yaw 0", what));
    for (int i = 0; i < (two ? 2 : 3); ++i)
      v[i] = coordinate(e.value[static_cast<std::size_t>(i)], e.vline(),
                        fmt::format("{}[{}]", what, i));
    return v;
  }
  /// {xyz, rpy}; each defaults to zeros as in ARIAC's gear.py.
  [[nodiscard]] Pose pose(const Entry& e, const std::string& what) const {
    const Map m(*this, e.value, e.line, what);
    m.check_keys({"xyz", "rpy"});
    Pose p;
    if (auto* x = m.find("xyz")) p.xyz = vec3(*x, what + ".xyz");
    if (auto* r = m.find("rpy")) p.rpy = vec3(*r, what + ".rpy", true);
    return p;
  }
  /// A part type, resolved through options.model_type_aliases, split into type and colour.
  [[nodiscard]] PartKind part_type(const Entry& e, const std::string& what) const {
    return resolve_type(scalar(e, what), e.vline(), what);
  }
  [[nodiscard]] PartKind resolve_type(const std::string& name, int line,
                                      const std::string& what) const {
    std::string type = name;
    if (auto it = t_.aliases.find(name); it != t_.aliases.end()) type = it->second;
    const std::optional<PartKind> k = split_part_type(type);
    if (!k)
      fail(line, fmt::format("{}: unknown part type '{}' (known: {}, each also as 2020's "
                             "<type>_red, _green or _blue{})",
                             what, name, join(part_types()),
                             t_.aliases.empty() ? "" : ", or an alias"));
    if (!k->colour.empty() && colour_line_ == 0) colour_line_ = line;
    return *k;
  }
  /// The first line naming a coloured type (a 2020 file), 0 if none.
  [[nodiscard]] int colour_line() const { return colour_line_; }

  static std::string kind(const YAML::Node& n) {
    if (n.IsMap()) return "a mapping";
    if (n.IsSequence()) return "a list";
    if (n.IsNull()) return "nothing";
    return "'" + n.Scalar() + "'";
  }

 private:
  std::string file_;
  Trial& t_;
  mutable int colour_line_ = 0;
};

Map::Map(const Ctx& ctx, const YAML::Node& node, int line, std::string what)
    : ctx_(ctx), line_(line), what_(std::move(what)) {
  if (!node.IsMap())
    ctx.fail(line_of(node, line),
             fmt::format("{} must be a mapping, not {}", what_, Ctx::kind(node)));
  for (auto it = node.begin(); it != node.end(); ++it) {
    Entry e;
    e.line = line_of(it->first, line);
    if (!it->first.IsScalar()) ctx.fail(e.line, fmt::format("{}: keys must be plain names", what_));
    e.key = it->first.Scalar();
    e.value = it->second;
    if (Entry* prev = find_mut(e.key)) {
      // ARIAC reads its files with PyYAML, which keeps the last value of a repeated key at the
      // first key's place in the dict (2020's qual_a_2 repeats a belt_models type): so do we.
      ctx.warn(e.line, fmt::format("duplicate key '{}' in {} (first at line {}): the later value "
                                   "is used, as ARIAC's YAML reader does",
                                   e.key, what_, prev->line));
      prev->line = e.line;
      prev->value = e.value;
      continue;
    }
    entries_.push_back(std::move(e));
  }
}

const Entry& Map::need(const std::string& key) const {
  if (const Entry* e = find(key)) return *e;
  ctx_.fail(line_, fmt::format("{}: missing key '{}'", what_, key));
}

void Map::check_keys(const std::vector<std::string>& known,
                     const std::vector<std::string>& unmodelled,
                     const std::vector<std::string>& ignored) const {
  auto has = [](const std::vector<std::string>& v, const std::string& k) {
    return std::find(v.begin(), v.end(), k) != v.end();
  };
  for (const auto& e : entries_) {
    if (has(known, e.key) || has(ignored, e.key)) continue;
    if (has(unmodelled, e.key)) {
      ctx_.warn(e.line, fmt::format("key '{}' in {} is not modelled by raekit (2019 kitting cell); "
                                    "ignored",
                                    e.key, what_));
      continue;
    }
    ctx_.fail(e.line, fmt::format("unknown key '{}' in {} (expected one of: {})", e.key, what_,
                                  join(known)));
  }
}

// ---------------------------------------------------------------------------------------------

class TrialParser {
 public:
  TrialParser(const std::string& file, Trial& t) : c_(file, t), t_(t) {}

  void parse(const YAML::Node& root) {
    if (root.IsNull() || !root.IsDefined()) c_.fail(1, "empty order file (no orders)");
    const Map top(c_, root, 1, "the top level");
    // ARIAC numbers parts in the iteration order of these keys (orders/ariac_names.hpp).
    for (const auto& e : top.entries()) t_.top_keys.push_back(e.key);
    top.check_keys({"time_limit", "options", "orders", "models_over_bins", "belt_models",
                    "belt_parts", "faulty_products", "faulty_parts", "drops", "sensor_blackout",
                    "random_seed", "models_to_spawn", "raekit"},
                   {"shelf_layout", "aisle_layout", "models_over_shelves", "models_over_stations",
                    "models_over_briefcases", "agv_infos", "stations", "shelves", "aisles",
                    "gantry", "challenges", "kitting_trays", "robots_to_disable", "arm",
                    "sensors"});
    for (const char* k : {"shelf_layout", "aisle_layout", "models_over_shelves", "agv_infos"})
      if (auto* e = top.find(k)) mark(2020, k, e->line);
    if (auto* e = top.find("arm")) mark(2017, "arm", e->line);  // 2017 let teams pick the arm
    if (auto* e = top.find("models_over_shelves")) shelf_parts(*e);
    // Aliases first: every part type in the file is resolved through them.
    if (auto* o = top.find("options")) options(*o);
    one_of(top, "belt_models", "belt_parts");
    one_of(top, "faulty_products", "faulty_parts");
    for (const auto& e : top.entries()) {
      if (e.key == "time_limit") time_limit(e);
      else if (e.key == "orders") orders(e);
      else if (e.key == "models_over_bins") bins(e);
      else if (e.key == "belt_models" || e.key == "belt_parts") belt(e);
      else if (e.key == "faulty_products" || e.key == "faulty_parts") faulty(e);
      else if (e.key == "drops") drops(e);
      else if (e.key == "sensor_blackout") blackout(e);
      else if (e.key == "random_seed")
        t_.random_seed = c_.integer(e, "random_seed", std::numeric_limits<long>::min(),
                                    std::numeric_limits<long>::max());
      else if (e.key == "models_to_spawn") spawns(e);
      else if (e.key == "raekit") settings(e);
    }
    if (!top.find("orders")) c_.fail(1, "no 'orders' key: an order file needs at least one order");
    if (!top.find("time_limit")) t_.time_limit = kDefaultTimeLimit;  // as gear.py
    if (c_.colour_line() > 0) mark(2020, "a coloured part type", c_.colour_line());
    decide_year();
    check_bins_of_year();
    check_part_count();
    warn_missing_parts();
    if (!t_.belt.empty() && !cycles_given_) t_.belt_cycles = 1;
    if (!t_.belt.empty() && t_.belt_cycles == 0)
      c_.warn(cycles_line_, "belt_population_cycles is 0: the belt parts never arrive");
    // Resolve faulty names now so that a faulty type missing from the trial is a parse error.
    FaultyResolution fr = resolve_faulty(t_);
    t_.warnings.insert(t_.warnings.end(), fr.warnings.begin(), fr.warnings.end());
    const AriacNames an = ariac_names(t_);
    t_.warnings.insert(t_.warnings.end(), an.warnings.begin(), an.warnings.end());
  }

 private:
  /// Record that `what` (at `line`) is a key of `year`'s format; the first of each year is kept.
  void mark(int year, const std::string& what, int line) {
    auto& m = markers_[year];
    if (m.line == 0 || line < m.line) m = {what, line};
  }
  /// docs/orders.md, "Which year": 2020 before 2017 before 2018, else 2019. 2020 first because its
  /// files keep older options (test_minimal_sample_unthrottled has 2018's fill_demo_shipment);
  /// 2017 before 2018 because 2017's spellings were dropped in 2018 for good.
  void decide_year() {
    for (int y : {2020, 2017, 2018})
      if (auto it = markers_.find(y); it != markers_.end()) {
        t_.year = y;
        t_.year_reason = fmt::format("{} (line {})", it->second.what, it->second.line);
        return;
      }
    t_.year = 2019;
  }

  /// models_over_shelves (2020) is not modelled, but its parts are counted so that an order
  /// wanting parts only the shelves have says so (warn_missing_parts). Malformed entries are
  /// skipped: the key is ignored anyway.
  void shelf_parts(const Entry& e) {
    if (!e.value.IsMap()) return;
    for (auto it = e.value.begin(); it != e.value.end(); ++it) {
      const YAML::Node models = it->second.IsMap() ? it->second["models"] : YAML::Node();
      if (!models.IsMap()) continue;
      for (auto m = models.begin(); m != models.end(); ++m) {
        if (!m->first.IsScalar() || !m->second.IsMap()) continue;
        std::string type = m->first.Scalar();
        if (auto a = t_.aliases.find(type); a != t_.aliases.end()) type = a->second;
        long n = 1;
        for (const char* k : {"num_models_x", "num_models_y"}) {
          const YAML::Node v = m->second[k];
          long x = 0;
          const std::string sv = v.IsScalar() ? v.Scalar() : "";
          const auto [end, ec] = std::from_chars(sv.data(), sv.data() + sv.size(), x);
          // Clamped: only compared with what an order wants, and a huge count must not overflow.
          n *= (ec == std::errc() && end == sv.data() + sv.size() && x > 0)
                   ? std::min(x, kMaxGridSide * kMaxGridSide)
                   : 0;
        }
        shelf_count_[type] = std::min(shelf_count_[type] + n, kMaxParts);
      }
    }
  }

  /// A warning for each order wanting more parts of a type (and colour) than the cell has:
  /// ARIAC's "not enough products" trials do that on purpose, but here it also catches parts
  /// that only an unmodelled area (2020's shelves) holds, which would otherwise vanish silently.
  void warn_missing_parts() {
    std::map<std::string, long> have;  // ARIAC type ("gear_part_red") -> parts in the cell
    if (t_.insert_models_over_bins)
      for (const auto& g : t_.bins)
        have[ariac_type(g.type, g.colour)] += static_cast<long>(g.num_x) * g.num_y;
    for (const auto& s : t_.spawns) ++have[ariac_type(s.type, s.colour)];
    for (const auto& a : t_.belt) have[ariac_type(a.type, a.colour)] += t_.belt_cycles;
    for (const auto& o : t_.orders) {
      std::map<std::string, long> want;
      for (const auto& p : o.products) want[ariac_type(p.type, p.colour)] += o.shipment_count;
      for (const auto& [type, n] : want) {
        // A product without a colour takes a part of any colour of its type.
        long h = 0;
        for (const auto& [ht, hn] : have)
          if (ht == type || (split_part_type(ht) && split_part_type(ht)->type == type)) h += hn;
        if (h >= n) continue;
        const auto sh = shelf_count_.find(type);
        c_.warn(o.loc.line,
                fmt::format("orders.{} wants {} {} over its shipments but the cell has {}{}", o.id,
                            n, type, h,
                            sh != shelf_count_.end() && sh->second > 0
                                ? fmt::format(" (models_over_shelves has {} more, not modelled)",
                                              sh->second)
                                : ""));
      }
    }
  }

  void one_of(const Map& m, const char* a, const char* b) {
    if (m.find(a) && m.find(b))
      c_.fail(m.find(b)->line, fmt::format("both '{}' and '{}' given (same thing, different "
                                           "ARIAC years): keep one",
                                           a, b));
  }

  void time_limit(const Entry& e) {
    const double v = c_.number(e, "time_limit");
    if (v == -1.0) {
      t_.time_limit = -1.0;
      return;
    }
    if (v <= 0) c_.fail(e.vline(), fmt::format("time_limit = {} must be > 0 (or -1: none)", v));
    if (v > kMaxSeconds)
      c_.fail(e.vline(), fmt::format("time_limit = {} s is absurd (at most {})", v, kMaxSeconds));
    t_.time_limit = v;
  }

  void options(const Entry& e) {
    const Map m(c_, e.value, e.line, "options");
    // gear.py takes any option (it only updates a dict): an option we do not model is a warning
    // naming it, never an error. Simulator display/logging switches do not change the task and
    // pass silently.
    static const std::vector<std::string> silent = {
        "gazebo_state_logging", "visualize_sensor_views", "visualize_drop_regions",
        "disable_shadows", "unthrottled_physics_update"};
    static const std::vector<std::string> handled = {
        "insert_models_over_bins", "spawn_extra_models", "belt_population_cycles",
        "model_type_aliases"};
    for (const auto& o : m.entries()) {
      if (o.key == "fill_demo_tray") mark(2017, "options.fill_demo_tray", o.line);
      if (o.key == "fill_demo_shipment" || o.key == "insert_shipping_boxes")
        mark(2018, "options." + o.key, o.line);  // 2018's shipping boxes
      if (o.key == "insert_models_over_shelves") mark(2020, "options." + o.key, o.line);
      if (std::find(silent.begin(), silent.end(), o.key) != silent.end()) continue;
      if (std::find(handled.begin(), handled.end(), o.key) == handled.end())
        c_.warn(o.line, fmt::format("option '{}' is not modelled by raekit (2019 kitting cell); "
                                    "ignored",
                                    o.key));
    }
    for (const auto& o : m.entries()) {
      if (o.key == "insert_models_over_bins") {
        t_.insert_models_over_bins = c_.boolean(o, "options.insert_models_over_bins");
      } else if (o.key == "spawn_extra_models") {
        t_.spawn_extra_models = c_.boolean(o, "options.spawn_extra_models");
      } else if (o.key == "belt_population_cycles") {
        t_.belt_cycles = static_cast<int>(
            c_.integer(o, "options.belt_population_cycles", 0, kMaxBeltCycles));
        cycles_given_ = true;
        cycles_line_ = o.line;
      } else if (o.key == "model_type_aliases") {
        const Map a(c_, o.value, o.line, "options.model_type_aliases");
        if (a.entries().size() > kMaxAliases)
          c_.fail(a.entries()[kMaxAliases].line,
                  fmt::format("options.model_type_aliases: more than {} aliases (limit {})",
                              kMaxAliases, kMaxAliases));
        for (const auto& al : a.entries()) {
          const std::string target = c_.scalar(al, "alias " + al.key);
          if (!split_part_type(target))
            c_.fail(al.vline(), fmt::format("alias '{}' names unknown part type '{}' (known: {}, "
                                            "each also as 2020's <type>_red, _green or _blue)",
                                            al.key, target, join(part_types())));
          if (split_part_type(target)->colour.size() > 0) mark(2020, "a coloured part type",
                                                               al.vline());
          if (split_part_type(al.key) && al.key != target)
            c_.fail(al.line, fmt::format("alias '{}' would rename a real part type", al.key));
          t_.aliases[al.key] = target;
        }
      }
    }
  }

  void orders(const Entry& e) {
    const Map m(c_, e.value, e.line, "orders");
    if (m.entries().empty()) c_.fail(e.line, "orders is empty: at least one order is needed");
    static const std::regex id_re("[A-Za-z0-9_]+");
    static const std::regex update_re("(.+)_update_[0-9]+");
    std::vector<std::pair<std::size_t, int>> updates;  // order index, line
    if (m.entries().size() > kMaxOrders)
      c_.fail(m.entries()[kMaxOrders].line,
              fmt::format("orders: more than {} orders (limit {})", kMaxOrders, kMaxOrders));
    for (const auto& oe : m.entries()) {
      if (!std::regex_match(oe.key, id_re))
        c_.fail(oe.line, fmt::format("order id '{}' must be letters, digits and '_'", oe.key));
      Order o = order(oe);
      std::smatch sm;
      if (std::regex_match(oe.key, sm, update_re)) {
        o.replaces = sm[1];
        updates.emplace_back(t_.orders.size(), oe.line);
      }
      t_.orders.push_back(std::move(o));
    }
    for (const auto& [i, line] : updates)
      if (!find_order(t_, t_.orders[i].replaces))
        c_.fail(line, fmt::format("order '{}' updates order '{}', which is not in the file",
                                  t_.orders[i].id, t_.orders[i].replaces));
  }

  Order order(const Entry& oe) {
    const std::string w = "orders." + oe.key;
    const Map m(c_, oe.value, oe.line, w);
    m.check_keys({"announcement_condition", "announcement_condition_value", "shipment_count",
                  "kit_count", "destinations", "products", "parts"},
                 {"kitting_shipments", "assembly_shipments", "kitting_robot_health",
                  "assembly_robot_health", "priority"});
    one_of(m, "shipment_count", "kit_count");
    one_of(m, "products", "parts");
    for (const char* k : {"kit_count", "parts"})
      if (auto* x = m.find(k)) mark(2017, fmt::format("{}.{}", w, k), x->line);
    Order o;
    o.id = oe.key;
    o.loc.line = oe.line;
    const Entry& ce = m.need("announcement_condition");
    const std::string cond = c_.scalar(ce, w + ".announcement_condition");
    if (cond == "time") o.condition = AnnouncementCondition::Time;
    else if (cond == "wanted_products" || cond == "wanted_parts")
      o.condition = AnnouncementCondition::WantedProducts;
    else if (cond == "unwanted_products" || cond == "unwanted_parts")
      o.condition = AnnouncementCondition::UnwantedProducts;
    else
      c_.fail(ce.vline(), fmt::format("{}.announcement_condition: unknown condition '{}' (expected "
                                      "time, wanted_products or unwanted_products)",
                                      w, cond));
    if (cond == "wanted_parts" || cond == "unwanted_parts")
      mark(2017, fmt::format("announcement_condition {}", cond), ce.vline());
    const Entry& ve = m.need("announcement_condition_value");
    if (o.condition == AnnouncementCondition::Time) {
      o.condition_value = c_.number(ve, w + ".announcement_condition_value");
      if (o.condition_value < 0 || o.condition_value > kMaxSeconds)
        c_.fail(ve.vline(), fmt::format("{}.announcement_condition_value = {} s must be in [0, {}]",
                                        w, o.condition_value, kMaxSeconds));
    } else {
      o.condition_value = static_cast<double>(
          c_.integer(ve, w + ".announcement_condition_value", 0, kMaxCount));
    }
    const Entry* se = m.find("shipment_count");
    if (!se) se = m.find("kit_count");
    if (se)
      o.shipment_count = static_cast<int>(c_.integer(*se, w + "." + se->key, 1, kMaxShipments));
    if (const Entry* de = m.find("destinations")) {
      if (!de->value.IsSequence())
        c_.fail(de->vline(), fmt::format("{}.destinations must be a list like [agv1, any]", w));
      if (de->value.size() > static_cast<std::size_t>(kMaxShipments))
        c_.fail(de->vline(), fmt::format("{}.destinations has {} entries: too many (limit {})", w,
                                         de->value.size(), kMaxShipments));
      for (std::size_t i = 0; i < de->value.size(); ++i) {
        const YAML::Node d = de->value[i];
        const int l = line_of(d, de->line);
        const std::string s = d.IsScalar() ? d.Scalar() : "";
        if (s != "agv1" && s != "agv2" && s != "any")
          c_.fail(l, fmt::format("{}.destinations[{}]: unknown destination {} (expected agv1, "
                                 "agv2 or any)",
                                 w, i, Ctx::kind(d)));
        o.destinations.push_back(s);
      }
      const std::size_t nd = o.destinations.size();
      if (static_cast<int>(nd) != o.shipment_count)
        c_.fail(de->line, fmt::format("{}.destinations has {} entr{} but shipment_count is {}", w,
                                      nd, nd == 1 ? "y" : "ies", o.shipment_count));
    } else {
      o.destinations.assign(static_cast<std::size_t>(o.shipment_count), "any");
    }
    const Entry* pe = m.find("products");
    if (!pe) pe = m.find("parts");
    if (!pe) c_.fail(oe.line, fmt::format("{}: missing key 'products'", w));
    const Map pm(c_, pe->value, pe->line, w + "." + pe->key);
    if (pm.entries().empty()) c_.fail(pe->line, fmt::format("{}.{} is empty", w, pe->key));
    if (pm.entries().size() > kMaxProducts)
      c_.fail(pe->line, fmt::format("{}.{}: {} products is absurd (at most {})", w, pe->key,
                                    pm.entries().size(), kMaxProducts));
    for (const auto& p : pm.entries()) {
      const std::string pw = w + "." + pe->key + "." + p.key;
      const Map pmap(c_, p.value, p.line, pw);
      pmap.check_keys({"type", "pose"});
      Product prod;
      prod.name = p.key;
      prod.loc.line = p.line;
      const PartKind k = c_.part_type(pmap.need("type"), pw + ".type");
      prod.type = k.type;
      prod.colour = k.colour;
      prod.pose = c_.pose(pmap.need("pose"), pw + ".pose");
      o.products.push_back(std::move(prod));
    }
    return o;
  }

  void bins(const Entry& e) {
    const Map m(c_, e.value, e.line, "models_over_bins");
    // No leading zero and at most two digits: the names ARIAC's years used (bin1..bin16).
    static const std::regex bin_re("bin([1-9][0-9]?)");
    // ARIAC 2017 had 8 bins and 2020 16; the cell has 6. A bin above 6 takes the lowest bin the
    // file leaves empty, the bins above 6 in number order, so that its parts stay in the cell
    // (2017's files fill mostly bins 5 to 8). The grid's own offsets are kept: all bins are
    // 0.6 m square. More bins than the cell's six cannot be placed: an error. Whether the file's
    // year had the bin at all is checked once the year is known (check_bins_of_year).
    std::set<int> used;
    std::vector<int> high;
    for (const auto& be : m.entries()) {
      std::smatch sm;
      if (!std::regex_match(be.key, sm, bin_re)) continue;  // reported below
      const int n = std::stoi(sm[1].str());
      if (n >= 1 && n <= 6) used.insert(n);
      else if (n > 6 && n <= 16) high.push_back(n);
    }
    std::sort(high.begin(), high.end());
    std::map<int, int> moved;  // ARIAC bin -> cell bin
    for (int n : high) {
      int free_bin = 0;
      for (int b = 1; b <= 6 && free_bin == 0; ++b)
        if (!used.count(b)) free_bin = b;
      if (free_bin == 0)
        c_.fail(m.find(fmt::format("bin{}", n))->line,
                fmt::format("models_over_bins.bin{}: the cell has six bins and the file already "
                            "fills all six; no bin is left for it",
                            n));
      used.insert(free_bin);
      moved[n] = free_bin;
    }
    for (const auto& be : m.entries()) {
      std::smatch sm;
      if (!std::regex_match(be.key, sm, bin_re))
        c_.fail(be.line, fmt::format("models_over_bins: '{}' is not a bin name (bin1..bin6; "
                                     "2017's cell also had bin7, bin8, 2020's up to bin16)",
                                     be.key));
      const int n = std::stoi(sm[1].str());
      if (n > 16)
        c_.fail(be.line, fmt::format("models_over_bins: no ARIAC year had '{}' (2017: bin1..bin8, "
                                     "2018 and 2019: bin1..bin6, 2020: bin1..bin16)",
                                     be.key));
      t_.bin_keys.push_back(be.key);
      const int cell_bin = n <= 6 ? n : moved.at(n);
      if (n > 6) {
        high_bins_.emplace_back(n, be.line);
        c_.warn(be.line, fmt::format("models_over_bins.{}: the cell has bin1..bin6 (ARIAC 2017 had "
                                     "8, 2020 16); its parts are put in bin{}, which the file "
                                     "leaves empty",
                                     be.key, cell_bin));
      }
      const std::string bw = "models_over_bins." + be.key;
      const Map bm(c_, be.value, be.line, bw);
      bm.check_keys({"models"});
      const Entry& me = bm.need("models");
      const Map mm(c_, me.value, me.line, bw + ".models");
      for (const auto& ge : mm.entries()) {
        const std::string gw = bw + ".models." + ge.key;
        if (t_.bins.size() >= kMaxGrids)
          c_.fail(ge.line, fmt::format("{}: more than {} bin grids in the file (limit {})", gw,
                                       kMaxGrids, kMaxGrids));
        BinGrid g;
        g.bin = cell_bin;
        g.key = be.key;
        g.loc.line = ge.line;
        const PartKind k = c_.resolve_type(ge.key, ge.line, gw);
        g.type = k.type;
        g.colour = k.colour;
        const Map gm(c_, ge.value, ge.line, gw);
        gm.check_keys({"xyz_start", "xyz_end", "rpy", "num_models_x", "num_models_y"});
        g.xyz_start = c_.vec3(gm.need("xyz_start"), gw + ".xyz_start");
        g.xyz_end = c_.vec3(gm.need("xyz_end"), gw + ".xyz_end");
        if (auto* r = gm.find("rpy")) g.rpy = c_.vec3(*r, gw + ".rpy");
        g.num_x = static_cast<int>(c_.integer(gm.need("num_models_x"), gw + ".num_models_x", 0,
                                              kMaxGridSide));
        g.num_y = static_cast<int>(c_.integer(gm.need("num_models_y"), gw + ".num_models_y", 0,
                                              kMaxGridSide));
        t_.bins.push_back(std::move(g));
      }
    }
  }

  /// A bin above 6 is read into a free bin of the cell only if the file's year had it: 2017's
  /// bin7 and bin8, 2020's bin7..bin16. A 2019 file naming bin9 names a bin no cell of its year
  /// had (its parts would be put somewhere no ARIAC run put them): an error at its line.
  void check_bins_of_year() const {
    const int have = bins_of_year(t_.year);
    for (const auto& [n, line] : high_bins_)
      if (n > have)
        c_.fail(line, fmt::format("models_over_bins: bin{} is not a bin of ARIAC {}'s cell "
                                  "(bin1..bin{}; the year is read from the file's keys{}, "
                                  "docs/orders.md \"Which year\"): no bin to put its parts in",
                                  n, t_.year, have,
                                  t_.year_reason.empty() ? "" : ": " + t_.year_reason));
  }

  /// Every part the trial makes (bins, spawns, belt parts over all cycles) within kMaxParts,
  /// before plan_parts allocates them: 100 cycles of 200 belt parts would be 20000 bodies.
  void check_part_count() const {
    long bins = 0;
    int line = 1;
    for (const auto& g : t_.bins) {
      bins += static_cast<long>(g.num_x) * g.num_y;
      if (bins > kMaxParts) {
        line = g.loc.line;
        break;
      }
    }
    const long belt = static_cast<long>(t_.belt.size()) * t_.belt_cycles;
    const long total = bins + static_cast<long>(t_.spawns.size()) + belt;
    if (total <= kMaxParts) return;
    if (bins <= kMaxParts) line = belt > 0 && cycles_line_ > 0 ? cycles_line_ : t_.belt_loc.line;
    c_.fail(line, fmt::format("the file makes {} parts ({} in bins, {} spawned, {} belt parts x {} "
                              "cycles): too many (limit {})",
                              total, bins, t_.spawns.size(), t_.belt.size(), t_.belt_cycles,
                              kMaxParts));
  }

  void belt(const Entry& e) {
    const Map m(c_, e.value, e.line, e.key);
    t_.belt_loc.line = e.line;
    if (e.key == "belt_parts") mark(2017, "belt_parts", e.line);
    for (const auto& te : m.entries()) {
      const PartKind kind = c_.resolve_type(te.key, te.line, e.key + "." + te.key);
      const Map times(c_, te.value, te.line, e.key + "." + te.key);
      for (const auto& at : times.entries()) {
        const std::string aw = fmt::format("{}.{}.{}", e.key, te.key, at.key);
        double time = 0;
        const auto [end, ec] = std::from_chars(at.key.data(), at.key.data() + at.key.size(), time);
        if (at.key.empty() || ec != std::errc() || end != at.key.data() + at.key.size() ||
            !std::isfinite(time))
          c_.fail(at.line, fmt::format("{}.{}: '{}' is not a spawn time in seconds", e.key,
                                       te.key, at.key));
        if (time < 0 || time > kMaxSeconds)
          c_.fail(at.line, fmt::format("{}: spawn time must be in [0, {}]", aw, kMaxSeconds));
        const Map am(c_, at.value, at.line, aw);
        am.check_keys({"pose"});
        BeltArrival a;
        a.time = time;
        a.type = kind.type;
        a.colour = kind.colour;
        a.loc.line = at.line;
        a.pose = c_.pose(am.need("pose"), aw + ".pose");
        t_.belt.push_back(std::move(a));
        if (t_.belt.size() > kMaxBeltArrivals)
          c_.fail(at.line, fmt::format("{}: more than {} belt parts per cycle is absurd", e.key,
                                       kMaxBeltArrivals));
      }
    }
    std::stable_sort(t_.belt.begin(), t_.belt.end(),
                     [](const BeltArrival& a, const BeltArrival& b) { return a.time < b.time; });
  }

  void faulty(const Entry& e) {
    if (!e.value.IsSequence())
      c_.fail(e.vline(), fmt::format("{} must be a list of part names like gear_part_3", e.key));
    if (e.key == "faulty_parts") mark(2017, "faulty_parts", e.line);
    static const std::regex name_re("(.+)_([0-9]{1,9})");
    if (e.value.size() > kMaxFaulty)
      c_.fail(e.vline(), fmt::format("{} lists {} names: too many (limit {})", e.key,
                                     e.value.size(), kMaxFaulty));
    for (std::size_t i = 0; i < e.value.size(); ++i) {
      const YAML::Node n = e.value[i];
      const int l = line_of(n, e.line);
      std::smatch sm;
      const std::string s = n.IsScalar() ? n.Scalar() : "";
      if (!std::regex_match(s, sm, name_re))
        c_.fail(l, fmt::format("{}[{}]: {} is not a part name like gear_part_3", e.key, i,
                               Ctx::kind(n)));
      // 2017 named belt parts `<type>_clone_<n>`.
      std::string type = sm[1];
      if (type.size() > 6 && type.ends_with("_clone")) type.resize(type.size() - 6);
      (void)c_.resolve_type(type, l, fmt::format("{}[{}]", e.key, i));
      t_.faulty.push_back(s);
      t_.faulty_locs.push_back(SourceLoc{l});
    }
  }

  void drops(const Entry& e) {
    const Map m(c_, e.value, e.line, "drops");
    // 2020's qual_a_2 nests its sensor_blackout here by mistake; gear.py reads only
    // drops.drop_regions, so in ARIAC that trial has no blackout. Same here, with a warning.
    if (auto* sb = m.find("sensor_blackout"))
      c_.warn(sb->line, "drops.sensor_blackout is ignored, as ARIAC's gear.py ignores it (it reads "
                        "only drops.drop_regions; a blackout belongs at the top level)");
    m.check_keys({"drop_regions"}, {}, {"sensor_blackout"});
    const Entry& re = m.need("drop_regions");
    const Map rm(c_, re.value, re.line, "drops.drop_regions");
    for (const auto& de : rm.entries()) {
      const std::string w = "drops.drop_regions." + de.key;
      if (t_.drops.size() >= kMaxDropRegions)
        c_.fail(de.line, fmt::format("{}: more than {} drop regions (limit {})", w,
                                     kMaxDropRegions, kMaxDropRegions));
      const Map dm(c_, de.value, de.line, w);
      // 2017 wrote part_type_to_drop.
      dm.check_keys({"frame", "min", "max", "destination", "product_type_to_drop",
                     "part_type_to_drop"});
      one_of(dm, "product_type_to_drop", "part_type_to_drop");
      if (auto* pt = dm.find("part_type_to_drop")) mark(2017, w + ".part_type_to_drop", pt->line);
      DropRegion d;
      d.name = de.key;
      d.loc.line = de.line;
      d.frame = "world";
      if (auto* f = dm.find("frame")) {
        d.frame = c_.scalar(*f, w + ".frame");
        if (d.frame.empty()) c_.fail(f->vline(), w + ".frame is empty");
        // ARIAC 2018 filled shipments in shipping boxes 0, 1, ... passing on its belt; the cell
        // fills them on two trays, so box N is read as the tray of AGV N mod 2 + 1.
        static const std::regex box_re("shipping_box_([0-9]{1,3})::box_base");
        std::smatch bm;
        if (std::regex_match(d.frame, bm, box_re)) {
          const int agv = std::stoi(bm[1].str()) % 2 + 1;
          const std::string tray = fmt::format("agv{}::kit_tray_{}", agv, agv);
          if (warned_frames_.insert(d.frame).second)  // once per box, not per region
            c_.warn(f->vline(), fmt::format("{}.frame {} (ARIAC 2018's shipping box) is read as "
                                            "{}, the cell's trays taking the boxes in turn",
                                            w, d.frame, tray));
          d.frame = tray;
        }
      }
      auto box = [&](const char* key) {
        const Entry& be = dm.need(key);
        const Map bm(c_, be.value, be.line, w + "." + key);
        bm.check_keys({"xyz"});
        return c_.vec3(bm.need("xyz"), w + "." + key + ".xyz");
      };
      const Eigen::Vector3d a = box("min"), b = box("max");
      // Gazebo's box takes its corners in either order (ignition Box sorts them): so do we.
      d.min = a.cwiseMin(b);
      d.max = a.cwiseMax(b);
      for (int i = 0; i < 3; ++i)
        if (d.min[i] == d.max[i])
          c_.warn(dm.need("max").line, fmt::format("{}: min.xyz[{}] = max.xyz[{}] = {}: the region "
                                                   "has no volume and never drops a part",
                                                   w, i, i, d.min[i]));
      d.destination = c_.pose(dm.need("destination"), w + ".destination");
      const Entry* te = dm.find("product_type_to_drop");
      if (!te) te = dm.find("part_type_to_drop");
      if (!te) c_.fail(de.line, fmt::format("{}: missing key 'product_type_to_drop'", w));
      const PartKind k = c_.part_type(*te, w + "." + te->key);
      d.type = k.type;
      d.colour = k.colour;
      t_.drops.push_back(std::move(d));
    }
  }

  void blackout(const Entry& e) {
    const Map m(c_, e.value, e.line, "sensor_blackout");
    m.check_keys({"product_count", "duration"});
    SensorBlackout b;
    b.loc.line = e.line;
    b.product_count = static_cast<int>(
        c_.integer(m.need("product_count"), "sensor_blackout.product_count", 0, kMaxCount));
    const Entry& de = m.need("duration");
    b.duration = c_.number(de, "sensor_blackout.duration");
    if (b.duration <= 0 || b.duration > kMaxSeconds)
      c_.fail(de.vline(), fmt::format("sensor_blackout.duration = {} s must be in (0, {}]",
                                      b.duration, kMaxSeconds));
    t_.blackout = b;
  }

  void spawns(const Entry& e) {
    const Map m(c_, e.value, e.line, "models_to_spawn");
    for (const auto& fe : m.entries()) {
      const std::string fw = "models_to_spawn." + fe.key;
      const Map fm(c_, fe.value, fe.line, fw);
      fm.check_keys({"models"});
      const Entry& me = fm.need("models");
      const Map mm(c_, me.value, me.line, fw + ".models");
      for (const auto& se : mm.entries()) {
        const std::string sw = fw + ".models." + se.key;
        // At the frame's line: with an anchor (`models: *m`) the model's own line is the
        // anchor's, and it is the frame that adds them once more.
        if (t_.spawns.size() >= kMaxSpawns)
          c_.fail(fe.line, fmt::format("{}: more than {} models to spawn in the file (limit {})",
                                       fw, kMaxSpawns, kMaxSpawns));
        const Map sm(c_, se.value, se.line, sw);
        sm.check_keys({"type", "pose"});
        SpawnModel s;
        s.frame = fe.key;
        s.name = se.key;
        s.loc.line = se.line;
        const PartKind k = c_.part_type(sm.need("type"), sw + ".type");
        s.type = k.type;
        s.colour = k.colour;
        s.pose = c_.pose(sm.need("pose"), sw + ".pose");
        spawn_frame(s, fe);
        t_.spawns.push_back(std::move(s));
      }
    }
  }

  /// models_to_spawn frames of ARIAC's own models, read as the cell's frames (with a warning):
  /// `agvN::kit_tray::tray` (2017) is the tray, `binN::link` (the bin model, origin at the
  /// centre of its base; its floor is layout's bin floor height above) the bin, so the pose
  /// moves by half a bin in x and y and down by the floor height, kept on the floor.
  void spawn_frame(SpawnModel& s, const Entry& fe) {
    s.cell_frame = s.frame;
    s.cell_pose = s.pose;
    static const std::regex tray_re("agv([12])::kit_tray::tray");
    static const std::regex bin_re("bin([1-6])::link");
    constexpr double kHalfBin = 0.3, kBinFloor = 0.72;  // sim/layout.hpp's kBinSize / 2, kBinFloorZ
    std::smatch m;
    std::string to;
    if (std::regex_match(s.frame, m, tray_re)) {
      to = fmt::format("agv{}::kit_tray_{}", m[1].str(), m[1].str());
    } else if (std::regex_match(s.frame, m, bin_re)) {
      to = "bin" + m[1].str();
      s.cell_pose.xyz += Eigen::Vector3d(kHalfBin, kHalfBin, -kBinFloor);
      s.cell_pose.xyz.z() = std::max(0.0, s.cell_pose.xyz.z());
    } else {
      return;
    }
    if (warned_frames_.insert(s.frame).second)
      c_.warn(fe.line,
              fmt::format("models_to_spawn.{} (an ARIAC model's frame) is read as {}", s.frame, to));
    s.cell_frame = to;
  }

  void settings(const Entry& e) {
    const Map m(c_, e.value, e.line, "raekit");
    m.check_keys({"faulty_fraction", "grip_slip_prob", "sensor_pos_noise", "sensor_rot_noise",
                  "belt_speed", "belt_jitter", "default_engine"});
    ExperimentSettings& s = t_.raekit;
    for (const auto& se : m.entries()) {
      if (se.key == "default_engine") {
        s.default_engine = c_.scalar(se, "raekit.default_engine");
        ExperimentSettings probe;
        probe.default_engine = s.default_engine;
        probe.validate(c_.file(), se.vline());
        continue;
      }
      const double v = c_.number(se, "raekit." + se.key);
      if (auto msg = check_setting(se.key, v); !msg.empty()) c_.fail(se.vline(), msg);
      if (se.key == "faulty_fraction") s.faulty_fraction = v;
      else if (se.key == "grip_slip_prob") s.grip_slip_prob = v;
      else if (se.key == "sensor_pos_noise") s.sensor_pos_noise = v;
      else if (se.key == "sensor_rot_noise") s.sensor_rot_noise = v;
      else if (se.key == "belt_speed") s.belt_speed = v;
      else if (se.key == "belt_jitter") s.belt_jitter = v;
    }
    s.validate(c_.file(), e.line);
  }

  struct Marker {
    std::string what;
    int line = 0;
  };
  Ctx c_;
  Trial& t_;
  std::map<int, Marker> markers_;             // year -> its first key in the file
  std::set<std::string> warned_frames_;        // models_to_spawn frames already warned about
  std::map<std::string, long> shelf_count_;   // ARIAC type -> parts on 2020's shelves
  bool cycles_given_ = false;
  int cycles_line_ = 0;
  std::vector<std::pair<int, int>> high_bins_;  // bins above 6: ARIAC number, line
};

}  // namespace

Trial parse_trial(const std::string& yaml_text, const std::string& file_name) {
  if (yaml_text.size() > kMaxFileBytes)
    throw InputError(file_name, 0, fmt::format("file of {} bytes: too large for an order file "
                                               "(limit {})",
                                               yaml_text.size(), kMaxFileBytes));
  Trial t;
  t.file = file_name;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {  // ParserException and friends carry the mark
    throw InputError(file_name, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                     "YAML syntax error: " + e.msg);
  }
  try {
    TrialParser(file_name, t).parse(root);
  } catch (const YAML::Exception& e) {  // should not happen: every access is checked first
    throw InputError(file_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  return t;
}

Trial load_trial(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "cannot open: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, fmt::format("cannot open: {}", std::strerror(errno)));
  // Read at most one byte more than the limit, so that a huge file (or a FIFO, /dev/zero) is
  // rejected by parse_trial's size check without being read whole.
  std::string text(kMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError(path, 0, "cannot read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parse_trial(text, path);
}

}  // namespace raekit::orders
