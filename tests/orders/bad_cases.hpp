#pragma once
// The malformed order fixtures under tests/data/orders/bad/ and the exact error each must give;
// shared by tests/orders (validate_files) and tests/cli (the raekit binary).
#include <string>

namespace raekit::testdata {

struct BadCase {
  const char* file;  // under tests/data/orders/bad/
  int line;          // the exact 1-based line the message must name
  const char* says;  // a piece of the message
};

inline const BadCase kBadCases[] = {
    {"unknown_part_type", 11, "unknown part type 'widget_part'"},
    {"pose_missing_numbers", 13, "must be a list of 3 numbers, got 2"},
    {"pose_non_numeric", 14, "rpy[1]: bad number or expression 'zero'"},
    {"pose_bad_expression", 14, "rpy[2]: bad number or expression 'pi/*2'"},
    {"negative_count", 7, "shipment_count = -1 must be >= 1"},
    {"absurd_count", 22, "num_models_x = 10000 is absurd"},
    {"yaml_syntax", 11, "YAML syntax error"},
    {"bad_destination", 8, "unknown destination 'agv3'"},
    {"destinations_count", 8, "destinations has 1 entry but shipment_count is 2"},
    {"unknown_condition", 5, "unknown condition 'sometimes'"},
    {"time_not_number", 2, "time_limit must be a number, got 'soon'"},
    {"grip_slip_prob", 26, "raekit.grip_slip_prob = 1.5 is a probability"},
    {"key_typo", 7, "unknown key 'shipment_cont' in orders.order_0"},
    {"update_unknown_order", 4, "updates order 'order_1', which is not in the file"},
    {"bad_alias", 5, "unknown part type 'sprocket_part'"},
    // A repeated key is a warning and the later value wins (as PyYAML): shipment_count 3.
    {"duplicate_key", 9, "destinations has 2 entries but shipment_count is 3"},
    {"blackout_negative_duration", 26, "sensor_blackout.duration = -5 s"},
    {"no_orders", 1, "no 'orders' key"},
    // Issue 23: bins no cell of the file's year had, bounded resources, bounded expressions.
    {"bin_no_year", 22, "bin9 is not a bin of ARIAC 2019's cell (bin1..bin6"},
    {"bin_of_no_year", 13, "no ARIAC year had 'bin17'"},
    {"spawn_alias_expansion", 43, "more than 200 models to spawn in the file (limit 200)"},
    {"belt_cycles_too_many_parts", 5, "2100 parts (0 in bins, 0 spawned, 21 belt parts x 100 "
                                      "cycles): too many (limit 2000)"},
    {"expression_too_deep", 12, "expression nested too deeply"},
};


/// Absolute path of a fixture under tests/data/orders/bad/.
inline std::string bad_path(const std::string& name) {
  return std::string(RAEKIT_SOURCE_DIR) + "/tests/data/orders/bad/" + name + ".yaml";
}

}  // namespace raekit::testdata
