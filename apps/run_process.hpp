#pragma once
/// The sweep's production runner: each run is `raekit run` as a child process. It lives with the
/// CLI, not in the metrics library: only the app knows its own command line (the library's
/// run_sweep takes any metrics::RunFn).
#include <filesystem>

#include "raekit/metrics/sweep_runner.hpp"

namespace raekit::app {

/// `exe run ORDER --engine E --seed S --out TMP --quiet ARGS...` as a child process (its
/// stdout/stderr to a per-run log under `work_dir`), then metrics::read_result(TMP). The child
/// dies with the sweep (PR_SET_PDEATHSIG). Exit 2 of the child throws InputError (with the log's
/// last lines); other failures throw std::runtime_error and keep the log.
[[nodiscard]] metrics::RunFn subprocess_runner(std::filesystem::path exe,
                                               std::filesystem::path work_dir);
/// The path of the running executable (/proc/self/exe).
[[nodiscard]] std::filesystem::path current_executable();

}  // namespace raekit::app
