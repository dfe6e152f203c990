#pragma once
/// @file recording.hpp
/// What a MuJoCo run looked like (issue 23): the model's solids, read from the compiled
/// mjModel (so any MJCF the exporter writes is covered, whatever robot), and the pose of every
/// moving body at each attitude sample (100 Hz, sim/simulate.hpp). The replay builders
/// (studies/replays.hpp) turn it into a 3-D replay; nothing here knows which robot it is.
///
/// Frames: MuJoCo's world (x forward, y left, z up), converted to mm; quaternions (w, x, y, z).
/// A body is "moving" when it is not welded to the world (MuJoCo's body_weldid != 0); the
/// solids of welded bodies (ground, stair slabs) are stored once in world coordinates.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace wheelleg::sim {

struct RecordedGeom {
  std::string type;                  ///< "plane", "sphere", "capsule", "ellipsoid", "cylinder", "box"
  std::string name;                  ///< MuJoCo geom name ("" when unnamed)
  std::array<double, 3> size_mm{};   ///< MuJoCo's size, lengths in mm (plane: half extents, 0 = unbounded)
  std::array<double, 3> pos_mm{};    ///< in its body's frame (moving) or the world's (static)
  std::array<double, 4> quat{{1, 0, 0, 0}};
  std::array<double, 4> rgba{{0.5, 0.5, 0.5, 1}};  ///< MuJoCo's colour
  int body = -1;                     ///< index into SimRecording::bodies, -1 = static (world)
};

/// One body's pose: position (mm) and orientation.
struct BodyPose {
  std::array<double, 3> pos_mm{};
  std::array<double, 4> quat{{1, 0, 0, 0}};
};

struct SimRecording {
  std::vector<std::string> bodies;               ///< moving bodies, MuJoCo names
  std::vector<int> body_parent;                  ///< index of the parent among `bodies`, -1 for a root
  std::vector<RecordedGeom> geoms;
  std::size_t skipped_geoms = 0;                 ///< meshes and height fields (not recorded)
  std::vector<double> time_s;                    ///< per sample
  std::vector<std::vector<BodyPose>> poses;      ///< [sample][body]
};

/// The solids and moving bodies of a model whose positions are computed (after mj_forward or
/// mj_step1). No samples yet.
SimRecording start_recording(const mjModel_* m, const mjData_* d);
/// Appends one sample: every moving body's xpos / xquat at time `time_s`.
void record_sample(SimRecording& rec, const mjModel_* m, const mjData_* d, double time_s);

}  // namespace wheelleg::sim
