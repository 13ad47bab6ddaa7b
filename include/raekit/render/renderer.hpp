#pragma once
/// Off-screen rendering of a MuJoCo scene with OSMesa (software GL, no display needed).
///
/// Threading: an OpenGL context belongs to the thread that created it. A Renderer (and its
/// GlContext) must be constructed, used and destroyed on one thread; render() throws
/// std::logic_error when called from any other thread. Several Renderers may live on the same
/// thread (each render() makes its own context current first). To render from a worker thread,
/// construct the Renderer on that worker.
///
/// Usage from one thread:
///
///   auto model = raekit::sim::load_mjcf_file("scenes/cell.xml");
///   auto data = raekit::sim::make_data(model.get());
///   raekit::render::RenderOptions opt;          // 640x480 by default
///   opt.width = 1280; opt.height = 720;         // must fit <visual><global offwidth offheight>
///   raekit::render::Renderer renderer(model.get(), opt);
///   raekit::render::Overlay ov;
///   ov.top_left = {{"time", "12.50 s"}};
///   raekit::render::Image img = renderer.render(data.get(), "free:overview", &ov);
///   raekit::render::write_png("frame.png", img);
///
/// Rendering never changes results: render() reads mjData only (mjv_updateScene needs a
/// non-const pointer; the scratch stack and the warning counters it may touch are restored).
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "raekit/render/image.hpp"

namespace raekit::render {

/// An OSMesa RGBA context (24-bit depth, 8-bit stencil) with its own colour buffer of
/// width x height. Not copyable or movable (MuJoCo keeps pointers into the current context).
class GlContext {
 public:
  /// Create the context and make it current on the calling thread. Throws std::runtime_error
  /// if OSMesa cannot create or bind it; std::invalid_argument for a non-positive size.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Make this context current on the calling thread (throws std::logic_error on another thread
  /// than the creator, std::runtime_error if OSMesa refuses).
  void make_current();
  /// Throw std::logic_error unless called from the creating thread.
  void check_thread(const char* what) const;
  [[nodiscard]] std::thread::id owner() const { return owner_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  int width_;
  int height_;
  std::thread::id owner_;
  std::vector<unsigned char> buffer_;
  void* ctx_ = nullptr;  ///< OSMesaContext (kept opaque so users need no GL headers)
};

/// Options of a Renderer. The size must fit the model's off-screen buffer
/// (`<visual><global offwidth=".." offheight=".."/>`, MuJoCo's default 640x480).
struct RenderOptions {
  int width = 640;
  int height = 480;
  int font_scale = mjFONTSCALE_100;  ///< mjtFontScale: 50, 100, 150, 200, 250 or 300
  int max_geom = 10000;              ///< capacity of the abstract scene (mjvScene)
  bool shadows = true;
  bool reflections = true;
  bool skybox = true;
  /// Shadow map size in texels; 0 = the model's <visual><quality shadowsize> (MuJoCo: 4096).
  /// With software GL the shadow pass dominates large scenes: 1024 is ~4x cheaper.
  int shadow_size = 0;
  /// Multisamples of the off-screen buffer; -1 = the model's <visual><quality offsamples>.
  int samples = -1;
  /// Throws std::invalid_argument for a bad value (naming the option).
  void validate() const;
};

/// Text drawn over the frame with mjr_overlay: each entry is (left column, right column), one
/// line per entry; e.g. {"time", "12.5 s"}. Empty corners draw nothing.
struct Overlay {
  std::vector<std::pair<std::string, std::string>> top_left;
  std::vector<std::pair<std::string, std::string>> top_right;
  std::vector<std::pair<std::string, std::string>> bottom_left;
  std::vector<std::pair<std::string, std::string>> bottom_right;
  [[nodiscard]] bool empty() const;
};

/// A translucent copy of a model body's geoms drawn at another pose: rendering only (added to the
/// abstract scene after mjv_updateScene; the model and mjData are untouched, nothing collides).
/// Used for target ghosts (ghosts.hpp).
struct Ghost {
  int body = -1;                 ///< the model body whose geoms are drawn; -1: a small marker box
  double pos[3] = {0, 0, 0};     ///< the body frame's world position
  double mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< its world orientation (row-major)
  std::array<float, 4> rgba{0.25f, 0.6f, 1.0f, 0.4f};  ///< colour; alpha < 1: translucent
};

/// The extent of a model's visible geometry at qpos0 (planes, height fields and geoms hidden by
/// default excluded): a bounding sphere. Falls back to m->stat when there is no such geom.
struct SceneBounds {
  double center[3] = {0, 0, 0};
  double radius = 1.0;
};
[[nodiscard]] SceneBounds scene_bounds(const mjModel* m);

/// A free-camera preset: a view of the whole scene computed from scene_bounds(): lookat = the
/// centre, distance = distance_scale * the distance at which the bounding sphere just fills the
/// model's vertical field of view (<visual><global fovy>).
struct FreeCameraPreset {
  const char* name;  ///< e.g. "free:overview"
  double azimuth;    ///< degrees
  double elevation;  ///< degrees (negative looks down)
  double distance_scale;
};
/// The presets: "free:overview" (azimuth 135, elevation -35), "free:top" (straight down),
/// "free:front" (camera on -y looking along +y), "free:side" (camera on -x looking along +x).
[[nodiscard]] const std::vector<FreeCameraPreset>& free_camera_presets();

/// Split views: one camera name for several model cameras drawn side by side, left to right, in
/// equal viewports. "trays" = tray2_top + tray1_top (both kit trays seen from straight above,
/// tray 2 on the left as in the overview), offered when the model has those cameras.
struct SplitView {
  const char* name;
  std::vector<const char*> cameras;
};
[[nodiscard]] const std::vector<SplitView>& split_views();

/// Every camera name render() accepts: the model's named cameras (in id order), the split views
/// whose cameras the model has, then the free-camera presets.
[[nodiscard]] std::vector<std::string> camera_names(const mjModel* m);

/// Renders frames of one model off-screen. Owns a GlContext, an mjvScene and an mjrContext.
/// One thread only (see the file comment). The model must outlive the Renderer.
class Renderer {
 public:
  /// Throws std::invalid_argument for bad options, including a size larger than the model's
  /// `<visual><global offwidth/offheight>` (the message names the attribute to raise);
  /// std::runtime_error if the GL context cannot be created.
  Renderer(const mjModel* m, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Render the state `d` from `camera` (a model camera name or a free-camera preset, see
  /// camera_names()), with an optional text overlay. Returns options().width x height RGB,
  /// rows top-down. Throws std::invalid_argument for an unknown camera (listing the available
  /// names), std::logic_error when called from another thread than the constructor's.
  /// `ghosts` (optional) are drawn over the scene in every view (see Ghost); a frame with ghosts
  /// has no shadows (MuJoCo's shadow pass would give them one).
  [[nodiscard]] Image render(const mjData* d, const std::string& camera,
                             const Overlay* overlay = nullptr,
                             const std::vector<Ghost>* ghosts = nullptr);

  /// Bodies not drawn from now on, with every body below them (e.g. the arms, for a picture of
  /// a tray they would hide); ids outside the model are ignored. Rendering only.
  void set_hidden_bodies(const std::vector<int>& roots);

  [[nodiscard]] const RenderOptions& options() const { return options_; }
  [[nodiscard]] const mjModel* model() const { return m_; }
  /// True if the last render() ran out of scene capacity (some geoms were not drawn):
  /// raise RenderOptions::max_geom.
  [[nodiscard]] bool last_scene_full() const { return last_scene_full_; }

 private:
  void set_camera(const std::string& camera);
  /// mjv_updateScene for cam_ (mjData restored as it was), then the ghosts.
  void update_scene(mjData* d, const std::vector<Ghost>* ghosts);

  const mjModel* m_;
  RenderOptions options_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scn_{};
  mjrContext con_{};
  mjvOption opt_{};
  mjvCamera cam_{};
  SceneBounds bounds_;
  bool scene_made_ = false;
  bool context_made_ = false;
  bool last_scene_full_ = false;
  std::vector<unsigned char> flipped_;  ///< GL's bottom-up read buffer, reused between frames
  std::vector<char> hidden_;  ///< per body: not drawn (set_hidden_bodies); empty: none
};

}  // namespace raekit::render
