#pragma once
/// RAII for MuJoCo's C handles, our error handler, and compiling MJCF from a string via the VFS.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace raekit::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
/// The one compiled model, shared read-only by every simulation (and rollout).
using ModelPtr = std::shared_ptr<const mjModel>;
/// One simulation state per simulation.
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Thrown for MuJoCo errors (model compile errors, mju_error): never lets MuJoCo exit the process.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Install our mju_user_error / mju_user_warning handlers (idempotent, thread-safe): errors throw
/// MujocoError instead of exiting, warnings go to spdlog.
void install_mujoco_handlers();

/// Compile MJCF text (with `assets`: extra VFS files, name -> content, e.g. meshes or includes).
/// `name` is the virtual file name used in messages. Throws MujocoError with MuJoCo's message.
[[nodiscard]] ModelPtr compile_mjcf(const std::string& xml, const std::string& name = "model.xml");
/// Compile an MJCF file from disk.
[[nodiscard]] ModelPtr load_mjcf_file(const std::string& path);
/// A fresh mjData for `m`, after mj_resetData and mj_forward.
[[nodiscard]] DataPtr make_data(const mjModel* m);
/// A copy of `src` (mj_copyData) for rollouts.
[[nodiscard]] DataPtr copy_data(const mjModel* m, const mjData* src);

/// Name -> id helpers that throw std::out_of_range naming what is missing.
[[nodiscard]] int id_of(const mjModel* m, mjtObj type, const std::string& name);

/// MuJoCo warnings raised since the last call (d->warning counters), as readable text; "" if none.
/// Resets the counters it reports, so each warning is reported once.
[[nodiscard]] std::string take_warnings(mjData* d);

}  // namespace raekit::sim
