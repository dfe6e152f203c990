#include "wheelleg/sim/recording.hpp"

#include <mujoco/mujoco.h>

namespace wheelleg::sim {

namespace {
constexpr double kRecordMmPerM = 1e3;

const char* geom_type_name(int type) {
  switch (type) {
    case mjGEOM_PLANE: return "plane";
    case mjGEOM_SPHERE: return "sphere";
    case mjGEOM_CAPSULE: return "capsule";
    case mjGEOM_ELLIPSOID: return "ellipsoid";
    case mjGEOM_CYLINDER: return "cylinder";
    case mjGEOM_BOX: return "box";
    default: return nullptr;  // mesh, height field: not drawn
  }
}

std::string name_of(const mjModel* m, int type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? std::string(n) : std::string();
}
}  // namespace

SimRecording start_recording(const mjModel* m, const mjData* d) {
  SimRecording rec;
  // Moving bodies, in MuJoCo's order (a parent before its children).
  std::vector<int> index(static_cast<std::size_t>(m->nbody), -1);
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_weldid[b] == 0) continue;
    index[static_cast<std::size_t>(b)] = static_cast<int>(rec.bodies.size());
    rec.bodies.push_back(name_of(m, mjOBJ_BODY, b));
    rec.body_parent.push_back(index[static_cast<std::size_t>(m->body_parentid[b])]);
  }
  for (int g = 0; g < m->ngeom; ++g) {
    const char* type = geom_type_name(m->geom_type[g]);
    if (!type) {
      ++rec.skipped_geoms;
      continue;
    }
    RecordedGeom r;
    r.type = type;
    r.name = name_of(m, mjOBJ_GEOM, g);
    for (int k = 0; k < 4; ++k) r.rgba[static_cast<std::size_t>(k)] = m->geom_rgba[4 * g + k];
    const int b = m->geom_bodyid[g];
    r.body = index[static_cast<std::size_t>(b)];
    // A plane's size is half extents (lengths) and a grid spacing; the others are lengths.
    const int lengths = m->geom_type[g] == mjGEOM_PLANE ? 2 : 3;
    for (int k = 0; k < 3; ++k) r.size_mm[static_cast<std::size_t>(k)] = k < lengths ? m->geom_size[3 * g + k] * kRecordMmPerM : 0.0;
    if (r.body >= 0) {
      for (int k = 0; k < 3; ++k) r.pos_mm[static_cast<std::size_t>(k)] = m->geom_pos[3 * g + k] * kRecordMmPerM;
      for (int k = 0; k < 4; ++k) r.quat[static_cast<std::size_t>(k)] = m->geom_quat[4 * g + k];
    } else {
      // Welded to the world: its world pose, once.
      for (int k = 0; k < 3; ++k) r.pos_mm[static_cast<std::size_t>(k)] = d->geom_xpos[3 * g + k] * kRecordMmPerM;
      mjtNum q[4];
      mju_mat2Quat(q, d->geom_xmat + 9 * g);
      for (int k = 0; k < 4; ++k) r.quat[static_cast<std::size_t>(k)] = q[k];
    }
    rec.geoms.push_back(r);
  }
  return rec;
}

void record_sample(SimRecording& rec, const mjModel* m, const mjData* d, double time_s) {
  std::vector<BodyPose> poses;
  poses.reserve(rec.bodies.size());
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_weldid[b] == 0) continue;
    BodyPose p;
    for (int k = 0; k < 3; ++k) p.pos_mm[static_cast<std::size_t>(k)] = d->xpos[3 * b + k] * kRecordMmPerM;
    for (int k = 0; k < 4; ++k) p.quat[static_cast<std::size_t>(k)] = d->xquat[4 * b + k];
    poses.push_back(p);
  }
  rec.time_s.push_back(time_s);
  rec.poses.push_back(std::move(poses));
}

}  // namespace wheelleg::sim
