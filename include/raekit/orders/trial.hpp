#pragma once
/// The data of one trial (an ARIAC trial YAML file, 2017-2020 kitting years, plus our `raekit:` key).
/// Plain structs: the parser (orders/parse.hpp) fills them, everything else reads them.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "raekit/common/pose.hpp"

namespace raekit::orders {

/// The five ARIAC 2019 part types we model.
inline const std::vector<std::string>& part_types() {
  static const std::vector<std::string> t = {"gear_part", "piston_rod_part", "gasket_part",
                                             "pulley_part", "disk_part"};
  return t;
}
[[nodiscard]] bool is_part_type(const std::string& type);

/// ARIAC 2020's part colours: its types are `<type>_<colour>` ("pulley_part_red").
inline const std::vector<std::string>& part_colours() {
  static const std::vector<std::string> c = {"red", "green", "blue"};
  return c;
}
/// A part type as a file names it, split into our base type and its colour.
struct PartKind {
  std::string type;    ///< one of part_types()
  std::string colour;  ///< one of part_colours(), or "" (2017-2019 types have none)
};
/// "gear_part" -> {gear_part, ""}, "gear_part_red" -> {gear_part, red}; nullopt for anything else.
[[nodiscard]] std::optional<PartKind> split_part_type(const std::string& name);
/// The inverse: ARIAC's type name ("gear_part_red", or "gear_part" without a colour).
[[nodiscard]] std::string ariac_type(const std::string& type, const std::string& colour);

/// Where a value came from in the YAML (for `file:line:` messages later, e.g. in the scorer).
struct SourceLoc {
  int line = 0;  ///< 1-based; 0 unknown
};

/// One product wanted in a shipment, pose in the tray frame.
struct Product {
  std::string name;  ///< key in the file ("part_0")
  std::string type;  ///< resolved through model_type_aliases (always one of part_types())
  std::string colour;  ///< 2020's colour ("red", ...), "" = none; a part of another colour is wrong
  Pose pose;
  SourceLoc loc;
  /// True when the target is upside down (roll or pitch ~ pi): the part must be flipped.
  [[nodiscard]] bool flipped() const;
};

enum class AnnouncementCondition { Time, WantedProducts, UnwantedProducts };

/// One order (an `orders.<id>` entry). `<id>_update_<n>` replaces order `<id>` when announced.
struct Order {
  std::string id;                    ///< "order_0", "order_0_update_0"
  std::string replaces;              ///< "" or the id this update replaces ("order_0")
  AnnouncementCondition condition = AnnouncementCondition::Time;
  double condition_value = 0.0;      ///< seconds, or a product count
  int shipment_count = 1;
  /// One per shipment: "agv1", "agv2" or "any" (missing in the file: all "any").
  std::vector<std::string> destinations;
  std::vector<Product> products;     ///< the same products for every shipment of the order
  SourceLoc loc;
};

/// One bin's grid of one part type (models_over_bins.<binN>.models.<type>).
struct BinGrid {
  int bin = 0;  ///< 1..6
  std::string key;  ///< the models_over_bins key as written ("bin3"): ARIAC's naming uses it
  std::string type;
  std::string colour;  ///< "" = none (see Product::colour)
  Eigen::Vector3d xyz_start = Eigen::Vector3d::Zero();  ///< from the bin's corner (bin frame)
  Eigen::Vector3d xyz_end = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  int num_x = 1, num_y = 1;
  SourceLoc loc;
  /// Grid poses in the bin frame: step = (end - start) / max(1, n - 1), x index outer.
  [[nodiscard]] std::vector<Pose> poses() const;
};

/// A part that appears on the belt at `time` (seconds after trial start) in the belt frame.
struct BeltArrival {
  double time = 0.0;
  std::string type;
  std::string colour;  ///< "" = none
  Pose pose;
  SourceLoc loc;
};

/// drops.drop_regions.<name>: a held part of `type` entering the box is released and put at
/// `destination` (ARIAC's faulty-gripper challenge).
struct DropRegion {
  std::string name;
  std::string frame;  ///< e.g. "agv2::kit_tray_2"; "world" when missing
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  Pose destination;   ///< in `frame`
  std::string type;   ///< product_type_to_drop, resolved through aliases
  std::string colour;  ///< "" = parts of every colour of `type` (2017-2019 have none)
  /// Not from a file: a region a rollout suspects (sim/belief_world.hpp). The part is let go where
  /// it is (it falls) instead of being put at `destination`.
  bool release_in_place = false;
  SourceLoc loc;
};

/// sensor_blackout: after `product_count` products are placed in trays, sensors stop for `duration`.
struct SensorBlackout {
  int product_count = 0;
  double duration = 0.0;
  SourceLoc loc;
};

/// A part spawned explicitly (models_to_spawn.<frame>.models.<name> {type, pose}).
struct SpawnModel {
  std::string frame;  ///< e.g. "bin1", "agv1::kit_tray_1", "world"
  std::string name;
  std::string type;
  std::string colour;  ///< "" = none
  Pose pose;           ///< in `frame`, as written
  /// Where the cell puts it: `frame`/`pose`, except for frames of ARIAC's own models, read as
  /// ours (`agv1::kit_tray::tray` -> agv1::kit_tray_1, `bin2::link` -> bin2 with the pose moved;
  /// docs/orders.md). `frame` stays as written: ARIAC's part names depend on it.
  std::string cell_frame;
  Pose cell_pose;
  SourceLoc loc;
};

/// Our own experiment settings: the `raekit:` top-level key. All optional; defaults = ARIAC's world.
struct ExperimentSettings {
  double faulty_fraction = 0.0;   ///< extra faulty parts, each spawned part faulty with this prob.
  double grip_slip_prob = 0.0;    ///< per transport, probability the vacuum grip lets go
  double sensor_pos_noise = 0.001;  ///< logical camera position noise (m, std dev)
  double sensor_rot_noise = 0.01;   ///< logical camera orientation noise (rad, std dev)
  double belt_speed = 0.2;        ///< m/s
  double belt_jitter = 0.0;       ///< std dev (s) added to each belt arrival time
  std::string default_engine;     ///< "" = command line decides

  /// Throws InputError(file, line, ...) naming the first bad field: probabilities outside [0,1],
  /// negative noise or jitter, belt_speed <= 0 or absurd (> 10 m/s), a malformed engine name.
  void validate(const std::string& file = "raekit", int line = 0) const;
};

/// The message for one bad ExperimentSettings field value, or "" when `value` is fine for `key`
/// (one of faulty_fraction, grip_slip_prob, sensor_pos_noise, sensor_rot_noise, belt_speed,
/// belt_jitter). Shared by validate() and the parser, which adds the field's own line.
[[nodiscard]] std::string check_setting(const std::string& key, double value);

/// A whole trial file.
struct Trial {
  std::string file;                    ///< path as given
  /// Seconds; -1 = none. parse_trial gives kDefaultTimeLimit when the file has no time_limit.
  double time_limit = -1.0;
  /// The ARIAC year whose format the file uses (2017..2020), from the keys it uses: the rule is
  /// in docs/orders.md ("Which year"). Each year has its own scoring rules.
  int year = 2019;
  /// What decided `year`: "kit_count (line 20)"; "" when nothing did (2019, the default).
  std::string year_reason;
  std::optional<long> random_seed;     ///< ARIAC's random_seed, if present
  std::vector<Order> orders;           ///< in file order
  std::vector<BinGrid> bins;           ///< in file order
  /// File order of the top-level keys and of the models_over_bins keys (first occurrence of
  /// each): ARIAC numbers parts in the Python 2.7 dict order of these keys (ariac_names.hpp).
  std::vector<std::string> top_keys;
  std::vector<std::string> bin_keys;
  std::vector<BeltArrival> belt;       ///< one cycle, sorted by time
  /// options.belt_population_cycles (missing: 1); 0 with belt parts: they never arrive (warned).
  int belt_cycles = 1;
  /// faulty_products as written ("gear_part_3"); resolve_faulty() in instances.hpp maps them.
  std::vector<std::string> faulty;
  std::vector<SourceLoc> faulty_locs;  ///< one per `faulty` entry
  std::vector<DropRegion> drops;
  std::optional<SensorBlackout> blackout;
  std::vector<SpawnModel> spawns;
  /// options.model_type_aliases: alias -> ARIAC type as written (2020: coloured, "gear_part_red").
  std::map<std::string, std::string> aliases;
  bool insert_models_over_bins = true;
  bool spawn_extra_models = false;
  ExperimentSettings raekit;           ///< our `raekit:` key
  std::vector<std::string> warnings;   ///< "file:line: key 'shelves' is not modelled; ignored"
  SourceLoc belt_loc;                  ///< the belt_models key (0: none)
};

/// ARIAC's default_time_limit (gear.py, every year 2017-2020): a file without time_limit.
inline constexpr double kDefaultTimeLimit = 500.0;

/// Seconds between the starts of two belt population cycles: the last arrival time of one cycle,
/// but at least kMinBeltPeriod (so a cycle whose parts all arrive at 0 does not stack them).
inline constexpr double kMinBeltPeriod = 1.0;
[[nodiscard]] double belt_cycle_period(const Trial& t);

/// The order `id`, or nullptr.
[[nodiscard]] const Order* find_order(const Trial& t, const std::string& id);

}  // namespace raekit::orders
