#include "raekit/sim/mujoco.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <cstring>
#include <fmt/format.h>
#include <mutex>
#include <stdexcept>

namespace raekit::sim {
namespace {

void throw_error(const char* msg) { throw MujocoError(std::string("MuJoCo: ") + msg); }
void log_warning(const char* msg) { spdlog::warn("MuJoCo: {}", msg); }

const char* warning_name(int i) {
  switch (i) {
    case mjWARN_INERTIA: return "inertia matrix too close to singular";
    case mjWARN_CONTACTFULL: return "contact buffer full (raise <size nconmax>)";
    case mjWARN_CNSTRFULL: return "constraint buffer full (raise <size njmax>)";
    case mjWARN_VGEOMFULL: return "visual geom buffer full";
    case mjWARN_BADQPOS: return "bad qpos (NaN/inf): simulation unstable";
    case mjWARN_BADQVEL: return "bad qvel (NaN/inf): simulation unstable";
    case mjWARN_BADQACC: return "bad qacc (NaN/inf): simulation unstable";
    case mjWARN_BADCTRL: return "bad ctrl (NaN/inf)";
    default: return "unknown warning";
  }
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_error;
    mju_user_warning = log_warning;
  });
}

ModelPtr compile_mjcf(const std::string& xml, const std::string& name) {
  install_mujoco_handlers();
  // A VFS is large (fixed arrays): keep it on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0)
    throw MujocoError("MuJoCo VFS: cannot create " + name);
  const int idx = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  std::array<char, 1024> err{};
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(name.c_str(), vfs.get(), err.data(), static_cast<int>(err.size()));
  } catch (...) {
    mj_deleteVFS(vfs.get());
    throw;
  }
  mj_deleteVFS(vfs.get());
  if (!m) throw MujocoError(fmt::format("{}: {}", name, err.data()));
  return ModelPtr(m, ModelDeleter{});
}

ModelPtr load_mjcf_file(const std::string& path) {
  install_mujoco_handlers();
  std::array<char, 1024> err{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  if (!m) throw MujocoError(fmt::format("{}: {}", path, err.data()));
  return ModelPtr(m, ModelDeleter{});
}

DataPtr make_data(const mjModel* m) {
  install_mujoco_handlers();
  DataPtr d(mj_makeData(m));
  if (!d) throw MujocoError("MuJoCo: mj_makeData failed (out of memory?)");
  mj_forward(m, d.get());
  return d;
}

DataPtr copy_data(const mjModel* m, const mjData* src) {
  DataPtr d(mj_makeData(m));
  if (!d) throw MujocoError("MuJoCo: mj_makeData failed (out of memory?)");
  mj_copyData(d.get(), m, src);
  return d;
}

int id_of(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw std::out_of_range(fmt::format("model has no {} named '{}'", mju_type2Str(type), name));
  return id;
}

std::string take_warnings(mjData* d) {
  std::string out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) {
      if (!out.empty()) out += "; ";
      out += fmt::format("{} (x{}, info {})", warning_name(i), d->warning[i].number,
                         d->warning[i].lastinfo);
      d->warning[i].number = 0;
    }
  }
  return out;
}

}  // namespace raekit::sim
