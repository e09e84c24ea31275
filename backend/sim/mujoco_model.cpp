#include "backend/sim/mujoco_model.h"

#include <cstring>
#include <mutex>
#include <string>

#include "backend/sim/box_box_guard.h"
#include "station/errors.h"

namespace fc {
namespace {

// MuJoCo prints warnings through a global callback; keep the last one for error messages.
std::mutex g_warning_mutex;
std::string g_last_warning;
void OnWarning(const char* msg) {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  g_last_warning = msg;
}

}  // namespace

MjModelPtr LoadMjcfFromString(const std::string& xml,
                              const std::map<std::string, std::string>& extra_files) {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = OnWarning; });
  InstallBoxBoxGuard();
  // mjVFS is about 2 MB: heap, never stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  auto add = [&](const std::string& name, const std::string& content) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(content.size())) != 0)
      throw SimulationError("MuJoCo VFS: cannot add file " + name);
    const int i = mj_findFileVFS(vfs.get(), name.c_str());
    std::memcpy(vfs->filedata[i], content.data(), content.size());
  };
  add("cell.xml", xml);
  for (const auto& [name, content] : extra_files) add(name, content);
  char error[1000] = "";
  mjModel* m = mj_loadXML("cell.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw SimulationError(std::string("MuJoCo could not compile the cell: ") + error);
  if (error[0] != '\0') {
    mj_deleteModel(m);
    throw SimulationError(std::string("MuJoCo compiler warning (treated as an error): ") + error);
  }
  return MjModelPtr(m);
}

void DemandNoWarnings(const mjData* d, const char* where) {
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number > 0) {
      std::string last;
      {
        std::lock_guard<std::mutex> lock(g_warning_mutex);
        last = g_last_warning;
      }
      throw SimulationError(std::string(where) + ": MuJoCo warning " + std::to_string(i) +
                            " (" + last + ") at t=" + std::to_string(d->time) + " s");
    }
  }
}

}  // namespace fc
