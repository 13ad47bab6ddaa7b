#include "raekit/render/renderer.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "raekit/sim/mujoco.hpp"

namespace raekit::render {

// ---------------------------------------------------------------------------------- GlContext

GlContext::GlContext(int width, int height)
    : width_(width), height_(height), owner_(std::this_thread::get_id()) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(fmt::format("GlContext: invalid size {}x{}", width, height));
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesaCreateContextExt failed (is libosmesa6 installed?)");
  buffer_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  try {
    make_current();
  } catch (...) {
    OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
    throw;
  }
}

GlContext::~GlContext() {
  if (ctx_) {
    if (OSMesaGetCurrentContext() == static_cast<OSMesaContext>(ctx_))
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
  }
}

void GlContext::check_thread(const char* what) const {
  if (std::this_thread::get_id() != owner_)
    throw std::logic_error(fmt::format(
        "{}: called from another thread than the one that created the GL context (a GL "
        "context belongs to its creating thread; create one Renderer per thread)",
        what));
}

void GlContext::make_current() {
  check_thread("GlContext::make_current");
  auto* ctx = static_cast<OSMesaContext>(ctx_);
  if (OSMesaGetCurrentContext() == ctx) return;
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

// ------------------------------------------------------------------------------ options, names

void RenderOptions::validate() const {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(
        fmt::format("render options: width and height must be positive, got {}x{}", width,
                    height));
  static constexpr std::array<int, 6> kScales{50, 100, 150, 200, 250, 300};
  if (std::find(kScales.begin(), kScales.end(), font_scale) == kScales.end())
    throw std::invalid_argument(fmt::format(
        "render options: font_scale must be one of 50, 100, 150, 200, 250, 300, got {}",
        font_scale));
  if (shadow_size < 0 || shadow_size > 16384)
    throw std::invalid_argument(fmt::format(
        "render options: shadow_size must be 0 (model's) or 1..16384, got {}", shadow_size));
  if (samples < -1 || samples > 16)
    throw std::invalid_argument(fmt::format(
        "render options: samples must be -1 (model's) or 0..16, got {}", samples));
  if (max_geom <= 0)
    throw std::invalid_argument(
        fmt::format("render options: max_geom must be positive, got {}", max_geom));
}

bool Overlay::empty() const {
  return top_left.empty() && top_right.empty() && bottom_left.empty() && bottom_right.empty();
}

const std::vector<FreeCameraPreset>& free_camera_presets() {
  static const std::vector<FreeCameraPreset> presets{
      {"free:overview", 135.0, -35.0, 1.0},
      {"free:top", 90.0, -89.0, 1.0},
      {"free:front", 90.0, -20.0, 1.0},
      {"free:side", 0.0, -20.0, 1.0},
  };
  return presets;
}

const std::vector<SplitView>& split_views() {
  static const std::vector<SplitView> views{{"trays", {"tray2_top", "tray1_top"}}};
  return views;
}

namespace {

/// The split view named `camera` whose cameras `m` has, or nullptr.
const SplitView* find_split(const mjModel* m, const std::string& camera) {
  for (const auto& v : split_views()) {
    if (camera != v.name) continue;
    for (const char* c : v.cameras)
      if (mj_name2id(m, mjOBJ_CAMERA, c) < 0) return nullptr;
    return &v;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> camera_names(const mjModel* m) {
  std::vector<std::string> names;
  for (int i = 0; i < m->ncam; ++i) {
    const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
    if (n && *n) names.emplace_back(n);
  }
  for (const auto& v : split_views())
    if (find_split(m, v.name)) names.emplace_back(v.name);
  for (const auto& p : free_camera_presets()) names.emplace_back(p.name);
  return names;
}

SceneBounds scene_bounds(const mjModel* m) {
  SceneBounds b;
  for (int i = 0; i < 3; ++i) b.center[i] = m->stat.center[i];
  b.radius = 0.5 * m->stat.extent;
  // Geom positions at qpos0 (forward kinematics on a scratch mjData).
  raekit::sim::DataPtr d(mj_makeData(m));
  if (!d) return b;
  mj_kinematics(m, d.get());
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  bool any = false;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) continue;
    if (m->geom_group[g] < 0 || m->geom_group[g] > 2) continue;  // hidden by default
    if (m->geom_rgba[4 * g + 3] <= 0.0f) continue;
    const double r = m->geom_rbound[g];
    if (!(r > 0.0) || r > 1e6) continue;
    // Half extents of the world-aligned box around the geom (tight for boxes: a long belt
    // must not count as a sphere of its length).
    const mjtNum* R = d->geom_xmat + 9 * g;  // row-major, columns are the geom's axes
    const mjtNum* sz = m->geom_size + 3 * g;
    double e[3];
    for (int k = 0; k < 3; ++k) {
      const double ax = std::abs(R[3 * k + 2]);  // |component k of the geom's z axis|
      switch (m->geom_type[g]) {
        case mjGEOM_BOX:
        case mjGEOM_ELLIPSOID:
          e[k] = std::abs(R[3 * k]) * sz[0] + std::abs(R[3 * k + 1]) * sz[1] + ax * sz[2];
          break;
        case mjGEOM_SPHERE: e[k] = sz[0]; break;
        case mjGEOM_CAPSULE: e[k] = ax * sz[1] + sz[0]; break;
        case mjGEOM_CYLINDER:
          e[k] = ax * sz[1] + sz[0] * std::sqrt(std::max(0.0, 1.0 - ax * ax));
          break;
        default: e[k] = r;  // meshes etc.: the bounding sphere
      }
      e[k] = std::min(e[k], r);
    }
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], d->geom_xpos[3 * g + k] - e[k]);
      hi[k] = std::max(hi[k], d->geom_xpos[3 * g + k] + e[k]);
    }
    any = true;
  }
  if (!any) return b;
  double r2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    b.center[k] = 0.5 * (lo[k] + hi[k]);
    r2 += 0.25 * (hi[k] - lo[k]) * (hi[k] - lo[k]);
  }
  b.radius = std::max(std::sqrt(r2), 1e-3);
  return b;
}

// ----------------------------------------------------------------------------------- Renderer

Renderer::Renderer(const mjModel* m, RenderOptions options) : m_(m), options_(options) {
  if (!m) throw std::invalid_argument("Renderer: null model");
  options_.validate();
  const int offw = m->vis.global.offwidth;
  const int offh = m->vis.global.offheight;
  if (options_.width > offw || options_.height > offh)
    throw std::invalid_argument(fmt::format(
        "render size {}x{} exceeds the model's off-screen buffer {}x{}: raise "
        "<visual><global offwidth=\"{}\" offheight=\"{}\"/> in the MJCF (or render smaller)",
        options_.width, options_.height, offw, offh, std::max(offw, options_.width),
        std::max(offh, options_.height)));
  sim::install_mujoco_handlers();  // MuJoCo errors throw instead of exiting
  bounds_ = scene_bounds(m);
  gl_ = std::make_unique<GlContext>(offw, offh);
  try {
    mjv_defaultOption(&opt_);
    mjv_defaultCamera(&cam_);
    mjv_defaultScene(&scn_);
    mjv_makeScene(m, &scn_, options_.max_geom);
    scene_made_ = true;
    scn_.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
    scn_.flags[mjRND_REFLECTION] = options_.reflections ? 1 : 0;
    scn_.flags[mjRND_SKYBOX] = options_.skybox ? 1 : 0;
    mjr_defaultContext(&con_);
    // mjr_makeContext only reads the model: a shallow copy (sharing every array) carries the
    // quality overrides without touching the shared model.
    mjModel tuned;
    std::memcpy(&tuned, m, sizeof(mjModel));
    if (options_.shadow_size > 0) tuned.vis.quality.shadowsize = options_.shadow_size;
    if (options_.samples >= 0) tuned.vis.quality.offsamples = options_.samples;
    mjr_makeContext(&tuned, &con_, options_.font_scale);
    context_made_ = true;
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    if (con_.currentBuffer != mjFB_OFFSCREEN)
      throw std::runtime_error("Renderer: the GL context has no off-screen framebuffer");
  } catch (...) {
    if (context_made_) mjr_freeContext(&con_);
    if (scene_made_) mjv_freeScene(&scn_);
    throw;
  }
  flipped_.resize(static_cast<size_t>(options_.width) * static_cast<size_t>(options_.height) * 3);
}

Renderer::~Renderer() {
  // mjr_freeContext deletes GL objects: the context must be current, i.e. this must run on the
  // creating thread. Elsewhere the GL objects are left to OSMesaDestroyContext.
  bool current = false;
  try {
    gl_->make_current();
    current = true;
  } catch (...) {
  }
  if (context_made_ && current) mjr_freeContext(&con_);
  if (scene_made_) mjv_freeScene(&scn_);
}

void Renderer::set_camera(const std::string& camera) {
  mjv_defaultCamera(&cam_);
  if (camera.rfind("free:", 0) == 0) {
    for (const auto& p : free_camera_presets()) {
      if (camera == p.name) {
        cam_.type = mjCAMERA_FREE;
        // Fit the bounding sphere in the vertical field of view.
        const double half_fovy = 0.5 * m_->vis.global.fovy * mjPI / 180.0;
        for (int i = 0; i < 3; ++i) cam_.lookat[i] = bounds_.center[i];
        cam_.distance = p.distance_scale * bounds_.radius / std::sin(half_fovy);
        cam_.azimuth = p.azimuth;
        cam_.elevation = p.elevation;
        return;
      }
    }
  } else {
    const int id = mj_name2id(m_, mjOBJ_CAMERA, camera.c_str());
    if (id >= 0) {
      cam_.type = mjCAMERA_FIXED;
      cam_.fixedcamid = id;
      return;
    }
  }
  throw std::invalid_argument(fmt::format("unknown camera '{}'; available: {}", camera,
                                          fmt::join(camera_names(m_), ", ")));
}

namespace {

std::pair<std::string, std::string> join_columns(
    const std::vector<std::pair<std::string, std::string>>& lines) {
  std::string left, right;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i) {
      left += '\n';
      right += '\n';
    }
    left += lines[i].first;
    right += lines[i].second;
  }
  return {left, right};
}

}  // namespace

void Renderer::set_hidden_bodies(const std::vector<int>& roots) {
  hidden_.assign(static_cast<std::size_t>(m_->nbody), 0);
  bool any = false;
  for (int b : roots)
    if (b > 0 && b < m_->nbody) hidden_[static_cast<std::size_t>(b)] = any = true;
  // Bodies come after their parents: one pass marks every descendant.
  for (int b = 1; b < m_->nbody; ++b)
    if (hidden_[static_cast<std::size_t>(m_->body_parentid[b])]) hidden_[static_cast<std::size_t>(b)] = 1;
  if (!any) hidden_.clear();
}

void Renderer::update_scene(mjData* dd, const std::vector<Ghost>* ghosts) {
  // mjv_updateScene takes mjData* but only reads the state; it may use the scratch stack and
  // raise the VGEOMFULL warning. Restore those so rendering leaves mjData exactly as it was.
  const int pstack = dd->pstack;
  const int maxuse_stack = dd->maxuse_stack;
  std::array<mjWarningStat, mjNWARNING> warnings;
  std::memcpy(warnings.data(), dd->warning, sizeof(dd->warning));
  mjv_updateScene(m_, dd, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  last_scene_full_ = last_scene_full_ || scn_.ngeom >= scn_.maxgeom ||
                     dd->warning[mjWARN_VGEOMFULL].number != warnings[mjWARN_VGEOMFULL].number;
  dd->pstack = pstack;
  dd->maxuse_stack = maxuse_stack;
  std::memcpy(dd->warning, warnings.data(), sizeof(dd->warning));
  if (!hidden_.empty()) {  // drop the hidden bodies' geoms, keeping the order of the others
    int kept = 0;
    for (int i = 0; i < scn_.ngeom; ++i) {
      const mjvGeom& g = scn_.geoms[i];
      int body = -1;
      if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < m_->ngeom)
        body = m_->geom_bodyid[g.objid];
      else if (g.objtype == mjOBJ_SITE && g.objid >= 0 && g.objid < m_->nsite)
        body = m_->site_bodyid[g.objid];
      if (body >= 0 && hidden_[static_cast<std::size_t>(body)]) continue;
      scn_.geoms[kept++] = g;
    }
    scn_.ngeom = kept;
  }
  if (!ghosts) return;

  // Ghosts: decor geoms in the abstract scene only (never in the model, nothing collides).
  for (const Ghost& g : *ghosts) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(g.mat);
    const Eigen::Map<const Eigen::Vector3d> p(g.pos);
    auto add = [&](int type, const mjtNum size[3], const Eigen::Vector3d& pos,
                   const Eigen::Matrix3d& rot) {
      if (scn_.ngeom >= scn_.maxgeom) {
        last_scene_full_ = true;
        return;
      }
      mjvGeom* vg = scn_.geoms + scn_.ngeom++;
      const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rm = rot;
      mjv_initGeom(vg, type, size, pos.data(), rm.data(), g.rgba.data());
      vg->category = mjCAT_DECOR;
      vg->emission = 0.15f;
      vg->transparent = g.rgba[3] < 1.0f ? 1 : 0;
    };
    if (g.body < 0 || g.body >= m_->nbody) {
      const mjtNum size[3] = {0.03, 0.03, 0.01};
      add(mjGEOM_BOX, size, p + Eigen::Vector3d(0, 0, 0.01), R);
      continue;
    }
    for (int k = 0; k < m_->body_geomnum[g.body]; ++k) {
      const int geom = m_->body_geomadr[g.body] + k;
      if (m_->geom_type[geom] == mjGEOM_MESH || m_->geom_type[geom] == mjGEOM_HFIELD ||
          m_->geom_type[geom] == mjGEOM_PLANE)
        continue;
      // A ghost is 4 % larger than its part, so that a part lying exactly there stays visible
      // through it and the ghost's rim shows around it.
      mjtNum size[3];
      for (int i = 0; i < 3; ++i) size[i] = 1.04 * m_->geom_size[3 * geom + i];
      const mjtNum* q = m_->geom_quat + 4 * geom;
      const Eigen::Quaterniond gq(q[0], q[1], q[2], q[3]);
      const Eigen::Vector3d gp(m_->geom_pos[3 * geom], m_->geom_pos[3 * geom + 1],
                               m_->geom_pos[3 * geom + 2]);
      add(m_->geom_type[geom], size, p + R * gp, R * gq.toRotationMatrix());
    }
  }
}

Image Renderer::render(const mjData* d, const std::string& camera, const Overlay* overlay,
                       const std::vector<Ghost>* ghosts) {
  gl_->check_thread("Renderer::render");
  if (!d) throw std::invalid_argument("Renderer::render: null mjData");
  const SplitView* split = find_split(m_, camera);
  if (!split) set_camera(camera);  // throws for an unknown name before any GL work
  gl_->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  auto* dd = const_cast<mjData*>(d);
  last_scene_full_ = false;
  // MuJoCo's shadow pass draws every geom of the scene, translucent ones included: a ghost would
  // cast a shadow as if a part were there. With ghosts, no shadows.
  const bool with_ghosts = ghosts && !ghosts->empty();
  scn_.flags[mjRND_SHADOW] = options_.shadows && !with_ghosts ? 1 : 0;

  const mjrRect viewport{0, 0, options_.width, options_.height};
  if (split) {
    // Equal viewports left to right; the last one takes the rounding remainder.
    const int n = static_cast<int>(split->cameras.size());
    const int w = options_.width / n;
    for (int i = 0; i < n; ++i) {
      set_camera(split->cameras[static_cast<std::size_t>(i)]);
      update_scene(dd, ghosts);
      const mjrRect vp{i * w, 0, i == n - 1 ? options_.width - i * w : w, options_.height};
      mjr_render(vp, &scn_, &con_);
    }
    // A thin dark line between the views.
    for (int i = 1; i < n; ++i) {
      const mjrRect line{i * w - 1, 0, 2, options_.height};
      mjr_rectangle(line, 0.1f, 0.1f, 0.1f, 1.0f);
    }
  } else {
    update_scene(dd, ghosts);
    mjr_render(viewport, &scn_, &con_);
  }
  if (overlay) {
    const std::array<std::pair<int, const std::vector<std::pair<std::string, std::string>>*>, 4>
        corners{{{mjGRID_TOPLEFT, &overlay->top_left},
                 {mjGRID_TOPRIGHT, &overlay->top_right},
                 {mjGRID_BOTTOMLEFT, &overlay->bottom_left},
                 {mjGRID_BOTTOMRIGHT, &overlay->bottom_right}}};
    for (const auto& [grid, lines] : corners) {
      if (lines->empty()) continue;
      const auto [left, right] = join_columns(*lines);
      mjr_overlay(mjFONT_NORMAL, grid, viewport, left.c_str(), right.c_str(), &con_);
    }
  }
  mjr_readPixels(flipped_.data(), nullptr, viewport, &con_);

  Image img;
  img.width = options_.width;
  img.height = options_.height;
  img.rgb.resize(flipped_.size());
  const size_t row = static_cast<size_t>(options_.width) * 3;
  for (int y = 0; y < options_.height; ++y)
    std::memcpy(img.rgb.data() + static_cast<size_t>(y) * row,
                flipped_.data() + static_cast<size_t>(options_.height - 1 - y) * row, row);
  return img;
}

}  // namespace raekit::render
