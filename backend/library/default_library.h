#pragma once
// The user's default skill library: $XDG_DATA_HOME/forcecell/library.db, falling back to
// ~/.local/share/forcecell/library.db. Created on first use and seeded from the bundle
// shipped in resources/library/default.xml (FORCECELL_RESOURCE_DIR or the build's resource
// folder, as station.cpp resolves "resource:" paths).

#include <string>

#include "backend/library/skill_library.h"

namespace fc {

// forcecell's folder in the user's data directory: $XDG_DATA_HOME/forcecell (an absolute
// XDG_DATA_HOME), else ~/.local/share/forcecell. InputError naming `option` (what to pass
// instead) when neither variable is set.
std::string UserDataDir(const std::string& option);

std::string DefaultLibraryPath();
std::string DefaultBundlePath();  // resources/library/default.xml

// Opens the library at `path` ("" : DefaultLibraryPath()), creating its folder. A library
// created by this call (no file before) is seeded from DefaultBundlePath() in the same
// step; on a seeding failure the new file is removed again.
SkillLibrary OpenLibrary(const std::string& path = "");

}  // namespace fc
