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

MjModelPtr load_mjcf_string(const std::string& xml) { return load_mjcf_string(xml, {}); }

MjModelPtr load_mjcf_string(const std::string& xml, const std::vector<std::pair<std::string, std::string>>& files) {
  install_handlers();
  // mjVFS holds 2000 file names of 1000 bytes: heap, not stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  struct Cleanup {
    mjVFS* v;
    ~Cleanup() { mj_deleteVFS(v); }
  } cleanup{vfs.get()};
  auto add = [&](const std::string& name, const std::string& bytes) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(bytes.size())) != 0)
      throw std::runtime_error("MuJoCo: cannot create the in-memory file " + name);
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], bytes.data(), bytes.size());
  };
  const char* name = "wheelleg_model.xml";
  add(name, xml);
  for (const auto& [file, bytes] : files) add(file, bytes);
  char err[1000] = "";
  // The XML parser keeps a global "last model"; studies simulate on two threads.
  static std::mutex parser;
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(parser);
    m = mj_loadXML(name, vfs.get(), err, sizeof err);
  }
  if (!m) throw std::runtime_error(std::string("MuJoCo rejected the generated model: ") + err);
  return MjModelPtr(m);
}

MjDataPtr make_data(const mjModel_* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw std::runtime_error("MuJoCo: cannot allocate mjData");
  return MjDataPtr(d);
}

}  // namespace wheelleg::sim
