// `raekit report DIR -o report.html [--title TEXT] [--script PATH]`: one self-contained HTML page
// of a sweep directory (summary, score / achievable, points lost by cause, RAE-Plan vs RAE seed by
// seed, one row per run with its lost lines, tray shots and links to its trace and video).
//
// The runs are read here (metrics::read_runs: a bad line is `runs.jsonl:LINE: ...`, exit 2) and
// completed where older results lack a field, as `raekit run` computes it: the achievable score
// (metrics::achievable_score of the trial's parts for that seed) and the points lost by cause
// (metrics::lost_by_cause, from the result's shipments and lost lines). The page itself is drawn
// by scripts/report_sweep (Python, matplotlib: the plots), as scripts/plot_sweep draws a sweep's
// plots; it writes the page atomically.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "raekit/common/atomic_file.hpp"
#include "raekit/common/error.hpp"
#include "raekit/metrics/achievable.hpp"
#include "raekit/metrics/lost.hpp"
#include "raekit/metrics/result.hpp"
#include "raekit/metrics/sweep_runner.hpp"
#include "raekit/orders/instances.hpp"
#include "raekit/orders/parse.hpp"

namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string dir;
  std::string out;
  std::string title;
  std::string script;  ///< "" = found next to the binary or in the source tree's scripts/
};

/// scripts/report_sweep: $RAEKIT_SCRIPTS, next to the binary (an install), the binary's
/// ../scripts (a build directory inside the checkout), then the source tree it was built from.
fs::path find_script(const std::string& given) {
  if (!given.empty()) {
    if (!fs::is_regular_file(given))
      throw raekit::InputError("--script", 0, fmt::format("'{}' is not a file", given));
    return given;
  }
  std::vector<fs::path> cands;
  if (const char* env = std::getenv("RAEKIT_SCRIPTS")) cands.emplace_back(fs::path(env) / "report_sweep");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    cands.push_back(exe.parent_path() / "report_sweep");
    cands.push_back(exe.parent_path().parent_path() / "scripts" / "report_sweep");
  }
  cands.emplace_back(fs::path(RAEKIT_SOURCE_DIR) / "scripts" / "report_sweep");
  for (const auto& c : cands)
    if (fs::is_regular_file(c)) return c;
  std::string where;
  for (const auto& c : cands) where += (where.empty() ? "" : ", ") + c.string();
  throw std::runtime_error("cannot find scripts/report_sweep (looked at " + where +
                           "; set RAEKIT_SCRIPTS or --script)");
}

/// Runs `argv` and returns its exit status (128 + signal when killed).
int run_process(const std::vector<std::string>& argv) {
  std::vector<char*> cargs;
  for (const auto& s : argv) cargs.push_back(const_cast<char*>(s.c_str()));
  cargs.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    execvp(cargs[0], cargs.data());
    std::cerr << "raekit report: cannot run " << argv[0] << ": " << std::strerror(errno) << "\n";
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

/// The runs with what older results lack filled in, as `raekit run` computes it: the achievable
/// score (per order and seed: the trial's parts for that seed) and the points lost by cause
/// (metrics::lost_by_cause_of_result). Orders that cannot be read are left as they are (a warning).
/// `derived`: per run, whether it got its causes here.
std::vector<raekit::metrics::RunResult> completed_runs(const fs::path& jsonl,
                                                       std::vector<bool>* derived) {
  auto runs = raekit::metrics::read_runs(jsonl);
  std::map<std::string, std::shared_ptr<const raekit::orders::Trial>> trials;  // null: unreadable
  derived->assign(runs.size(), false);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto& r = runs[i];
    if (r.achievable_score >= 0) continue;
    auto [it, fresh] = trials.try_emplace(r.order);
    if (fresh) {
      try {
        it->second = std::make_shared<raekit::orders::Trial>(raekit::orders::load_trial(r.order));
      } catch (const raekit::InputError& e) {
        std::cerr << "raekit report: warning: no achievable score for " << r.order << ": "
                  << e.what() << "\n";
      }
    }
    if (!it->second) continue;
    const raekit::metrics::Achievable perfect = raekit::metrics::achievable_score(
        *it->second, raekit::orders::plan_parts(*it->second, r.seed));
    r.achievable_score = perfect.score;
    if (!r.lost_by_cause.empty() || r.score >= perfect.score) continue;
    if (auto causes = raekit::metrics::lost_by_cause_of_result(r, perfect.game)) {
      r.lost_by_cause = std::move(*causes);
      (*derived)[i] = true;
    }
  }
  return runs;
}

int report(const ReportArgs& a) {
  const fs::path dir(a.dir);
  if (!fs::is_directory(dir)) throw raekit::InputError(a.dir, 0, "not a directory");
  const fs::path jsonl = dir / "runs.jsonl";
  if (!fs::is_regular_file(jsonl))
    throw raekit::InputError(jsonl.string(), 0, "no runs.jsonl here (not a sweep directory)");
  const fs::path out_dir = fs::absolute(a.out).parent_path();
  if (!fs::is_directory(out_dir))
    throw raekit::InputError(a.out, 0,
                             fmt::format("the directory {} does not exist", out_dir.string()));
  const fs::path script = find_script(a.script);

  std::vector<bool> derived;
  const auto runs = completed_runs(jsonl, &derived);
  if (runs.empty()) throw raekit::InputError(jsonl.string(), 1, "no runs");
  if (const auto n = std::count(derived.begin(), derived.end(), true); n > 0)
    std::cerr << fmt::format("raekit report: {} run(s) written before results carried "
                             "lost_by_cause: their causes derived from their shipments and lost "
                             "lines\n",
                             n);
  // The completed runs go to the script in a scratch file beside the output (removed after).
  std::string lines;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    nlohmann::json j = raekit::metrics::to_json(runs[i]);
    if (derived[i]) j["lost_by_cause_derived"] = true;  // for the page's note only
    lines += j.dump() + "\n";
  }
  const fs::path scratch =
      out_dir / fmt::format(".{}.runs-{}.jsonl", fs::path(a.out).filename().string(), getpid());
  raekit::write_file_atomic(scratch, lines);
  // Through its #! line (/usr/bin/python3, Debian's python3-matplotlib), as scripts/plot_sweep:
  // another python3 first on PATH may lack matplotlib.
  std::vector<std::string> argv{script.string(), a.dir, "-o", a.out,
                                "--runs", scratch.string(), "--runs-name", jsonl.string()};
  if (::access(script.c_str(), X_OK) != 0) argv.insert(argv.begin(), "/usr/bin/python3");
  if (!a.title.empty()) {
    argv.emplace_back("--title");
    argv.push_back(a.title);
  }
  int rc = 0;
  try {
    rc = run_process(argv);
  } catch (...) {
    std::error_code ec;
    fs::remove(scratch, ec);
    throw;
  }
  std::error_code ec;
  fs::remove(scratch, ec);
  if (rc == 0) return 0;
  return rc == 2 ? raekit::kExitBadInput : 1;
}

}  // namespace

RAEKIT_COMMAND("report",
               "One self-contained HTML page of a sweep directory (tables, plots, every run)",
               [](CLI::App& sub) -> std::function<int()> {
                 auto a = std::make_shared<ReportArgs>();
                 sub.add_option("DIR", a->dir, "A sweep directory (runs.jsonl, summary.json)")
                     ->required();
                 sub.add_option("-o,--out", a->out, "The HTML file to write")->required();
                 sub.add_option("--title", a->title, "The page's title");
                 sub.add_option("--script", a->script,
                                "scripts/report_sweep to use (default: found next to the binary "
                                "or in the source tree)");
                 return [a] { return report(*a); };
               });
