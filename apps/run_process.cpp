#include "run_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "raekit/common/error.hpp"
#include "raekit/metrics/result.hpp"

namespace raekit::app {

namespace fs = std::filesystem;
using metrics::RunFn;
using metrics::RunResult;
using metrics::RunSpec;

namespace {

/// The last `lines` lines of `log`, joined by " | " and led by one ("" if none or unreadable).
std::string tail_of(const fs::path& log, std::size_t lines = 5) {
  std::ifstream in(log, std::ios::binary);
  if (!in) return "";
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::size_t pos = text.size();
  for (std::size_t i = 0; i < lines && pos != std::string::npos && pos > 0; ++i)
    pos = text.rfind('\n', pos - 1);
  std::string t = (pos == std::string::npos) ? text : text.substr(pos + 1);
  std::string joined;
  for (const char c : t) joined += c == '\n' ? std::string(" | ") : std::string(1, c);
  return joined.empty() ? "" : " | " + joined;
}

}  // namespace

fs::path current_executable() { return fs::read_symlink("/proc/self/exe"); }

RunFn subprocess_runner(fs::path exe, fs::path work_dir) {
  return [exe = std::move(exe), work_dir = std::move(work_dir)](const RunSpec& s) -> RunResult {
    static std::atomic<unsigned> counter{0};
    fs::create_directories(work_dir);
    const std::string stem =
        fmt::format("run-{}-{}-{}-{}", ::getpid(), counter++, s.engine, s.seed);
    const fs::path out_json = work_dir / (stem + ".json");
    const fs::path log = work_dir / (stem + ".log");
    std::vector<std::string> args = {exe.string(), "run",  s.order,           "--engine",
                                     s.engine,     "--seed", std::to_string(s.seed), "--out",
                                     out_json.string(), "--quiet"};
    args.insert(args.end(), s.run_args.begin(), s.run_args.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0)
      throw std::runtime_error(fmt::format("{}: cannot create: {}", log.string(),
                                           std::strerror(errno)));
    const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(log_fd);
      if (null_fd >= 0) ::close(null_fd);
      throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
    }
    if (pid == 0) {  // child: async-signal-safe calls only
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      if (null_fd >= 0) ::dup2(null_fd, 0);
      ::dup2(log_fd, 1);
      ::dup2(log_fd, 2);
      ::execv(argv[0], argv.data());
      static const char msg[] = "raekit sweep: exec failed\n";
      [[maybe_unused]] auto n = ::write(2, msg, sizeof msg - 1);
      ::_exit(127);
    }
    ::close(log_fd);
    if (null_fd >= 0) ::close(null_fd);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) throw std::runtime_error("waitpid failed");
    const bool exited = WIFEXITED(status);
    const int rc = exited ? WEXITSTATUS(status) : -1;
    if (exited && rc == 2)
      throw InputError(s.order, 0, fmt::format("raekit run ({} seed {}) exited 2 (bad input){}",
                                               s.engine, s.seed, tail_of(log)));
    if (!exited || rc != 0) {
      std::error_code ec;
      fs::remove(out_json, ec);
      throw std::runtime_error(
          fmt::format("raekit run {} (log kept: {}){}",
                      exited ? fmt::format("exited {}", rc)
                             : fmt::format("killed by signal {}", WTERMSIG(status)),
                      log.string(), tail_of(log)));
    }
    RunResult r;
    try {
      r = metrics::read_result(out_json);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{} (log kept: {})", e.what(), log.string()));
    }
    std::error_code ec;
    fs::remove(out_json, ec);
    fs::remove(log, ec);
    if (r.engine != s.engine || r.seed != s.seed)
      throw std::runtime_error(
          fmt::format("raekit run wrote a result for {} seed {}", r.engine, r.seed));
    r.order = s.order;  // the key uses the path as given to the sweep
    return r;
  };
}

}  // namespace raekit::app
