#pragma once
/// Reading ARIAC trial YAML files (2017-2020 kitting years, plus our `raekit:` key) into Trial.
/// The format, what is accepted, warned about and rejected: docs/orders.md.
#include <iosfwd>
#include <string>
#include <vector>

#include "raekit/orders/trial.hpp"

namespace raekit::orders {

/// Read and parse the file at `path`. Throws InputError: `path: cannot open: <reason>` when it
/// cannot be read, `path:LINE: message` (1-based LINE) for any syntax or content error.
/// Keys of cells we do not model (2020 shelves, 2021 stations, ...) only add Trial::warnings.
[[nodiscard]] Trial load_trial(const std::string& path);

/// Parse `yaml_text`; `file_name` is used in messages and stored in Trial::file.
[[nodiscard]] Trial parse_trial(const std::string& yaml_text, const std::string& file_name);

/// Options of validate_files (a single flag: nothing to validate).
struct ValidateOptions {
  bool quiet = false;  ///< print errors only (no `ok` lines, no warnings)
};

/// Validate each file: prints `path: ok (N orders, M parts, ...)` to `out` and its warnings to
/// `err`, or the error `path:LINE: message` to `err`. Every file is checked even after an error.
/// Returns 0 when all are valid, kExitBadInput (2) otherwise.
[[nodiscard]] int validate_files(const std::vector<std::string>& paths, std::ostream& out,
                                 std::ostream& err, const ValidateOptions& opts = {});

}  // namespace raekit::orders
