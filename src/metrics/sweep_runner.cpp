#include "raekit/metrics/sweep_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "raekit/common/atomic_file.hpp"
#include "raekit/common/error.hpp"
#include "raekit/common/json_numbers.hpp"
#include "raekit/common/random.hpp"

namespace fs = std::filesystem;

namespace raekit::metrics {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto pos = s.find(sep, start);
    out.push_back(s.substr(start, pos == std::string_view::npos ? std::string_view::npos
                                                                 : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

std::optional<std::uint64_t> to_u64(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read", p.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// An exclusive lock on DIR/.sweep.lock for as long as it lives (flock: released on death).
class DirLock {
 public:
  explicit DirLock(const fs::path& dir) {
    const fs::path p = dir / ".sweep.lock";
    fd_ = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw InputError(dir.string(), 0,
                       fmt::format("cannot create lock: {}", std::strerror(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError(dir.string(), 0, "another sweep is using this directory");
    }
  }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  ~DirLock() { ::close(fd_); }

 private:
  int fd_ = -1;
};

/// Temp files of write_file_atomic (".summary.json.tmp1a2b3c4d") left by a sweep killed while it
/// wrote one: removed under the lock, so that killed sweeps do not pile them up. The outputs
/// themselves are whole (the rename is atomic).
void remove_stale_temp_files(const fs::path& dir) {
  std::error_code ec;
  for (const char* name : {"summary.json", "summary.csv", "summary.md", "sweep.json",
                           "runs.jsonl"}) {
    const std::string prefix = fmt::format(".{}.tmp", name);
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove(e.path(), ec);
  }
}

// From common/random.hpp (portable), so fake results are the same everywhere.
double unit(std::uint64_t& s) { return to_unit(splitmix64_next(s)); }

nlohmann::json invocation_json(const SweepOptions& o) {
  return nlohmann::json{{"orders", o.orders},
                        {"engines", o.engines},
                        {"seeds", format_seeds(o.seeds)},
                        {"run_args", o.run_args},
                        {"shard", fmt::format("{}/{}", o.shard.index, o.shard.count)}};
}

/// sweep.json: the union of what the directory's invocations asked for, and each invocation.
nlohmann::json updated_manifest(const fs::path& path, const std::vector<nlohmann::json>& add) {
  nlohmann::json invocations = nlohmann::json::array();
  if (fs::exists(path)) {
    try {
      const auto old = nlohmann::json::parse(read_text(path));
      if (old.contains("invocations") && old["invocations"].is_array())
        invocations = old["invocations"];
    } catch (const std::exception&) {
      // A damaged manifest is rebuilt from this invocation.
    }
  }
  for (const auto& inv : add)
    if (std::find(invocations.begin(), invocations.end(), inv) == invocations.end())
      invocations.push_back(inv);
  std::set<std::string> orders, engines;
  std::vector<std::uint64_t> seeds;
  for (const auto& inv : invocations) {
    try {
      for (const auto& x : inv.at("orders")) orders.insert(x.get<std::string>());
      for (const auto& x : inv.at("engines")) engines.insert(x.get<std::string>());
      for (auto s : parse_seeds(inv.at("seeds").get<std::string>())) seeds.push_back(s);
    } catch (const std::exception&) {
    }
  }
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  return nlohmann::json{{"schema", kSweepSchema},
                        {"raekit_version", RAEKIT_VERSION},
                        {"orders", orders},
                        {"engines", engines},
                        {"seeds", seeds.empty() ? std::string() : format_seeds(seeds)},
                        {"invocations", invocations}};
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string mean_se(const Summary& s, int digits) {
  if (s.n == 0) return "-";
  return fmt::format("{:.{}f} ± {:.{}f}", s.mean, digits, s.stderr_, digits);
}

Summary summary_from_json(const nlohmann::json& j) {
  Summary s;
  get_int(j, "n", s.n);
  j.at("mean").get_to(s.mean);
  j.at("stddev").get_to(s.stddev);
  j.at("stderr").get_to(s.stderr_);
  j.at("min").get_to(s.min);
  j.at("max").get_to(s.max);
  return s;
}

}  // namespace

std::string to_string(const RunKey& k) {
  return fmt::format("{} {} {}", k.order, k.engine, k.seed);
}

RunKey key_of(const RunResult& r) { return {r.order, r.engine, r.seed}; }

// ---------------------------------------------------------------------------------- parsing

std::vector<std::uint64_t> parse_seeds(std::string_view text, const std::string& what) {
  constexpr std::uint64_t kMaxSeeds = 10'000'000;
  std::vector<std::uint64_t> out;
  if (trim(text).empty()) throw InputError(what, 0, "empty seed list");
  for (const auto item : split(text, ',')) {
    const auto dash = item.find('-');
    if (dash == std::string_view::npos) {
      const auto v = to_u64(item);
      if (!v) throw InputError(what, 0, fmt::format("'{}' is not a seed (want N or A-B)", item));
      out.push_back(*v);
      continue;
    }
    const auto a = to_u64(item.substr(0, dash)), b = to_u64(item.substr(dash + 1));
    if (!a || !b)
      throw InputError(what, 0, fmt::format("'{}' is not a seed range (want A-B)", item));
    if (*a > *b) throw InputError(what, 0, fmt::format("reversed seed range '{}'", item));
    if (*b - *a >= kMaxSeeds || out.size() + (*b - *a) >= kMaxSeeds)
      throw InputError(what, 0, fmt::format("more than {} seeds", kMaxSeeds));
    for (std::uint64_t s = *a;; ++s) {
      out.push_back(s);
      if (s == *b) break;
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string format_seeds(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += j == i ? fmt::format("{}", seeds[i]) : fmt::format("{}-{}", seeds[i], seeds[j]);
    i = j + 1;
  }
  return out;
}

std::vector<std::string> parse_name_list(std::string_view text, const std::string& what) {
  std::vector<std::string> out;
  for (const auto item : split(text, ',')) {
    const auto t = trim(item);
    if (t.empty()) throw InputError(what, 0, fmt::format("empty name in '{}'", text));
    if (std::find(out.begin(), out.end(), t) == out.end()) out.emplace_back(t);
  }
  return out;
}

void Shard::validate() const {
  if (count < 1) throw InputError("--shard", 0, fmt::format("shard count {} < 1", count));
  if (index < 0 || index >= count)
    throw InputError("--shard", 0,
                     fmt::format("shard index {} not in 0..{} (0-based)", index, count - 1));
}

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  const auto bad = [&] {
    return InputError("--shard", 0, fmt::format("'{}' is not i/N (0-based i < N)", text));
  };
  if (slash == std::string_view::npos) throw bad();
  const auto i = to_u64(text.substr(0, slash)), n = to_u64(text.substr(slash + 1));
  if (!i || !n || *n > 1'000'000 || *i > 1'000'000) throw bad();
  Shard s{int(*i), int(*n)};
  s.validate();
  return s;
}

// --------------------------------------------------------------------------------- progress

void ProgressOptions::validate() const {
  if (!(interval > 0.0)) throw InputError("--progress-interval", 0, "must be > 0");
  if (!(tty_refresh > 0.0)) throw InputError("progress", 0, "tty_refresh must be > 0");
  if (bar_width < 1) throw InputError("progress", 0, "bar_width must be >= 1");
}

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0)) return "?";
  const auto t = static_cast<long long>(std::llround(seconds));
  const long long h = t / 3600, m = (t / 60) % 60, s = t % 60;
  if (h > 0) return fmt::format("{}h{:02}m{:02}s", h, m, s);
  if (m > 0) return fmt::format("{}m{:02}s", m, s);
  return fmt::format("{}s", s);
}

ProgressReporter::ProgressReporter(std::ostream& out, int total, int jobs, ProgressOptions opts)
    : out_(out), total_(total), jobs_(std::max(1, jobs)), opts_(opts) {}

void ProgressReporter::run_finished(bool success, bool error, double duration, double now) {
  ++done_;
  if (error)
    ++errors_;
  else if (!success)
    ++unsuccessful_;
  duration_sum_ += std::max(0.0, duration);
}

double ProgressReporter::eta() const {
  const int remaining = total_ - done_;
  if (remaining <= 0) return 0.0;
  if (done_ == 0) return -1.0;
  return remaining * (duration_sum_ / done_) / std::min(jobs_, remaining);
}

std::string ProgressReporter::status(double now) const {
  const int pct = total_ > 0 ? done_ * 100 / total_ : 100;
  return fmt::format("{}/{} runs ({}%), {} unsuccessful, {} errors, elapsed {}, ETA {}", done_,
                     total_, pct, unsuccessful_, errors_, format_duration(now),
                     format_duration(eta()));
}

void ProgressReporter::print(double now, bool final) {
  last_print_ = now;
  last_printed_done_ = done_;
  if (opts_.tty) {
    const int filled = total_ > 0 ? done_ * opts_.bar_width / total_ : opts_.bar_width;
    out_ << "\r[" << std::string(std::size_t(filled), '#')
         << std::string(std::size_t(opts_.bar_width - filled), '.') << "] " << status(now)
         << "\x1b[K";
    printed_tty_ = true;
    if (final) out_ << "\n";
  } else {
    out_ << "sweep: " << status(now) << "\n";
  }
  out_.flush();
}

void ProgressReporter::tick(double now) {
  const int decile = total_ > 0 ? done_ * 10 / total_ : 10;
  const double every = opts_.tty ? opts_.tty_refresh : opts_.interval;
  if (now - last_print_ >= every || decile > last_decile_) {
    last_decile_ = std::max(last_decile_, decile);
    print(now, false);
  }
}

void ProgressReporter::finish(double now) {
  if (!opts_.tty && done_ == last_printed_done_) return;  // the last line says it all
  print(now, true);
}

// ------------------------------------------------------------------------------------ sweep

void SweepOptions::validate() const {
  if (orders.empty()) throw InputError("sweep", 0, "no order files (--orders)");
  if (engines.empty()) throw InputError("sweep", 0, "no engines (--engines)");
  if (seeds.empty()) throw InputError("sweep", 0, "no seeds (--seeds)");
  for (const auto& o : orders)
    if (o.empty()) throw InputError("sweep", 0, "empty order file name");
  for (const auto& e : engines)
    if (e.empty()) throw InputError("sweep", 0, "empty engine name");
  if (jobs < 1 || jobs > 1024)
    throw InputError("--jobs", 0, fmt::format("{} not in 1..1024", jobs));
  shard.validate();
  progress.validate();
  if (out.empty()) throw InputError("sweep", 0, "no output directory (--out)");
}

std::vector<RunSpec> plan_runs(const SweepOptions& opts) {
  std::set<RunKey> keys;
  for (const auto& o : opts.orders)
    for (const auto& e : opts.engines)
      for (const auto s : opts.seeds) keys.insert({o, e, s});
  std::vector<RunSpec> out;
  std::size_t k = 0;
  for (const auto& key : keys) {
    if (k++ % std::size_t(opts.shard.count) != std::size_t(opts.shard.index)) continue;
    out.push_back({key.order, key.engine, key.seed, opts.run_args});
  }
  return out;
}

bool same_outcome(const RunResult& a, const RunResult& b) {
  auto ja = to_json(a), jb = to_json(b);
  // Machine-dependent, or not an outcome (the files a run wrote besides its result).
  for (const char* k : {"wall_time", "planning_time", "peak_rss_mb", "artifacts"}) {
    ja.erase(k);
    jb.erase(k);
  }
  if (a.physics.empty() || b.physics.empty()) {  // empty: written before it
    ja.erase("physics");
    jb.erase("physics");
  }
  if (a.arm1_busy < 0 || b.arm1_busy < 0) {  // -1: written before the busy fractions existed
    for (const char* k : {"arm1_busy", "arm2_busy"}) {
      ja.erase(k);
      jb.erase(k);
    }
  }
  if (a.planned_decisions == 0 || b.planned_decisions == 0) {  // 0: also "written before it"
    ja.erase("planned_decisions");
    jb.erase("planned_decisions");
  }
  // A result written before achievable_score existed (-1) agrees with any value of it (and
  // of lost_by_cause, added with it).
  if (a.achievable_score < 0 || b.achievable_score < 0) {
    for (const char* k : {"achievable_score", "lost_by_cause"}) {
      ja.erase(k);
      jb.erase(k);
    }
  }
  return ja == jb;
}

RunsText parse_runs(std::string_view text, const std::string& name) {
  RunsText out;
  std::map<RunKey, RunResult> runs;
  std::vector<RunKey> order;
  std::size_t pos = 0;
  int line_no = 0;
  out.keep = text.size();
  while (pos < text.size()) {
    ++line_no;
    const auto nl = text.find('\n', pos);
    // Only a line without its newline can be a killed writer's partial record: a record and its
    // newline are appended in one write, the newline last. A bad line that has its newline is
    // damage, reported like any other bad line.
    const bool partial = nl == std::string_view::npos;
    const std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    const std::size_t start = pos;
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    if (trim(line).empty()) continue;
    RunResult r;
    try {
      r = run_result_from_json(nlohmann::json::parse(line));
    } catch (const std::exception& e) {
      if (partial) {  // a killed writer's partial line: dropped
        out.keep = start;
        out.dropped_line = line_no;
        break;
      }
      throw InputError(name, line_no, fmt::format("bad run record: {}", e.what()));
    }
    if (nl == std::string_view::npos) out.missing_newline = true;  // complete, no newline
    const RunKey key = key_of(r);
    const auto it = runs.find(key);
    if (it != runs.end()) {
      if (!same_outcome(it->second, r))
        throw InputError(name, line_no, fmt::format("conflicting results for {}", to_string(key)));
      continue;
    }
    order.push_back(key);
    runs.emplace(key, std::move(r));
  }
  out.runs.reserve(order.size());
  for (const auto& k : order) out.runs.push_back(std::move(runs.at(k)));
  return out;
}

std::vector<RunResult> read_runs(const fs::path& jsonl, bool repair) {
  std::error_code ec;
  if (!fs::exists(jsonl, ec)) return {};
  const std::string text = read_text(jsonl);
  RunsText parsed = parse_runs(text, jsonl.string());
  if (repair && parsed.dropped_line > 0) fs::resize_file(jsonl, parsed.keep);
  else if (repair && parsed.missing_newline) append_line_durable(jsonl, "");
  return std::move(parsed.runs);
}

SweepReport run_sweep(const SweepOptions& opts, const RunFn& run, std::ostream& progress) {
  opts.validate();
  fs::create_directories(opts.out);
  const DirLock lock(opts.out);
  remove_stale_temp_files(opts.out);
  const fs::path jsonl = opts.out / "runs.jsonl";
  std::vector<RunResult> all = read_runs(jsonl, /*repair=*/true);
  std::set<RunKey> done;
  for (const auto& r : all) done.insert(key_of(r));

  SweepReport rep;
  const auto plan = plan_runs(opts);
  rep.planned = int(plan.size());
  std::vector<RunSpec> todo;
  for (const auto& s : plan)
    if (!done.count(s.key())) todo.push_back(s);
  rep.skipped = rep.planned - int(todo.size());

  const fs::path manifest = opts.out / "sweep.json";
  write_file_atomic(manifest, updated_manifest(manifest, {invocation_json(opts)}).dump(2) + "\n");

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto since = [&](Clock::time_point t) {
    return std::chrono::duration<double>(t - t0).count();
  };
  ProgressReporter reporter(progress, int(todo.size()), opts.jobs, opts.progress);

  std::mutex mu;
  std::condition_variable cv;
  std::size_t next = 0;
  int active = 0;
  bool abort = false;
  std::exception_ptr input_error;
  std::exception_ptr record_error;  // runs.jsonl could not be written (a full disk): stop
  std::mutex record_mu;             // one append at a time (a failed one is cut off again)

  const auto worker = [&] {
    while (true) {
      RunSpec spec;
      {
        std::lock_guard<std::mutex> g(mu);
        if (abort || next >= todo.size()) break;
        spec = todo[next++];
      }
      const auto start = Clock::now();
      std::optional<RunResult> result;
      std::string error;
      try {
        result = run(spec);
        if (key_of(*result) != spec.key())
          throw std::runtime_error(fmt::format("the result is for {}", to_string(key_of(*result))));
        try {
          std::lock_guard<std::mutex> rg(record_mu);
          append_line_durable(jsonl, to_json(*result).dump());
        } catch (const std::exception& e) {
          // Not a run error: no later run could be recorded either. Stop starting runs; the
          // file keeps whole lines only, and a rerun resumes once there is room.
          std::lock_guard<std::mutex> g(mu);
          abort = true;
          if (!record_error)
            record_error = std::make_exception_ptr(std::runtime_error(fmt::format(
                "cannot record {}: {}; the sweep stopped (rerun the same command to resume)",
                to_string(spec.key()), e.what())));
          throw;
        }
      } catch (const InputError&) {
        std::lock_guard<std::mutex> g(mu);
        abort = true;
        if (!input_error) input_error = std::current_exception();
        result.reset();
        error = "aborted";
      } catch (const std::exception& e) {
        result.reset();
        error = e.what();
      } catch (...) {
        result.reset();
        error = "unknown exception";
      }
      const double dur = std::chrono::duration<double>(Clock::now() - start).count();
      std::lock_guard<std::mutex> g(mu);
      if (result) {
        ++rep.executed;
        if (!result->success) ++rep.unsuccessful;
        reporter.run_finished(result->success, false, dur, since(Clock::now()));
        all.push_back(std::move(*result));
      } else {
        ++rep.errors;
        rep.error_messages.push_back(fmt::format("{}: {}", to_string(spec.key()), error));
        reporter.run_finished(false, true, dur, since(Clock::now()));
      }
      cv.notify_all();
    }
    std::lock_guard<std::mutex> g(mu);
    --active;
    cv.notify_all();
  };

  const int nthreads = int(std::min<std::size_t>(std::size_t(opts.jobs), todo.size()));
  std::vector<std::thread> threads;
  {
    std::lock_guard<std::mutex> g(mu);
    active = nthreads;
  }
  for (int i = 0; i < nthreads; ++i) threads.emplace_back(worker);
  {
    std::unique_lock<std::mutex> g(mu);
    const double refresh = opts.progress.tty ? opts.progress.tty_refresh
                                             : std::min(opts.progress.interval, 1.0);
    while (active > 0) {
      if (!opts.quiet) reporter.tick(since(Clock::now()));
      cv.wait_for(g, std::chrono::duration<double>(refresh));
    }
    if (!opts.quiet) reporter.finish(since(Clock::now()));
  }
  for (auto& t : threads) t.join();
  if (input_error) std::rethrow_exception(input_error);
  if (record_error) std::rethrow_exception(record_error);

  rep.recorded = int(all.size());
  write_summaries(opts.out, summarize_runs(all));
  return rep;
}

int merge_sweeps(const std::vector<fs::path>& inputs, const fs::path& out) {
  if (inputs.empty()) throw InputError("--merge", 0, "no sweep directories to merge");
  fs::create_directories(out);
  const DirLock lock(out);
  remove_stale_temp_files(out);
  std::map<RunKey, std::pair<RunResult, std::string>> runs;
  std::vector<nlohmann::json> invocations;
  std::vector<fs::path> sources = inputs;
  std::error_code ec;
  bool out_listed = false;
  for (const auto& in : inputs)
    if (fs::equivalent(in, out, ec)) out_listed = true;
  if (!out_listed && fs::exists(out / "runs.jsonl")) sources.push_back(out);
  for (const auto& dir : sources) {
    const fs::path jsonl = dir / "runs.jsonl";
    if (!fs::exists(jsonl))
      throw InputError(dir.string(), 0, "no runs.jsonl (not a sweep directory)");
    for (auto& r : read_runs(jsonl)) {
      const RunKey key = key_of(r);
      const auto it = runs.find(key);
      if (it == runs.end()) {
        runs.emplace(key, std::make_pair(std::move(r), jsonl.string()));
      } else if (!same_outcome(it->second.first, r)) {
        throw InputError(jsonl.string(), 0,
                         fmt::format("conflicting results for {} (also in {})", to_string(key),
                                     it->second.second));
      }
    }
    const fs::path m = dir / "sweep.json";
    if (fs::exists(m)) {
      try {
        const auto manifest = nlohmann::json::parse(read_text(m));
        for (const auto& inv : manifest.at("invocations")) invocations.push_back(inv);
      } catch (const std::exception&) {
      }
    }
  }
  std::string lines;
  std::vector<RunResult> all;
  for (auto& [key, v] : runs) {
    lines += to_json(v.first).dump() + "\n";
    all.push_back(std::move(v.first));
  }
  write_file_atomic(out / "runs.jsonl", lines);
  write_file_atomic(out / "sweep.json", updated_manifest(out / "sweep.json", invocations).dump(2) +
                                            "\n");
  write_summaries(out, summarize_runs(std::move(all)));
  return int(runs.size());
}

// -------------------------------------------------------------------------------- summaries

std::vector<GroupStats> summarize_runs(std::vector<RunResult> runs) {
  std::sort(runs.begin(), runs.end(),
            [](const RunResult& a, const RunResult& b) { return key_of(a) < key_of(b); });
  return aggregate_runs(runs);
}

nlohmann::json summary_json(const std::vector<GroupStats>& groups) {
  int n = 0;
  for (const auto& g : groups) n += g.runs;
  nlohmann::json overall = nlohmann::json::array();
  for (const auto& t : totals_by_engine(groups)) overall.push_back(to_json(t));
  return nlohmann::json{
      {"schema", kSweepSchema}, {"runs", n}, {"groups", to_json(groups)}, {"overall", overall}};
}

std::string summary_csv(const std::vector<GroupStats>& groups) {
  std::string out =
      "order,engine,n,successes,success_rate,success_ci_lo,success_ci_hi,score_mean,score_se,"
      "cost_n,cost_mean,cost_se,efficiency_mean,efficiency_se,sim_time_mean,sim_time_se,"
      "wall_time_mean,wall_time_se,retries_mean,retries_se,planning_time_mean,planning_time_se,"
      "arm_collisions,achievable_runs,achieved_points,achievable_points,score_over_achievable,"
      "full_score\n";
  for (const auto& g : groups) {
    out += fmt::format("{},{},{},{},{},{},{}", csv_field(g.order), csv_field(g.engine), g.runs,
                       g.successes, g.success_rate(), g.success_ci.lo, g.success_ci.hi);
    out += fmt::format(",{},{},{},{},{}", g.score.mean, g.score.stderr_, g.cost.n, g.cost.mean,
                       g.cost.stderr_);
    for (const Summary* s : {&g.efficiency, &g.sim_time, &g.wall_time, &g.retries,
                             &g.planning_time})
      out += fmt::format(",{},{}", s->mean, s->stderr_);
    out += fmt::format(",{},{},{},{},{},{}\n", g.arm_collisions, g.achievable_runs,
                       g.achieved_points, g.achievable_points, g.score_over_achievable(),
                       g.full_score);
  }
  return out;
}

namespace {
/// "0.62 (322/522)", or "n/a" when no run records its achievable score.
std::string fraction_cell(long achieved, long achievable, int runs) {
  if (runs == 0 || achievable <= 0) return "n/a";
  return fmt::format("{:.2f} ({}/{})", double(achieved) / achievable, achieved, achievable);
}
}  // namespace

std::string summary_markdown(const std::vector<GroupStats>& groups) {
  std::string out =
      "| order | engine | n | success [95% CI] | score | score / achievable | cost (successes) | "
      "efficiency | sim time (s) | wall time (s) | retries | planning (s) |\n"
      "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& g : groups) {
    out += fmt::format("| {} | {} | {} | {:.1f}% [{:.1f}, {:.1f}] | {} | {} | {} | {} | {} | {} | "
                       "{} | {} |\n",
                       md_cell(g.order), md_cell(g.engine), g.runs, 100.0 * g.success_rate(),
                       100.0 * g.success_ci.lo, 100.0 * g.success_ci.hi, mean_se(g.score, 2),
                       fraction_cell(g.achieved_points, g.achievable_points, g.achievable_runs),
                       mean_se(g.cost, 2), mean_se(g.efficiency, 4), mean_se(g.sim_time, 2),
                       mean_se(g.wall_time, 2), mean_se(g.retries, 2),
                       mean_se(g.planning_time, 3));
  }
  const auto totals = totals_by_engine(groups);
  if (!totals.empty()) {
    out += "\n| engine | orders | runs | full score | score / achievable | sim time (s) | "
           "wall time (s) |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& t : totals)
      out += fmt::format("| {} | {} | {} | {} of {} | {} | {:.0f} | {:.0f} |\n", md_cell(t.engine),
                         t.orders, t.runs, t.full_score, t.achievable_runs,
                         fraction_cell(t.achieved_points, t.achievable_points, t.achievable_runs),
                         t.sim_time, t.wall_time);
  }
  out += "\nMean ± standard error; cost over successful runs only; efficiency is 1/cost on "
         "success, 0 otherwise. Score / achievable: summed scores over summed achievable scores "
         "(what a perfect agent could reach with the parts that exist), over the runs that "
         "record it; full score: runs that reached it.\n";
  return out;
}

void write_summaries(const fs::path& dir, const std::vector<GroupStats>& groups) {
  write_file_atomic(dir / "summary.json", summary_json(groups).dump(2) + "\n");
  write_file_atomic(dir / "summary.csv", summary_csv(groups));
  write_file_atomic(dir / "summary.md", summary_markdown(groups));
}

GroupStats group_stats_from_json(const nlohmann::json& j) {
  try {
    GroupStats g;
    j.at("order").get_to(g.order);
    j.at("engine").get_to(g.engine);
    get_int(j, "runs", g.runs);
    get_int(j, "successes", g.successes);
    j.at("success_ci").at("lo").get_to(g.success_ci.lo);
    j.at("success_ci").at("hi").get_to(g.success_ci.hi);
    g.score = summary_from_json(j.at("score"));
    g.normalized_score = summary_from_json(j.at("normalized_score"));
    g.efficiency = summary_from_json(j.at("efficiency"));
    g.cost = summary_from_json(j.at("cost"));
    g.sim_time = summary_from_json(j.at("sim_time"));
    g.wall_time = summary_from_json(j.at("wall_time"));
    g.planning_time = summary_from_json(j.at("planning_time"));
    g.retries = summary_from_json(j.at("retries"));
    g.failed_commands = summary_from_json(j.at("failed_commands"));
    get_int(j, "arm_collisions", g.arm_collisions);
    // Added later: summaries written before have none.
    g.achievable_runs = value_int(j, "achievable_runs", 0);
    g.achieved_points = value_int(j, "achieved_points", 0L);
    g.achievable_points = value_int(j, "achievable_points", 0L);
    g.full_score = value_int(j, "full_score", 0);
    if (g.runs < 0 || g.successes < 0 || g.successes > g.runs)
      throw std::invalid_argument("successes not in 0..runs");
    return g;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

std::vector<GroupStats> parse_summary(std::string_view text, const std::string& name) {
  nlohmann::json j;
  const auto line_at = [&](std::size_t at) {
    at = std::min(at, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  };
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // The line of the byte where parsing stopped (1-based; nlohmann counts bytes from 1).
    const int line = line_at(e.byte > 0 ? e.byte - 1 : 0);
    if (e.byte >= text.size() && text.find_first_not_of(" \t\r\n") != std::string_view::npos)
      throw InputError(name, line, fmt::format("truncated sweep summary: the JSON ends after {} "
                                               "bytes before it is complete (a copy cut short?)",
                                               text.size()));
    throw InputError(name, line, fmt::format("not a sweep summary: {}", e.what()));
  } catch (const nlohmann::json::exception& e) {
    // Found by fuzz/fuzz_results: a number beyond double's range (`1e999`) is out_of_range
    // (406), not a parse_error, and carries no position: the line of the number it names.
    const std::string what = e.what();
    int line = 0;
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    if (q1 != std::string::npos && q2 > q1 + 1)
      if (const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1)); at != text.npos)
        line = line_at(at);
    throw InputError(name, line, fmt::format("not a sweep summary: {}", what));
  }
  try {
    const nlohmann::json* groups = &j;
    if (j.is_object()) {
      if (value_int(j, "schema", 0) != kSweepSchema)
        throw std::invalid_argument(fmt::format("schema {} (this build reads {})",
                                                value_int(j, "schema", 0), kSweepSchema));
      groups = &j.at("groups");
    }
    if (!groups->is_array()) throw std::invalid_argument("groups is not an array");
    std::vector<GroupStats> out;
    for (const auto& g : *groups) out.push_back(group_stats_from_json(g));
    return out;
  } catch (const std::exception& e) {
    throw InputError(name, 0, fmt::format("not a sweep summary: {}", e.what()));
  }
}

std::vector<GroupStats> read_summary(const fs::path& path) {
  const fs::path p = fs::is_directory(path) ? path / "summary.json" : path;
  std::string text;
  try {
    text = read_text(p);
  } catch (const std::exception&) {
    throw InputError(p.string(), 0, "cannot read the summary (no such file?)");
  }
  return parse_summary(text, p.string());
}

// ---------------------------------------------------------------------------------- runners

FakeRunnerOptions FakeRunnerOptions::from_env() {
  FakeRunnerOptions o;
  if (const char* d = std::getenv("RAEKIT_FAKE_DELAY"); d && *d) o.delay = std::atof(d);
  if (const char* f = std::getenv("RAEKIT_FAKE_FAIL"); f && *f)
    o.fail_seeds = parse_seeds(f, "RAEKIT_FAKE_FAIL");
  if (const char* l = std::getenv("RAEKIT_FAKE_LOG"); l && *l) o.log = l;
  return o;
}

RunResult fake_result(const RunSpec& spec) {
  std::uint64_t st = fnv1a(spec.order) ^ (fnv1a(spec.engine) * 31) ^ (spec.seed * 0x9e37ULL);
  const bool plan = spec.engine == "rae-plan";
  RunResult r;
  r.order = spec.order;
  r.engine = spec.engine;
  r.seed = spec.seed;
  r.max_score = 6 + int(fnv1a(spec.order) % 10);
  r.achievable_score = r.max_score;
  r.success = unit(st) < (plan ? 0.85 : 0.7);
  r.score = r.success ? r.max_score : int(unit(st) * r.max_score);
  r.cost = (plan ? 36.0 : 40.0) + 20.0 * unit(st);
  r.sim_time = 1.5 * r.cost + 10.0 * unit(st);
  r.wall_time = 0.5 + unit(st);
  r.retries = int(unit(st) * 4);
  r.failed_commands = r.retries;
  r.planning_time = plan ? 0.05 + 0.2 * unit(st) : 0.0;
  r.rollouts = plan ? long(100 + unit(st) * 100) : 0;
  r.decisions = 10 + long(unit(st) * 10);
  r.finalize();
  return r;
}

RunFn fake_runner(FakeRunnerOptions opts) {
  return [opts = std::move(opts)](const RunSpec& spec) -> RunResult {
    if (!opts.log.empty()) append_line_durable(opts.log, to_string(spec.key()));
    // As `raekit run --max-wall S` (what sweep --max-wall passes on): a run longer than S stops
    // at S, unsuccessful, recorded with stopped = "max_wall".
    double max_wall = 0.0;
    for (const auto& a : spec.run_args)
      if (a.rfind("--max-wall=", 0) == 0) max_wall = std::atof(a.c_str() + 11);
    const bool stop = max_wall > 0.0 && opts.delay > max_wall;
    const double sleep = stop ? max_wall : opts.delay;
    if (sleep > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(sleep));
    if (stop) {
      RunResult r = fake_result(spec);
      r.success = false;
      r.score = 0;
      r.stopped = "max_wall";
      r.finalize();
      return r;
    }
    if (std::find(opts.fail_seeds.begin(), opts.fail_seeds.end(), spec.seed) !=
        opts.fail_seeds.end())
      throw std::runtime_error(fmt::format("fake failure of seed {}", spec.seed));
    return fake_result(spec);
  };
}

}  // namespace raekit::metrics
