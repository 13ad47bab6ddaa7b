// libFuzzer target: the readers of what sweeps write, as `sweep --merge` (runs.jsonl: parse_runs,
// then the summaries of what it read) and `raekit check` (summary.json: parse_summary, then the
// comparison and its report) use them, on arbitrary bytes; also the result-file reader
// (run_result_from_json) that a sweep applies to each run's --out. Bad input must end in
// InputError (or std::invalid_argument for a result file, as read_result documents); anything
// else is a finding. The summaries of readable runs must read back (summary_json -> parse_summary).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "raekit/common/error.hpp"
#include "raekit/metrics/regression.hpp"
#include "raekit/metrics/result.hpp"
#include "raekit/metrics/sweep_runner.hpp"

namespace m = raekit::metrics;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {  // runs.jsonl, as sweep --merge reads each shard
    const m::RunsText runs = m::parse_runs(text, "runs.jsonl");
    const auto groups = m::summarize_runs(runs.runs);
    (void)m::summary_csv(groups);
    (void)m::summary_markdown(groups);
    const std::string written = m::summary_json(groups).dump(2);
    try {
      (void)m::parse_summary(written, "written summary.json");
    } catch (const raekit::InputError& e) {  // what we write must read back
      std::fprintf(stderr, "summary of readable runs does not read back: %s\n", e.what());
      std::abort();
    }
  } catch (const raekit::InputError&) {
  }
  try {  // summary.json, as raekit check reads it
    const auto groups = m::parse_summary(text, "summary.json");
    (void)m::format_check_report(m::check_regressions(groups, groups));
  } catch (const raekit::InputError&) {
  }
  try {  // one run's result file
    nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!j.is_discarded()) (void)m::run_result_from_json(j);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
