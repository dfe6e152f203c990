#include "wheelleg/sim/mujoco_load.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "wheelleg/errors.hpp"

namespace wheelleg::sim {

void MjModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void MjDataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

namespace {
// Warnings are counted in mjData; never printed (stdout carries the JSON) nor logged to a file.
void quiet_warning(const char*) {}
[[noreturn]] void fatal_error(const char* msg) {
  std::fprintf(stderr, "wheelleg: internal error: MuJoCo: %s\n", msg);
  std::fflush(stderr);
  std::_Exit(kExitInternal);
}
void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = quiet_warning;
    mju_user_error = fatal_error;
  });
}
}  // namespace

MjModelPtr load_mjcf_string(const std::string& xml) {
  install_handlers();
  // mjVFS holds 2000 file names of 1000 bytes: heap, not stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "wheelleg_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot create the in-memory model file");
  const int idx = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char err[1000] = "";
  // The XML parser keeps a global "last model"; studies simulate on two threads.
  static std::mutex parser;
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(parser);
    m = mj_loadXML(name, vfs.get(), err, sizeof err);
  }
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo rejected the generated model: ") + err);
  return MjModelPtr(m);
}

MjDataPtr make_data(const mjModel_* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw std::runtime_error("MuJoCo: cannot allocate mjData");
  return MjDataPtr(d);
}

}  // namespace wheelleg::sim
