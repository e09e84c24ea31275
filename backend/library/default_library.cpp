#include "backend/library/default_library.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "station/errors.h"
#include "station/station.h"

namespace fc {

namespace fs = std::filesystem;

std::string UserDataDir(const std::string& option) {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return (fs::path(xdg) / "forcecell").string();
  const char* home = std::getenv("HOME");
  if (!home || !*home)
    throw InputError("", 0, "HOME", "neither XDG_DATA_HOME nor HOME is set: pass " + option);
  return (fs::path(home) / ".local" / "share" / "forcecell").string();
}

std::string DefaultLibraryPath() {
  return (fs::path(UserDataDir("--library PATH")) / "library.db").string();
}

std::string DefaultBundlePath() { return ResolvePath("resource:library/default.xml", ""); }

SkillLibrary OpenLibrary(const std::string& requested) {
  const std::string path = requested.empty() ? DefaultLibraryPath() : requested;
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty()) fs::create_directories(dir);
  if (fs::exists(path)) return SkillLibrary(path);
  // Seeded in a file of its own and linked into place when complete: processes opening a new
  // library at once (runs in parallel on a fresh machine) see either none or the whole of it.
  const std::string tmp = path + ".seed-" + std::to_string(::getpid());
  try {
    {
      SkillLibrary lib(tmp);
      lib.ImportFile(DefaultBundlePath());
    }  // closed: the WAL is checkpointed into the file
    if (::link(tmp.c_str(), path.c_str()) != 0 && errno != EEXIST)
      throw InputError(path, 0, "", std::string("cannot create the library: ") + std::strerror(errno));
  } catch (...) {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(tmp + suffix);
    throw;
  }
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(tmp + suffix);
  return SkillLibrary(path);
}

}  // namespace fc
