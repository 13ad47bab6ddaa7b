#include "raekit/render/video.hpp"

#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace raekit::render {
namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

bool is_executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

/// The full path of `exe` (a name searched in PATH, or a path); "" if not found.
std::string find_executable(const std::string& exe) {
  if (exe.find('/') != std::string::npos) return is_executable(exe) ? exe : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) dir = ".";
    const fs::path p = fs::path(dir) / exe;
    if (is_executable(p)) return p.string();
  }
  return "";
}

std::string describe_status(int status) {
  if (status == -1) return fmt::format("could not be waited for ({})", std::strerror(errno));
  if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {}", WTERMSIG(status));
  return fmt::format("ended with wait status {}", status);
}

/// Blocks SIGPIPE in this thread while writing to the pipe, so a dead ffmpeg gives EPIPE instead
/// of killing the process; a SIGPIPE raised meanwhile is consumed before unblocking.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigemptyset(&pending);
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeGuard() {
    if (!was_pending_) {
      const timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  sigset_t pipe_;
  sigset_t old_;
  bool was_pending_ = false;
};

}  // namespace

void check_ffmpeg(const std::string& ffmpeg) {
  const std::string full = find_executable(ffmpeg);
  if (full.empty())
    throw std::runtime_error(fmt::format(
        "'{}' not found{}: video output needs ffmpeg; install the Debian package `ffmpeg` "
        "(apt-get install ffmpeg)",
        ffmpeg, ffmpeg.find('/') == std::string::npos ? " on PATH" : ""));
  const std::string cmd =
      fmt::format("{} -hide_banner -version >/dev/null 2>&1", shell_quote(full));
  const int status = std::system(cmd.c_str());
  if (status != 0)
    throw std::runtime_error(fmt::format(
        "'{}' does not run ({}): reinstall the Debian package `ffmpeg`", full,
        describe_status(status)));
}

void VideoOptions::validate() const {
  if (fps <= 0 || fps > 1000)
    throw std::invalid_argument(fmt::format("video options: fps must be in 1..1000, got {}", fps));
  if (crf < 0 || crf > 51)
    throw std::invalid_argument(fmt::format("video options: crf must be in 0..51, got {}", crf));
  if (preset.empty() || preset.find_first_not_of("abcdefghijklmnopqrstuvwxyz") != std::string::npos)
    throw std::invalid_argument(
        fmt::format("video options: preset must be an x264 preset name, got '{}'", preset));
  if (ffmpeg.empty()) throw std::invalid_argument("video options: ffmpeg must not be empty");
}

int even_up(int n) { return n + (n & 1); }

VideoWriter::VideoWriter(std::string path, int width, int height, VideoOptions options)
    : path_(std::move(path)), width_(width), height_(height), options_(std::move(options)) {
  options_.validate();
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(fmt::format("VideoWriter: invalid size {}x{}", width, height));
  if (path_.empty()) throw std::invalid_argument("VideoWriter: empty output path");
  check_ffmpeg(options_.ffmpeg);

  const fs::path target(path_);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::random_device rd;
  const std::string tag = fmt::format("{:08x}", rd());
  // Keep the extension: ffmpeg picks the container from it.
  tmp_path_ = (dir / fmt::format(".{}.tmp{}{}", target.stem().string(), tag,
                                 target.extension().string()))
                  .string();
  log_path_ = (dir / fmt::format(".{}.tmp{}.log", target.stem().string(), tag)).string();

  std::string filter;
  if (even_up(width) != width || even_up(height) != height)
    filter = fmt::format(" -vf pad={}:{}:0:0:black", even_up(width), even_up(height));
  const std::string cmd = fmt::format(
      "exec {} -nostdin -y -loglevel error -f rawvideo -pix_fmt rgb24 -s {}x{} -r {} -i pipe:0"
      "{} -c:v libx264 -preset {} -crf {} -pix_fmt yuv420p {} 2>{}",
      shell_quote(options_.ffmpeg), width, height, options_.fps, filter, options_.preset,
      options_.crf, shell_quote(tmp_path_), shell_quote(log_path_));
  pipe_ = ::popen(cmd.c_str(), "we");
  if (!pipe_)
    throw std::runtime_error(
        fmt::format("{}: cannot start ffmpeg: {}", path_, std::strerror(errno)));
}

VideoWriter::~VideoWriter() {
  if (pipe_) abort_pipe();
  std::error_code ec;
  if (!closed_ok_) fs::remove(tmp_path_, ec);
  fs::remove(log_path_, ec);
}

std::string VideoWriter::ffmpeg_log() const {
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "(no output)" : s;
}

void VideoWriter::abort_pipe() {
  // Closing stdin makes ffmpeg finish; its output is the temporary, removed by the caller.
  SigpipeGuard guard;
  ::pclose(pipe_);
  pipe_ = nullptr;
}

void VideoWriter::write(const Image& frame) {
  if (!pipe_)
    throw std::logic_error(fmt::format("{}: VideoWriter::write after close", path_));
  if (frame.width != width_ || frame.height != height_ || !frame.valid())
    throw std::invalid_argument(fmt::format("{}: frame is {}x{}, the video is {}x{}", path_,
                                            frame.width, frame.height, width_, height_));
  bool ok = true;
  int err = 0;
  {
    SigpipeGuard guard;
    ok = std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) == frame.rgb.size();
    err = errno;
  }
  if (!ok) {
    abort_pipe();
    std::error_code ec;
    fs::remove(tmp_path_, ec);
    throw std::runtime_error(fmt::format("{}: writing frame {} to ffmpeg failed ({}): {}", path_,
                                         frames_, std::strerror(err), ffmpeg_log()));
  }
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) {
    if (closed_ok_) return;
    throw std::logic_error(fmt::format("{}: VideoWriter::close after a failure", path_));
  }
  int status = 0;
  {
    SigpipeGuard guard;
    status = ::pclose(pipe_);
  }
  pipe_ = nullptr;
  const std::string log = status != 0 ? ffmpeg_log() : "";
  std::error_code ec;
  fs::remove(log_path_, ec);
  if (status != 0) {
    fs::remove(tmp_path_, ec);
    throw std::runtime_error(
        fmt::format("{}: ffmpeg {}: {}", path_, describe_status(status), log));
  }
  if (frames_ == 0) {
    fs::remove(tmp_path_, ec);
    throw std::runtime_error(fmt::format("{}: no frames were written", path_));
  }
  fs::rename(tmp_path_, path_, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp_path_, ec);
    throw std::runtime_error(fmt::format("{}: rename failed: {}", path_, why));
  }
  closed_ok_ = true;
}

}  // namespace raekit::render
