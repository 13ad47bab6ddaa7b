#pragma once
/// Recording a simulated run: numbered PNG frames and/or an H.264 MP4 at a fixed rate of
/// simulated time (`raekit run ... --frames DIR --video out.mp4 --fps N --camera NAME|all`).
///
///   raekit::render::RecorderOptions ro;
///   ro.video_path = "run.mp4";
///   ro.fps = 10;
///   raekit::render::RunRecorder rec(world.model(), ro);  // all checks happen here
///   ... every tick: rec.on_tick(world, {.status = "fulfil_order(order_0)"});
///   const auto summary = rec.finish();                     // video renamed into place
///
/// Timing: frames are taken at the simulated times start_time + k/fps, k = 0, 1, ... on_tick()
/// renders whenever the sim time reaches the next boundary; a tick that crosses several
/// boundaries (a control period longer than 1/fps, or the first tick after t=0) repeats its
/// frame, so a run from t=0 to T gives floor(T*fps)+1 frames whatever the control period.
///
/// Rendering never changes results: the recorder only reads mjData (Renderer restores the few
/// fields mjv_updateScene touches), so a run with a recorder is byte-identical to one without.
///
/// Threading: the recorder owns a Renderer and thus an OpenGL context, which belongs to the
/// constructing thread; on_tick() and finish() must be called from that thread
/// (std::logic_error otherwise).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "raekit/render/renderer.hpp"
#include "raekit/render/video.hpp"

namespace raekit::sim {
class World;
}

namespace raekit::render {

/// "WxH" -> (width, height), each 16..8192. Throws InputError (file "--size") for bad text.
[[nodiscard]] std::pair<int, int> parse_size(const std::string& text);

/// The recorder's default renderer settings: RenderOptions{} with shadows off and samples = 0
/// (multisampling off) for speed with software GL.
[[nodiscard]] inline RenderOptions fast_render_options() {
  RenderOptions o;
  o.shadows = false;
  o.samples = 0;
  return o;
}

/// What a recording writes and how. Nothing is recorded unless frames_dir or video_path is set.
struct RecorderOptions {
  /// Numbered PNGs DIR/frame_000000.png, ... (DIR/<camera>/frame_... for camera "all"); the
  /// directory is created. Stale frame_NNNNNN.png files already there are removed at start so
  /// the directory holds exactly this run's frames. "" = no PNGs.
  std::string frames_dir;
  /// An MP4 file (H.264, yuv420p), streamed to ffmpeg, renamed into place by finish(). For
  /// camera "all": one video per camera, <stem>_<camera><ext> (':' -> '_'). "" = no video.
  std::string video_path;
  /// Frames per second of simulated time, (0, 240]; must be a whole number with a video.
  double fps = 10;
  /// Sim time of frame 0 (runs start at 0). A first tick later than this repeats that frame for
  /// every boundary it passed.
  double start_time = 0.0;
  /// A model camera, a free-camera preset ("free:overview", see camera_names()) or "all".
  std::string camera = "overview";
  int width = 640;   ///< must fit the model's <visual><global offwidth>
  int height = 480;  ///< must fit the model's <visual><global offheight>
  bool overlay = true;  ///< sim time, arm tasks / status, score over the frame
  /// Renderer settings; width/height are taken from the fields above. Shadows and
  /// multisampling are off by default for speed (software GL), reflections stay on.
  RenderOptions render = fast_render_options();
  /// ffmpeg executable, crf and preset of the video; fps is taken from the field above.
  VideoOptions video = {};

  /// True when anything is to be recorded (frames_dir or video_path set).
  [[nodiscard]] bool enabled() const { return !frames_dir.empty() || !video_path.empty(); }
  /// Throws InputError (file = the CLI flag, e.g. "--fps") for a bad value. Model-dependent
  /// checks (camera name, size against the off-screen buffer) are RunRecorder's.
  void validate() const;
};

/// The checks that need no model, for a CLI to run before it builds the cell: validate(), the
/// video's directory (InputError) and ffmpeg when a video is requested (std::runtime_error
/// naming the Debian package). Writes nothing. RunRecorder's constructor runs them too.
void preflight(const RecorderOptions& options);

/// What the overlay shows besides the sim time (top-left). Empty fields are not drawn.
struct OverlayInfo {
  std::string arm1{};    ///< current task/method of arm1 (top-right)
  std::string arm2{};    ///< current task/method of arm2 (top-right)
  std::string score{};   ///< the score so far, e.g. "4/12" (bottom-left)
  std::string status{};  ///< a free status line, e.g. RunHooks' status (top-right, last)
};

/// The Overlay drawn for `info` at `sim_time` (exposed for tests and other tools).
[[nodiscard]] Overlay make_overlay(double sim_time, const OverlayInfo& info);

/// What a recording produced.
struct RecordingSummary {
  long frames = 0;                   ///< frames per camera (time steps recorded)
  long renders = 0;                  ///< render() calls (frames repeated in one tick count once)
  std::vector<std::string> cameras;  ///< cameras recorded
  std::vector<std::string> videos;   ///< video files written
  std::string frames_dir;            ///< "" when no PNGs were written
  double wall_seconds = 0.0;         ///< wall time spent rendering, encoding and writing
  /// One line, e.g. "recorded 11 frames (camera overview) to out/ and run.mp4 in 0.8 s".
  [[nodiscard]] std::string describe() const;
};

/// Renders a run to PNG frames and/or video. Not copyable or movable (owns a GL context).
class RunRecorder {
 public:
  /// Checks everything before the run starts, and before writing anything: the options
  /// (InputError), the camera (InputError listing the available names), the size against the
  /// model's off-screen buffer (InputError naming offwidth/offheight), the video's directory
  /// (InputError), ffmpeg when a video is requested (std::runtime_error naming the Debian
  /// package). Then creates the frames directory (InputError if it cannot), the Renderer and
  /// starts ffmpeg. `m` must outlive the recorder. Requires options.enabled().
  RunRecorder(const mjModel* m, RecorderOptions options);
  /// Without finish(): stops ffmpeg and leaves no video under the target name; PNGs already
  /// written stay.
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  /// Call after every tick with the state at `sim_time`: renders when sim_time has reached the
  /// next 1/fps boundary (see the file comment). Returns the number of frames emitted (0 when
  /// none was due). Throws std::runtime_error if a PNG cannot be written or ffmpeg died,
  /// std::logic_error after finish() or from another thread.
  /// `ghosts` (optional): target ghosts drawn in the frame (ghosts.hpp); compute them only when
  /// due() says a frame is due.
  int on_tick(const mjData* d, double sim_time, const OverlayInfo& info = {},
              const std::vector<Ghost>* ghosts = nullptr);
  /// Convenience: on_tick(world.data(), world.time(), info, ghosts).
  int on_tick(const sim::World& world, const OverlayInfo& info = {},
              const std::vector<Ghost>* ghosts = nullptr);
  /// Whether on_tick at `sim_time` would render a frame (cheap: to skip computing its inputs).
  [[nodiscard]] bool due(double sim_time) const;
  /// Closes the video(s) (renamed into place on success; std::runtime_error with ffmpeg's
  /// output otherwise) and reports what was written. Idempotent: later calls return the same.
  RecordingSummary finish();

  [[nodiscard]] const RecorderOptions& options() const { return opt_; }
  [[nodiscard]] const std::vector<std::string>& cameras() const { return cameras_; }
  [[nodiscard]] long frames() const { return frames_; }
  /// The sim time of the next frame boundary: start_time + frames() / fps.
  [[nodiscard]] double next_frame_time() const;

 private:
  void emit(const mjData* d, double sim_time, const OverlayInfo& info, int repeat,
            const std::vector<Ghost>* ghosts);

  const mjModel* m_;
  RecorderOptions opt_;
  std::vector<std::string> cameras_;
  std::vector<std::string> frame_dirs_;  ///< per camera, "" when no PNGs
  std::unique_ptr<Renderer> renderer_;
  std::vector<std::unique_ptr<VideoWriter>> videos_;  ///< per camera, empty when no video
  long frames_ = 0;
  long renders_ = 0;
  long next_k_ = 0;  ///< index of the next boundary start_time + k/fps
  double wall_ = 0.0;
  bool finished_ = false;
  RecordingSummary summary_;
};

}  // namespace raekit::render
