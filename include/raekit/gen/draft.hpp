#pragma once
/// A trial being generated, shaped as ARIAC 2019's trial file, and its YAML text. The emitter
/// writes ARIAC's own keys in the order ARIAC's files use (time_limit, options, orders,
/// models_over_bins, ...) and nothing of raekit's: a generated file runs in ARIAC as it is.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace raekit::gen {

/// An angle and how the file writes it: ARIAC's quals write 'pi/4', its finals decimals.
struct Angle {
  double value = 0.0;
  std::string text = "0";
  /// value = num * pi / den, written 'pi/4', '-3*pi/4', 'pi' or 0.
  [[nodiscard]] static Angle pi_fraction(int num, int den);
  /// Written as a decimal with 4 places (value rounded to them).
  [[nodiscard]] static Angle decimal(double value);
};

struct DraftProduct {
  std::string name;         ///< "part_0"
  std::string type;         ///< one of orders::part_types() (the file may name it by an alias)
  double x = 0.0, y = 0.0;  ///< tray frame, metres
  Angle yaw;
  bool flipped = false;  ///< roll pi (ARIAC 2019 flipped only pulleys)
};

struct DraftOrder {
  std::string id;                  ///< "order_0", "order_0_update_0", "order_1"
  std::string condition = "time";  ///< time, wanted_products, unwanted_products
  double value = 0.0;              ///< seconds or a product count
  int shipments = 1;
  std::vector<std::string> destinations;  ///< one per shipment: agv1, agv2, any
  bool write_destinations = true;         ///< false: omitted (all any), as final_01 does
  std::vector<DraftProduct> products;
};

/// One models_over_bins grid (bin frame: the bin's corner; z 0 on the bin floor).
struct DraftGrid {
  int bin = 1;
  std::string type;
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
  Angle yaw;
  int nx = 1, ny = 1;
  /// The part positions in the bin frame, as orders::BinGrid::poses() computes them.
  [[nodiscard]] std::vector<Eigen::Vector2d> positions() const;
};

/// A models_to_spawn part lying loose in bin `bin` (written in the world frame).
struct DraftSpawn {
  std::string name;  ///< the models_to_spawn key (ARIAC renames the model)
  std::string type;
  int bin = 1;
  double x = 0.0, y = 0.0;  ///< bin frame
  Angle yaw;
};

struct DraftArrival {
  std::string type;
  double time = 0.0;  ///< seconds, one decimal
  Angle yaw;
};

struct DraftDrop {
  std::string name;   ///< "above_agv_1"
  std::string frame;  ///< "agv1::kit_tray_1", or "world" (not written: gear.py's default)
  std::string type;
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  Eigen::Vector3d destination = Eigen::Vector3d::Zero();
  Angle destination_yaw;
};

struct Draft {
  std::vector<std::string> header;  ///< comment lines at the top, without "# "
  double time_limit = 500.0;
  bool spawn_extra_models = false;
  int belt_cycles = 0;  ///< options.belt_population_cycles, written only with belt parts
  std::map<std::string, std::string> alias_of;  ///< part type -> alias products use for it
  std::vector<DraftOrder> orders;
  std::vector<int> bin_order;  ///< order of the models_over_bins keys
  std::vector<DraftGrid> grids;
  std::vector<DraftSpawn> spawns;
  std::vector<DraftArrival> belt;
  std::vector<DraftDrop> drops;
  std::optional<std::pair<int, double>> blackout;  ///< product_count, duration
  std::vector<std::string> faulty;                 ///< ARIAC model names
  std::optional<long> random_seed;
};

/// The trial file's text.
[[nodiscard]] std::string emit_yaml(const Draft& d);

}  // namespace raekit::gen
