#include "raekit/motion/collision.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "raekit/sim/layout.hpp"
#include "raekit/sim/mujoco.hpp"

namespace raekit::motion {
namespace L = sim::layout;

// ---------------------------------------------------------------------------------------------
// Shape

Shape Shape::box(const Eigen::Vector3d& half) {
  Shape s;
  s.type_ = Type::Box;
  s.size_ = half;
  s.geom_ = std::make_shared<fcl::Boxd>(2 * half.x(), 2 * half.y(), 2 * half.z());
  return s;
}
Shape Shape::sphere(double r) {
  Shape s;
  s.type_ = Type::Sphere;
  s.size_ = {r, 0, 0};
  s.geom_ = std::make_shared<fcl::Sphered>(r);
  return s;
}
Shape Shape::cylinder(double r, double h) {
  Shape s;
  s.type_ = Type::Cylinder;
  s.size_ = {r, h, 0};
  s.geom_ = std::make_shared<fcl::Cylinderd>(r, 2 * h);
  return s;
}
Shape Shape::capsule(double r, double h) {
  Shape s;
  s.type_ = Type::Capsule;
  s.size_ = {r, h, 0};
  s.geom_ = std::make_shared<fcl::Capsuled>(r, 2 * h);
  return s;
}
Shape Shape::mesh(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& t) {
  if (v.empty() || t.empty()) throw std::invalid_argument("Shape::mesh: no vertices or triangles");
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  tris.reserve(t.size());
  for (const auto& f : t) {
    if ((f.array() < 0).any() || (f.array() >= static_cast<int>(v.size())).any())
      throw std::invalid_argument("Shape::mesh: triangle index out of range");
    tris.emplace_back(f[0], f[1], f[2]);
  }
  bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(v.size()));
  bvh->addSubModel(v, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  Shape s;
  s.type_ = Type::Mesh;
  s.geom_ = bvh;
  return s;
}

// Assimp is used only here: to load meshes that are not part of the compiled mjModel (MuJoCo
// already holds the vertices of its own mesh geoms, see shape_of_geom), e.g. the STL/DAE mesh of
// a part the gripper holds, for HeldObject or Obstacle.
Shape Shape::mesh_from_file(const std::string& path, double scale) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene) throw std::runtime_error(fmt::format("{}: {}", path, importer.GetErrorString()));
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> t;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    const int base = static_cast<int>(v.size());
    for (unsigned k = 0; k < mesh->mNumVertices; ++k) {
      const auto& p = mesh->mVertices[k];
      v.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned k = 0; k < mesh->mNumFaces; ++k) {
      const aiFace& f = mesh->mFaces[k];
      if (f.mNumIndices != 3) continue;  // points and lines
      t.emplace_back(base + static_cast<int>(f.mIndices[0]), base + static_cast<int>(f.mIndices[1]),
                     base + static_cast<int>(f.mIndices[2]));
    }
  }
  if (t.empty()) throw std::runtime_error(path + ": no triangles");
  return mesh(v, t);
}

Shape Shape::padded(double pad) const {
  if (pad == 0) return *this;
  switch (type_) {
    case Type::Box: return box(size_.array() + pad);
    case Type::Sphere: return sphere(size_.x() + pad);
    case Type::Cylinder: return cylinder(size_.x() + pad, size_.y() + pad);
    case Type::Capsule: return capsule(size_.x() + pad, size_.y());
    case Type::Mesh: return *this;
  }
  return *this;
}

Shape shape_of_geom(const mjModel* m, int g, Eigen::Isometry3d* offset) {
  const double* s = m->geom_size + 3 * g;
  if (offset) *offset = Eigen::Isometry3d::Identity();
  switch (m->geom_type[g]) {
    case mjGEOM_PLANE:
      // An infinite half-space would break distance queries: a large slab under the plane.
      if (offset) offset->translation() = Eigen::Vector3d(0, 0, -0.5);
      return Shape::box({50, 50, 0.5});
    case mjGEOM_SPHERE: return Shape::sphere(s[0]);
    case mjGEOM_CAPSULE: return Shape::capsule(s[0], s[1]);
    case mjGEOM_CYLINDER: return Shape::cylinder(s[0], s[1]);
    case mjGEOM_BOX: return Shape::box({s[0], s[1], s[2]});
    case mjGEOM_ELLIPSOID: return Shape::box({s[0], s[1], s[2]});  // conservative bound
    case mjGEOM_MESH: {
      const int id = m->geom_dataid[g];
      const int va = m->mesh_vertadr[id], vn = m->mesh_vertnum[id];
      const int fa = m->mesh_faceadr[id], fn = m->mesh_facenum[id];
      std::vector<Eigen::Vector3d> v(vn);
      for (int i = 0; i < vn; ++i)
        v[i] = Eigen::Vector3f(m->mesh_vert + 3 * (va + i)).cast<double>();
      std::vector<Eigen::Vector3i> t(fn);
      for (int i = 0; i < fn; ++i) t[i] = Eigen::Vector3i(m->mesh_face + 3 * (fa + i));
      return Shape::mesh(v, t);
    }
    default: {
      const char* n = mj_id2name(m, mjOBJ_GEOM, g);
      throw std::invalid_argument(fmt::format("collision model: geom '{}' has an unsupported type",
                                              n ? n : std::to_string(g)));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Internals

struct CollisionModel::ArmGeom {
  std::string name;
  int link = 0;  // index into ArmKinematics::body_poses
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  Shape plain, padded, self;
  bool vs_world = true;
};

struct CollisionModel::StaticObj {
  std::string name;
  std::unique_ptr<fcl::CollisionObjectd> obj;
};

struct CollisionModel::ArmData {
  ArmData(int arm, JointLimits limits) : kin(arm, std::move(limits)) {}
  ArmKinematics kin;
  std::vector<ArmGeom> geoms;
  std::vector<std::pair<int, int>> self_pairs;
};

namespace {

Eigen::Isometry3d geom_world(const mjData* d, int g) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(d->geom_xpos + 3 * g);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = d->geom_xmat[9 * g + 3 * r + c];
  return T;
}

Eigen::Isometry3d local_pose(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pos);
  T.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return T;
}

std::string geom_label(const mjModel* m, int g) {
  if (const char* n = mj_id2name(m, mjOBJ_GEOM, g); n && *n) return n;
  const char* b = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return fmt::format("{}/geom#{}", b ? b : "world", g);
}

bool is_visual(const mjModel* m, int g) {
  return m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0;
}

bool in_subtree(const mjModel* m, int b, int root) {
  for (; b > 0; b = m->body_parentid[b])
    if (b == root) return true;
  return root == 0;
}

using Obj = fcl::CollisionObjectd;

const std::string& name_of(const Obj* o) { return *static_cast<const std::string*>(o->getUserData()); }

std::unique_ptr<Obj> make_obj(const Shape& s, const Eigen::Isometry3d& T, const std::string* name) {
  auto o = std::make_unique<Obj>(s.geometry(), T);
  o->setUserData(const_cast<std::string*>(name));
  return o;
}

struct CollideData {
  CollisionReport* report;
};
bool collide_cb(Obj* a, Obj* b, void* p) {
  auto* cd = static_cast<CollideData*>(p);
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  if (fcl::collide(a, b, req, res) > 0) {
    cd->report->collision = true;
    cd->report->first = name_of(a);
    cd->report->second = name_of(b);
    return true;
  }
  return false;
}
bool pair_collides(Obj* a, Obj* b, CollisionReport& r) {
  if (!a->getAABB().overlap(b->getAABB())) return false;
  CollideData cd{&r};
  return collide_cb(a, b, &cd);
}

bool distance_cb(Obj* a, Obj* b, void* p, double& dist) {
  auto* best = static_cast<double*>(p);
  fcl::DistanceRequestd req;
  fcl::DistanceResultd res;
  const double d = fcl::distance(a, b, req, res);
  *best = std::min(*best, d);
  dist = *best;
  return *best <= 0;
}
double pair_distance(Obj* a, Obj* b) {
  double best = std::numeric_limits<double>::infinity(), dist = best;
  distance_cb(a, b, &best, dist);
  return best;
}

}  // namespace

void CollisionOptions::validate() const {
  if (!(padding >= 0) || !(self_padding >= 0))
    throw std::invalid_argument("CollisionOptions: padding must be >= 0");
  if (self_collision_samples < 0)
    throw std::invalid_argument("CollisionOptions: self_collision_samples must be >= 0");
}

CollisionModel::CollisionModel(const mjModel* m, const mjData* d, CollisionOptions options)
    : options_(std::move(options)) {
  options_.validate();
  sim::DataPtr own;
  if (!d) {
    own = sim::make_data(m);
    mj_kinematics(m, own.get());
    d = own.get();
  }
  // Arms present in the model.
  std::vector<int> arm_root(L::kNumArms, -1);
  arms_.resize(L::kNumArms);
  for (int a = 0; a < L::kNumArms; ++a)
    arm_root[a] = mj_name2id(m, mjOBJ_BODY, (L::arm_name(a) + "_base").c_str());
  std::vector<int> static_roots;
  for (const auto& n : options_.static_bodies) {
    const int b = mj_name2id(m, mjOBJ_BODY, n.c_str());
    if (b < 0) throw std::invalid_argument("CollisionOptions: no body named '" + n + "'");
    static_roots.push_back(b);
  }
  auto arm_of_body = [&](int b) {
    for (int a = 0; a < L::kNumArms; ++a)
      if (arm_root[a] >= 0 && in_subtree(m, b, arm_root[a])) return a;
    return -1;
  };

  // Static world.
  manager_ = std::make_shared<fcl::DynamicAABBTreeCollisionManagerd>();
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (arm_of_body(b) >= 0) continue;
    if (!options_.include_visual_geoms && is_visual(m, g)) continue;
    const bool welded = m->body_weldid[b] == 0;
    const bool listed = std::any_of(static_roots.begin(), static_roots.end(),
                                    [&](int r) { return in_subtree(m, b, r); });
    if (!welded && !listed) continue;
    Eigen::Isometry3d off;
    const Shape s = shape_of_geom(m, g, &off);
    auto so = std::make_shared<StaticObj>();
    so->name = geom_label(m, g);
    so->obj = make_obj(s, geom_world(d, g) * off, &so->name);
    statics_.push_back(so);
  }
  std::vector<Obj*> objs;
  for (auto& s : statics_) objs.push_back(s->obj.get());
  manager_->registerObjects(objs);
  manager_->setup();

  // Arms.
  for (int a = 0; a < L::kNumArms; ++a) {
    if (arm_root[a] < 0) continue;
    const std::string an = L::arm_name(a);
    auto ad = std::make_shared<ArmData>(a, joint_limits_from_model(m, a));
    std::vector<std::string> kin_bodies = {an + "_base"};
    for (int k = 1; k <= 6; ++k) kin_bodies.push_back(fmt::format("{}_link{}", an, k));
    kin_bodies.push_back(an + "_flange");
    // body -> (kinematic index, pose in that kinematic body's frame)
    std::vector<std::pair<int, Eigen::Isometry3d>> where(m->nbody, {-1, Eigen::Isometry3d::Identity()});
    for (int b = 0; b < m->nbody; ++b) {
      if (arm_of_body(b) != a) continue;
      const char* bn = mj_id2name(m, mjOBJ_BODY, b);
      const auto it = std::find(kin_bodies.begin(), kin_bodies.end(), bn ? bn : "");
      if (it != kin_bodies.end()) {
        where[b].first = static_cast<int>(it - kin_bodies.begin());
      } else {
        const int p = m->body_parentid[b];  // parents come first in MuJoCo's body order
        if (where[p].first < 0 || m->body_jntnum[b] > 0)
          throw std::invalid_argument(
              fmt::format("collision model: arm body '{}' is not rigidly attached to a link", bn));
        where[b] = {where[p].first,
                    where[p].second * local_pose(m->body_pos + 3 * b, m->body_quat + 4 * b)};
      }
    }
    for (int g = 0; g < m->ngeom; ++g) {
      const int b = m->geom_bodyid[g];
      if (arm_of_body(b) != a || where[b].first < 0) continue;
      if (!options_.arm_visual_geoms && is_visual(m, g)) continue;
      if (m->geom_rbound[g] < options_.arm_min_geom_radius) continue;
      ArmGeom ag;
      ag.name = geom_label(m, g);
      ag.link = where[b].first;
      Eigen::Isometry3d off;
      ag.plain = shape_of_geom(m, g, &off);
      ag.local = where[b].second * local_pose(m->geom_pos + 3 * g, m->geom_quat + 4 * g) * off;
      ag.padded = ag.plain.padded(options_.padding);
      ag.self = ag.plain.padded(options_.self_padding);
      for (const auto& suffix : options_.world_ignored_arm_bodies)
        if (ag.link == static_cast<int>(std::find(kin_bodies.begin(), kin_bodies.end(),
                                                  an + "_" + suffix) -
                                        kin_bodies.begin()))
          ag.vs_world = false;
      ad->geoms.push_back(std::move(ag));
    }
    // Self-collision pairs: non-adjacent links, minus pairs in contact in every sample.
    std::vector<std::pair<int, int>> cand;
    const int n = static_cast<int>(ad->geoms.size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (std::abs(ad->geoms[i].link - ad->geoms[j].link) > 1) cand.emplace_back(i, j);
    std::vector<int> hits(cand.size(), 0);
    std::mt19937 rng(12345);
    const auto& lim = ad->kin.limits();
    for (int s = 0; s < options_.self_collision_samples; ++s) {
      ArmConfig q;
      for (int i = 0; i < kDof; ++i)
        q[i] = std::uniform_real_distribution<double>(lim.lower[i], lim.upper[i])(rng);
      const auto poses = ad->kin.body_poses(q);
      for (std::size_t c = 0; c < cand.size(); ++c) {
        const auto& gi = ad->geoms[cand[c].first];
        const auto& gj = ad->geoms[cand[c].second];
        auto oi = make_obj(gi.self, poses[gi.link] * gi.local, &gi.name);
        auto oj = make_obj(gj.self, poses[gj.link] * gj.local, &gj.name);
        CollisionReport r;
        if (pair_collides(oi.get(), oj.get(), r)) ++hits[c];
      }
    }
    for (std::size_t c = 0; c < cand.size(); ++c)
      if (options_.self_collision_samples == 0 || hits[c] < options_.self_collision_samples)
        ad->self_pairs.push_back(cand[c]);
    arms_[a] = ad;
  }
}

JointLimits joint_limits_from_model(const mjModel* m, int arm) {
  JointLimits l = JointLimits::defaults();
  for (int j = 0; j < kDof; ++j) {
    const std::string n = L::arm_name(arm) + "_" + L::kJointSuffix[j];
    const int id = mj_name2id(m, mjOBJ_JOINT, n.c_str());
    if (id < 0) throw std::invalid_argument("model has no joint '" + n + "'");
    if (m->jnt_limited[id]) {
      l.lower[j] = m->jnt_range[2 * id];
      l.upper[j] = m->jnt_range[2 * id + 1];
    }
  }
  l.validate();
  return l;
}

bool CollisionModel::has_arm(int arm) const {
  return arm >= 0 && arm < static_cast<int>(arms_.size()) && arms_[arm];
}

const ArmKinematics& CollisionModel::kinematics(int arm) const {
  if (!has_arm(arm)) throw std::invalid_argument(fmt::format("collision model has no arm {}", arm));
  return arms_[arm]->kin;
}

std::vector<std::string> CollisionModel::static_object_names() const {
  std::vector<std::string> out;
  for (const auto& s : statics_) out.push_back(s->name);
  return out;
}

std::size_t CollisionModel::num_arm_geoms(int arm) const {
  (void)kinematics(arm);
  return arms_[arm]->geoms.size();
}

const std::vector<std::pair<int, int>>& CollisionModel::self_pairs(int arm) const {
  (void)kinematics(arm);
  return arms_[arm]->self_pairs;
}

namespace {

/// The FCL objects of one arm at one configuration (and its held part).
struct PosedArm {
  std::vector<std::unique_ptr<Obj>> links;  // padded or plain, as requested
  std::vector<int> link_index;
  std::vector<bool> vs_world;
  std::unique_ptr<Obj> held;
  std::unique_ptr<std::string> held_name;  // stable address for the object's user data
};

}  // namespace

namespace {
template <class Geoms>
PosedArm pose_arm(const ArmKinematics& kin, const Geoms& geoms, const ArmConfig& q,
                  const std::optional<HeldObject>& held, bool padded, double pad) {
  PosedArm pa;
  const auto poses = kin.body_poses(q);
  for (const auto& g : geoms) {
    pa.links.push_back(make_obj(padded ? g.padded : g.plain, poses[g.link] * g.local, &g.name));
    pa.link_index.push_back(g.link);
    pa.vs_world.push_back(g.vs_world);
  }
  if (held) {
    pa.held_name = std::make_unique<std::string>(kin.name() + "_held");
    const Eigen::Isometry3d T = poses[7] * Eigen::Translation3d(0, 0, L::kCupLength) * held->tcp_T_object;
    pa.held = make_obj(padded ? held->shape.padded(pad) : held->shape, T, pa.held_name.get());
  }
  return pa;
}
}  // namespace

CollisionReport CollisionModel::check_impl(int arm, const ArmConfig& q,
                                           const WorldCollisionState& st, bool self) const {
  const ArmData& ad = *arms_.at(arm);
  (void)kinematics(arm);
  CollisionReport rep;
  PosedArm me = pose_arm(ad.kin, ad.geoms, q, st.held, true, options_.padding);
  CollideData cd{&rep};
  // Static world.
  for (std::size_t i = 0; i < me.links.size(); ++i) {
    if (!me.vs_world[i]) continue;
    manager_->collide(me.links[i].get(), &cd, collide_cb);
    if (rep.collision) return rep;
  }
  if (me.held) {
    manager_->collide(me.held.get(), &cd, collide_cb);
    if (rep.collision) return rep;
    for (std::size_t i = 0; i < me.links.size(); ++i)
      if (me.link_index[i] <= 4 && pair_collides(me.held.get(), me.links[i].get(), rep)) return rep;
  }
  // Extra obstacles.
  for (const auto& ob : st.obstacles) {
    auto o = make_obj(ob.shape, ob.pose, &ob.name);
    for (auto& l : me.links)
      if (pair_collides(l.get(), o.get(), rep)) return rep;
    if (me.held && pair_collides(me.held.get(), o.get(), rep)) return rep;
  }
  // The other arm.
  if (st.other_arm) {
    const int other = 1 - arm;
    if (has_arm(other)) {
      const ArmData& od = *arms_[other];
      PosedArm them = pose_arm(od.kin, od.geoms, *st.other_arm, st.other_held, false, 0);
      for (auto& l : me.links) {
        for (auto& t : them.links)
          if (pair_collides(l.get(), t.get(), rep)) return rep;
        if (them.held && pair_collides(l.get(), them.held.get(), rep)) return rep;
      }
      if (me.held) {
        for (auto& t : them.links)
          if (pair_collides(me.held.get(), t.get(), rep)) return rep;
        if (them.held && pair_collides(me.held.get(), them.held.get(), rep)) return rep;
      }
    }
  }
  // Self-collision (unpadded or self-padded shapes).
  if (self && !ad.self_pairs.empty()) {
    const auto poses = ad.kin.body_poses(q);
    std::vector<std::unique_ptr<Obj>> objs;
    for (const auto& g : ad.geoms) objs.push_back(make_obj(g.self, poses[g.link] * g.local, &g.name));
    for (const auto& [i, j] : ad.self_pairs)
      if (pair_collides(objs[i].get(), objs[j].get(), rep)) return rep;
  }
  return rep;
}

bool CollisionModel::in_collision(int arm, const ArmConfig& q, const WorldCollisionState& s) const {
  return check_impl(arm, q, s, true).collision;
}

CollisionReport CollisionModel::check(int arm, const ArmConfig& q, const WorldCollisionState& s) const {
  return check_impl(arm, q, s, true);
}

double CollisionModel::distance(int arm, const ArmConfig& q, const WorldCollisionState& st) const {
  const ArmData& ad = *arms_.at(arm);
  (void)kinematics(arm);
  PosedArm me = pose_arm(ad.kin, ad.geoms, q, st.held, true, options_.padding);
  double best = std::numeric_limits<double>::infinity();
  auto mine = [&](auto&& f) {
    for (std::size_t i = 0; i < me.links.size(); ++i) f(me.links[i].get(), me.vs_world[i]);
    if (me.held) f(me.held.get(), true);
  };
  mine([&](Obj* o, bool vs_world) {
    if (vs_world) {
      double dist = best;
      manager_->distance(o, &best, distance_cb);
      (void)dist;
    }
  });
  for (const auto& ob : st.obstacles) {
    auto o = make_obj(ob.shape, ob.pose, &ob.name);
    mine([&](Obj* a, bool) { best = std::min(best, pair_distance(a, o.get())); });
  }
  if (st.other_arm && has_arm(1 - arm)) {
    const ArmData& od = *arms_[1 - arm];
    PosedArm them = pose_arm(od.kin, od.geoms, *st.other_arm, st.other_held, false, 0);
    mine([&](Obj* a, bool) {
      for (auto& t : them.links) best = std::min(best, pair_distance(a, t.get()));
      if (them.held) best = std::min(best, pair_distance(a, them.held.get()));
    });
  }
  if (best <= 0 || check_impl(arm, q, st, true).collision) return 0.0;
  return best;
}

std::vector<Obstacle> free_body_obstacles(const mjModel* m, const mjData* d,
                                          const std::string& prefix) {
  std::vector<Obstacle> out;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (m->body_jntnum[b] < 1 || m->jnt_type[m->body_jntadr[b]] != mjJNT_FREE) continue;
    if (is_visual(m, g)) continue;
    const char* bn = mj_id2name(m, mjOBJ_BODY, b);
    if (!prefix.empty() && (!bn || std::string(bn).rfind(prefix, 0) != 0)) continue;
    Eigen::Isometry3d off;
    Obstacle o{shape_of_geom(m, g, &off), geom_world(d, g) * off, geom_label(m, g)};
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace raekit::motion
