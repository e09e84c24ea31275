#pragma once
// The skill library's SQLite schema, versioned with PRAGMA user_version and brought up to
// date by ordered migrations, each in its own transaction:
//   v1  skills (name, version, description, device requirements, format, specification,
//       content hash) and their typed parameters
//   v2  provenance columns (author, created, runs, successes, mean cycle time, last run),
//       an FTS5 index over name + description + parameter names, kept by triggers
//   v3  the matings a skill makes (skills.matings) and where each parameter goes in the
//       specification (parameters.at)

#include "backend/library/sqlite.h"

namespace fc {

inline constexpr int kLibrarySchemaVersion = 3;

// The SQL that creates schema v1 from nothing (tests build old databases with it).
const char* LibrarySchemaV1Sql();

// Migrates `db` from its user_version to kLibrarySchemaVersion. A database newer than this
// forcecell, or one that is not a skill library, is an InputError naming the file.
void MigrateLibrary(sql::Database& db);

}  // namespace fc
