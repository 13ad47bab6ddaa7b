#pragma once
/// Benchmark sweeps: run every (order, engine, seed) as its own simulation, `jobs` at a time,
/// record each result in DIR/runs.jsonl (resumable), and write per-(order, engine) summaries.
/// See docs/sweeps.md.
#include <compare>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "raekit/metrics/result.hpp"
#include "raekit/metrics/sweep.hpp"

namespace raekit::metrics {

/// Version of the sweep.json / summary.json layouts (`schema` key).
inline constexpr int kSweepSchema = 1;

/// What identifies a run in a sweep: a sweep directory holds at most one result per key.
struct RunKey {
  std::string order;
  std::string engine;
  std::uint64_t seed = 0;
  auto operator<=>(const RunKey&) const = default;
  bool operator==(const RunKey&) const = default;
};

/// "order engine seed" (for messages and logs).
[[nodiscard]] std::string to_string(const RunKey& k);
[[nodiscard]] RunKey key_of(const RunResult& r);

/// One run to execute.
struct RunSpec {
  std::string order;                  ///< trial file, as given on the command line
  std::string engine;                 ///< "rae", "rae-plan", ...
  std::uint64_t seed = 0;
  std::vector<std::string> run_args;  ///< extra arguments for `raekit run`
  [[nodiscard]] RunKey key() const { return {order, engine, seed}; }
};

/// Executes one run and returns its result. Throwing raekit::InputError aborts the whole sweep
/// (bad configuration); any other exception counts as a run error: the run is not recorded and a
/// later resume retries it.
using RunFn = std::function<RunResult(const RunSpec&)>;

/// Seeds from "1-50", "7", "1,3,7-9" (sorted, duplicates removed). Throws InputError (`file`
/// names the option) on an empty list, a reversed range or anything that is not a number.
[[nodiscard]] std::vector<std::uint64_t> parse_seeds(std::string_view text,
                                                     const std::string& what = "--seeds");
/// The compact form of sorted seeds ("1-3,7,9-10"); parse_seeds(format_seeds(s)) == s.
[[nodiscard]] std::string format_seeds(const std::vector<std::uint64_t>& seeds);
/// A comma-separated list of names ("rae,rae-plan"); throws InputError on an empty item.
[[nodiscard]] std::vector<std::string> parse_name_list(std::string_view text,
                                                       const std::string& what = "--engines");

/// A deterministic slice of a sweep: shard `index` of `count` takes the k-th run of the sorted
/// full run list when k % count == index. The index is 0-based (0 <= index < count).
struct Shard {
  int index = 0;
  int count = 1;
  /// Throws InputError unless count >= 1 and 0 <= index < count.
  void validate() const;
  [[nodiscard]] bool whole() const { return count == 1; }
};
/// "i/N" (0-based i) -> Shard; throws InputError on anything else.
[[nodiscard]] Shard parse_shard(std::string_view text);

/// How progress is shown.
struct ProgressOptions {
  bool tty = false;         ///< one self-rewriting line ('\r') instead of periodic lines
  double interval = 10.0;   ///< s between plain lines (a line is also printed every 10 %)
  double tty_refresh = 0.5; ///< s between redraws of the tty line
  int bar_width = 24;       ///< characters of the tty bar
  /// Throws InputError unless interval > 0, tty_refresh > 0 and bar_width >= 1.
  void validate() const;
};

/// Progress of a sweep: done/total, unsuccessful runs, run errors and the time left. Times are
/// seconds since the start of the sweep, passed in (so tests control the clock). Not thread-safe.
class ProgressReporter {
 public:
  /// `total`: runs this invocation executes; `jobs`: how many run at a time (for the ETA).
  ProgressReporter(std::ostream& out, int total, int jobs, ProgressOptions opts = {});
  /// One run finished after `duration` s: `success` is the run's outcome, `error` a run error.
  void run_finished(bool success, bool error, double duration, double now);
  /// Print if due (tty: every tty_refresh s; plain: every `interval` s or each new 10 %).
  void tick(double now);
  /// Print the final state (tty: ends the line).
  void finish(double now);
  /// Estimated seconds left: remaining runs x mean duration / min(jobs, remaining); < 0 while
  /// nothing has finished.
  [[nodiscard]] double eta() const;
  /// The current status text (without '\r' or newline), e.g.
  /// "12/100 runs (12%), 3 unsuccessful, 0 errors, elapsed 1m02s, ETA 7m40s".
  [[nodiscard]] std::string status(double now) const;
  [[nodiscard]] int done() const { return done_; }

 private:
  void print(double now, bool final);
  std::ostream& out_;
  int total_, jobs_;
  ProgressOptions opts_;
  int done_ = 0, unsuccessful_ = 0, errors_ = 0;
  double duration_sum_ = 0.0;
  double last_print_ = -1e300;
  int last_decile_ = 0;
  int last_printed_done_ = -1;
  bool printed_tty_ = false;
};

/// "1h02m03s", "4m05s", "7s" (rounded to whole seconds; "?" for a negative value).
[[nodiscard]] std::string format_duration(double seconds);

/// Parameters of a sweep.
struct SweepOptions {
  std::vector<std::string> orders;
  std::vector<std::string> engines;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> run_args;  ///< forwarded to every run
  int jobs = 1;                       ///< runs at a time
  Shard shard;
  std::filesystem::path out;          ///< the sweep directory
  ProgressOptions progress;
  bool quiet = false;                 ///< no progress output
  /// Throws InputError on an empty orders/engines/seeds list, jobs outside [1, 1024], an invalid
  /// shard or progress option, or an empty `out`.
  void validate() const;
};

/// The runs of `opts` in this shard: the sorted full list (order, engine, seed), sliced.
[[nodiscard]] std::vector<RunSpec> plan_runs(const SweepOptions& opts);

/// What a sweep invocation did.
struct SweepReport {
  int planned = 0;       ///< runs of this invocation (its shard)
  int skipped = 0;       ///< already in runs.jsonl
  int executed = 0;      ///< recorded now
  int unsuccessful = 0;  ///< recorded now with success = false
  int errors = 0;        ///< run errors (not recorded; a resume retries them)
  int recorded = 0;      ///< results in runs.jsonl afterwards (also other parameters' runs)
  std::vector<std::string> error_messages;  ///< "order engine seed: what"
};

/// Results of DIR/runs.jsonl, one per key (identical duplicates are dropped; conflicting ones,
/// see same_outcome(), throw InputError). A missing file gives none. A last line that is
/// truncated or unparseable (a killed writer) is ignored and, with `repair`, cut off the file so
/// later appends start on a fresh line; a bad line elsewhere throws InputError (`file:line`).
[[nodiscard]] std::vector<RunResult> read_runs(const std::filesystem::path& jsonl,
                                               bool repair = false);

/// What parse_runs made of a runs.jsonl text.
struct RunsText {
  std::vector<RunResult> runs;   ///< one per key, in file order
  std::size_t keep = 0;          ///< bytes before the dropped partial last line (else all)
  int dropped_line = 0;          ///< the partial last line that was dropped; 0: none
  bool missing_newline = false;  ///< the last record is complete but has no newline
};
/// read_runs on text (`name` for messages): the same checks, no file access (fuzz/).
[[nodiscard]] RunsText parse_runs(std::string_view text, const std::string& name);

/// Whether two results of the same key agree on everything but the wall-clock measurements
/// (wall_time, planning_time, peak_rss_mb) and the files the runs wrote (artifacts).
[[nodiscard]] bool same_outcome(const RunResult& a, const RunResult& b);

/// Run the sweep: skip the runs already in out/runs.jsonl, execute the others `jobs` at a time
/// with `run`, append each result to out/runs.jsonl as it finishes (append_line_durable), then
/// write out/sweep.json and the summaries of all recorded runs. Progress goes to `progress`.
/// Only one sweep may use a directory at a time (a lock file; a second one throws InputError).
/// Throws InputError when `run` does (after the runs in flight finish).
SweepReport run_sweep(const SweepOptions& opts, const RunFn& run, std::ostream& progress);

/// Combine the runs of sweep directories `inputs` (and those already in `out`) into `out`:
/// dedupe by key (conflicting duplicates throw InputError), write out/runs.jsonl, sweep.json and
/// the summaries. Returns the number of distinct runs. Throws InputError on a directory without
/// runs.jsonl.
int merge_sweeps(const std::vector<std::filesystem::path>& inputs,
                 const std::filesystem::path& out);

/// Sort by key and aggregate (the order of `runs` does not change the result).
[[nodiscard]] std::vector<GroupStats> summarize_runs(std::vector<RunResult> runs);

/// summary.json: {"schema", "runs", "groups": [to_json(GroupStats)...]}.
[[nodiscard]] nlohmann::json summary_json(const std::vector<GroupStats>& groups);
/// summary.csv: a header and one row per group (see docs/sweeps.md for the columns).
[[nodiscard]] std::string summary_csv(const std::vector<GroupStats>& groups);
/// summary.md: a Markdown table, one row per group.
[[nodiscard]] std::string summary_markdown(const std::vector<GroupStats>& groups);
/// Write summary.json, summary.csv and summary.md into `dir` (write_file_atomic each).
void write_summaries(const std::filesystem::path& dir, const std::vector<GroupStats>& groups);

/// Inverse of to_json(GroupStats). Throws std::invalid_argument on a missing/mistyped key.
[[nodiscard]] GroupStats group_stats_from_json(const nlohmann::json& j);
/// Read a summary.json (or DIR/summary.json for a directory). Throws InputError (naming the
/// file) when it is missing, unreadable or invalid.
[[nodiscard]] std::vector<GroupStats> read_summary(const std::filesystem::path& path);
/// read_summary on text (`name` for messages). A text cut short (the JSON ends before it is
/// complete) is `name:LINE: truncated sweep summary: ...`.
[[nodiscard]] std::vector<GroupStats> parse_summary(std::string_view text,
                                                    const std::string& name);

/// FOR TESTS: a fake runner that needs no simulation. Results are a deterministic function of
/// (order, engine, seed), including wall_time (so summaries are reproducible).
struct FakeRunnerOptions {
  double delay = 0.0;                  ///< s to sleep per run
  std::vector<std::uint64_t> fail_seeds;  ///< these seeds throw std::runtime_error (run errors)
  std::filesystem::path log;           ///< if set, append to_string(key) of every executed run
  /// From the environment: RAEKIT_FAKE_DELAY (s), RAEKIT_FAKE_FAIL (seed list), RAEKIT_FAKE_LOG.
  [[nodiscard]] static FakeRunnerOptions from_env();
};
/// The fake result of `spec` (no delay, no failure, no log).
[[nodiscard]] RunResult fake_result(const RunSpec& spec);
[[nodiscard]] RunFn fake_runner(FakeRunnerOptions opts = {});

}  // namespace raekit::metrics
