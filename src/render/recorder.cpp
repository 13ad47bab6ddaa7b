#include "raekit/render/recorder.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "raekit/common/error.hpp"
#include "raekit/render/image.hpp"
#include "raekit/sim/world.hpp"

namespace raekit::render {
namespace fs = std::filesystem;

namespace {

/// A camera name as a path component: "free:overview" -> "free_overview".
std::string path_safe(const std::string& camera) {
  std::string s = camera;
  for (char& c : s)
    if (c == ':' || c == '/' || c == '\\') c = '_';
  return s;
}

/// out.mp4 + camera -> out_camera.mp4.
std::string video_for_camera(const std::string& out, const std::string& camera) {
  const fs::path p(out);
  return (p.parent_path() / (p.stem().string() + "_" + path_safe(camera) + p.extension().string()))
      .string();
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// Creates `dir` (and parents) and checks that it is a writable directory; InputError otherwise.
void prepare_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError("--frames", 0,
                     fmt::format("cannot create the frames directory '{}'{}", dir.string(),
                                 ec ? ": " + ec.message() : std::string()));
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError("--frames", 0,
                     fmt::format("the frames directory '{}' is not writable", dir.string()));
  // Remove stale frames of an earlier recording (only names this recorder writes).
  static const std::regex frame_re(R"(frame_\d{6,}\.png)");
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), frame_re))
      fs::remove(e.path(), ec);
  }
}

}  // namespace

std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > 8192 || h > 8192)
    throw InputError("--size", 0,
                     "expected WxH between 16x16 and 8192x8192, got '" + text + "'");
  return {w, h};
}

void RecorderOptions::validate() const {
  if (!(fps > 0.0) || fps > 240.0)
    throw InputError("--fps", 0, fmt::format("expected 0 < fps <= 240, got {}", fps));
  if (!video_path.empty() && std::floor(fps) != fps)
    throw InputError("--fps", 0, fmt::format("a video needs a whole number of frames per second, "
                                             "got {}",
                                             fps));
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw InputError("--size", 0,
                     fmt::format("expected WxH between 16x16 and 8192x8192, got {}x{}", width,
                                 height));
  if (!(start_time >= 0.0) || !std::isfinite(start_time))
    throw InputError("recorder", 0, fmt::format("start_time must be >= 0, got {}", start_time));
  if (camera.empty()) throw InputError("--camera", 0, "empty camera name");
  if (!video_path.empty() && fs::path(video_path).filename().empty())
    throw InputError("--video", 0, fmt::format("'{}' is not a file name", video_path));
  RenderOptions r = render;
  r.width = width;
  r.height = height;
  try {
    r.validate();
    VideoOptions v = video;
    v.fps = std::max(1, static_cast<int>(fps));
    v.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError("recorder", 0, e.what());
  }
}

void preflight(const RecorderOptions& o) {
  o.validate();
  if (o.video_path.empty()) return;
  const fs::path p(o.video_path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const bool in_frames = !o.frames_dir.empty() &&
                         dir.lexically_normal() == fs::path(o.frames_dir).lexically_normal();
  if (!in_frames && !fs::is_directory(dir))
    throw InputError("--video", 0,
                     fmt::format("the directory '{}' of '{}' does not exist", dir.string(),
                                 o.video_path));
  check_ffmpeg(o.video.ffmpeg);  // std::runtime_error naming the Debian package
}

Overlay make_overlay(double sim_time, const OverlayInfo& info) {
  Overlay ov;
  ov.top_left = {{"time", fmt::format("{:.2f} s", sim_time)}};
  if (!info.arm1.empty()) ov.top_right.emplace_back("arm1", info.arm1);
  if (!info.arm2.empty()) ov.top_right.emplace_back("arm2", info.arm2);
  if (!info.status.empty()) ov.top_right.emplace_back("", info.status);
  if (!info.score.empty()) ov.bottom_left = {{"score", info.score}};
  return ov;
}

std::string RecordingSummary::describe() const {
  std::string where;
  if (!frames_dir.empty()) where = frames_dir;
  for (const auto& v : videos) where += (where.empty() ? "" : " and ") + v;
  return fmt::format("recorded {} frame{} ({} {}) to {} in {:.1f} s", frames,
                     frames == 1 ? "" : "s", cameras.size() == 1 ? "camera" : "cameras",
                     join(cameras), where.empty() ? "nowhere" : where, wall_seconds);
}

RunRecorder::RunRecorder(const mjModel* m, RecorderOptions options)
    : m_(m), opt_(std::move(options)) {
  if (!m_) throw std::invalid_argument("RunRecorder: null model");
  if (!opt_.enabled())
    throw std::invalid_argument("RunRecorder: neither frames_dir nor video_path is set");
  preflight(opt_);

  // The camera(s).
  const std::vector<std::string> names = camera_names(m_);
  if (opt_.camera == "all") {
    cameras_ = names;
  } else if (std::find(names.begin(), names.end(), opt_.camera) != names.end()) {
    cameras_ = {opt_.camera};
  } else {
    throw InputError("--camera", 0,
                     fmt::format("unknown camera '{}'; available: {}, all", opt_.camera,
                                 join(names)));
  }

  // The size against the off-screen buffer.
  const int offw = m_->vis.global.offwidth, offh = m_->vis.global.offheight;
  if (opt_.width > offw || opt_.height > offh)
    throw InputError("--size", 0,
                     fmt::format("{}x{} does not fit the model's off-screen buffer {}x{} "
                                 "(raise <visual><global offwidth=\"..\" offheight=\"..\"/> or "
                                 "record smaller)",
                                 opt_.width, opt_.height, offw, offh));

  // Everything checked: now create things.
  for (const auto& cam : cameras_) {
    if (opt_.frames_dir.empty()) {
      frame_dirs_.emplace_back();
    } else {
      const fs::path dir = opt_.camera == "all" ? fs::path(opt_.frames_dir) / path_safe(cam)
                                                : fs::path(opt_.frames_dir);
      prepare_dir(dir);
      frame_dirs_.push_back(dir.string());
    }
  }
  RenderOptions ro = opt_.render;
  ro.width = opt_.width;
  ro.height = opt_.height;
  renderer_ = std::make_unique<Renderer>(m_, ro);

  if (!opt_.video_path.empty()) {
    VideoOptions vo = opt_.video;
    vo.fps = static_cast<int>(opt_.fps);
    std::error_code ec;
    const fs::path p(opt_.video_path);
    if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);  // = frames_dir
    for (const auto& cam : cameras_) {
      const std::string path =
          opt_.camera == "all" ? video_for_camera(opt_.video_path, cam) : opt_.video_path;
      videos_.push_back(std::make_unique<VideoWriter>(path, opt_.width, opt_.height, vo));
    }
  }
}

RunRecorder::~RunRecorder() = default;  // VideoWriter's destructor discards an unfinished video

double RunRecorder::next_frame_time() const {
  return opt_.start_time + static_cast<double>(next_k_) / opt_.fps;
}

int RunRecorder::on_tick(const sim::World& world, const OverlayInfo& info,
                         const std::vector<Ghost>* ghosts) {
  return on_tick(world.data(), world.time(), info, ghosts);
}

namespace {
/// The last boundary start + k/fps reached by sim_time (a tiny tolerance absorbs the rounding
/// of accumulated time steps: 200 * 0.01 may be 1.9999999999).
long boundary(double sim_time, double start, double fps) {
  return static_cast<long>(std::floor((sim_time - start) * fps + 1e-6));
}
}  // namespace

bool RunRecorder::due(double sim_time) const {
  return !finished_ && sim_time + 1e-9 >= opt_.start_time &&
         boundary(sim_time, opt_.start_time, opt_.fps) >= next_k_;
}

int RunRecorder::on_tick(const mjData* d, double sim_time, const OverlayInfo& info,
                         const std::vector<Ghost>* ghosts) {
  if (finished_) throw std::logic_error("RunRecorder::on_tick after finish()");
  if (sim_time + 1e-9 < opt_.start_time) return 0;
  const long k = boundary(sim_time, opt_.start_time, opt_.fps);
  if (k < next_k_) return 0;
  const int repeat = static_cast<int>(k - next_k_ + 1);
  next_k_ = k + 1;
  emit(d, sim_time, info, repeat, ghosts);
  return repeat;
}

void RunRecorder::emit(const mjData* d, double sim_time, const OverlayInfo& info, int repeat,
                       const std::vector<Ghost>* ghosts) {
  const auto t0 = std::chrono::steady_clock::now();
  const Overlay ov = make_overlay(sim_time, info);
  for (size_t c = 0; c < cameras_.size(); ++c) {
    const Image img = renderer_->render(d, cameras_[c], opt_.overlay ? &ov : nullptr, ghosts);
    ++renders_;
    if (!frame_dirs_[c].empty()) {
      // A tick that crossed several boundaries repeats its frame under the next numbers.
      for (int r = 0; r < repeat; ++r)
        write_png((fs::path(frame_dirs_[c]) / fmt::format("frame_{:06d}.png", frames_ + r))
                      .string(),
                  img);
    }
    if (!videos_.empty())
      for (int r = 0; r < repeat; ++r) videos_[c]->write(img);
  }
  frames_ += repeat;
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

RecordingSummary RunRecorder::finish() {
  if (finished_) return summary_;
  finished_ = true;  // even if a close() throws: the recording is over
  const auto t0 = std::chrono::steady_clock::now();
  for (auto& v : videos_) v->close();
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary_.frames = frames_;
  summary_.renders = renders_;
  summary_.cameras = cameras_;
  for (const auto& v : videos_) summary_.videos.push_back(v->path());
  summary_.frames_dir = opt_.frames_dir;
  summary_.wall_seconds = wall_;
  return summary_;
}

}  // namespace raekit::render
