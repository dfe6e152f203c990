#pragma once
/// @file mujoco_load.hpp
/// Owning handles for MuJoCo models and data, and loading an MJCF document from a string
/// (through MuJoCo's in-memory virtual file system; nothing touches the disk). MuJoCo's types
/// are only forward-declared here; include <mujoco/mujoco.h> to use them.
#include <memory>
#include <string>
#include <utility>
#include <vector>

struct mjModel_;
struct mjData_;

namespace wheelleg::sim {

struct MjModelDeleter {
  void operator()(mjModel_* m) const;
};
struct MjDataDeleter {
  void operator()(mjData_* d) const;
};
using MjModelPtr = std::unique_ptr<mjModel_, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData_, MjDataDeleter>;

/// Compiles an MJCF document. Throws std::runtime_error with MuJoCo's message when it is
/// rejected. Installs, once, MuJoCo warning/error handlers that never print to stdout: warnings
/// are counted in mjData (d->warning), a fatal MuJoCo error prints to stderr and exits 1.
/// Thread-safe: parsing is serialised (MuJoCo's XML parser keeps a global last model);
/// models and data of different runs are independent.
MjModelPtr load_mjcf_string(const std::string& xml);
/// The same with further in-memory files the document names (name, bytes), e.g. a
/// heightfield's elevations.
MjModelPtr load_mjcf_string(const std::string& xml, const std::vector<std::pair<std::string, std::string>>& files);

/// Fresh simulation data for `m` (MuJoCo's defaults: qpos0, zero velocities).
MjDataPtr make_data(const mjModel_* m);

}  // namespace wheelleg::sim
