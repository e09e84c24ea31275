#include "backend/library/schema.h"

#include <functional>
#include <vector>

#include "station/errors.h"

namespace fc {
namespace {

constexpr const char* kV1 = R"sql(
CREATE TABLE skills (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  version INTEGER NOT NULL CHECK (version >= 1),
  description TEXT NOT NULL DEFAULT '',
  robot_kinds TEXT NOT NULL DEFAULT '',
  arms INTEGER NOT NULL DEFAULT 1 CHECK (arms IN (1, 2)),
  grippers TEXT NOT NULL DEFAULT '',
  force_sensing TEXT NOT NULL DEFAULT 'any',
  needs_fixture INTEGER NOT NULL DEFAULT 0,
  format TEXT NOT NULL,
  specification TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  UNIQUE (name, version)
);
CREATE TABLE parameters (
  skill_id INTEGER NOT NULL REFERENCES skills(id) ON DELETE CASCADE,
  position INTEGER NOT NULL,
  name TEXT NOT NULL,
  type TEXT NOT NULL,
  unit TEXT NOT NULL DEFAULT '',
  default_value TEXT NOT NULL DEFAULT '',
  min_value REAL,
  max_value REAL,
  visibility TEXT NOT NULL DEFAULT 'basic' CHECK (visibility IN ('basic', 'expert')),
  description TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (skill_id, name)
);
CREATE INDEX parameters_by_name ON parameters(name);
)sql";

// Provenance, and full-text search: the FTS table keeps its own copy of name, description
// and the parameter names (space-separated), row id = skills.id, kept up to date by triggers.
constexpr const char* kV2 = R"sql(
ALTER TABLE skills ADD COLUMN author TEXT NOT NULL DEFAULT '';
ALTER TABLE skills ADD COLUMN created TEXT NOT NULL DEFAULT '';
ALTER TABLE skills ADD COLUMN runs INTEGER NOT NULL DEFAULT 0;
ALTER TABLE skills ADD COLUMN successes INTEGER NOT NULL DEFAULT 0;
ALTER TABLE skills ADD COLUMN mean_cycle_time_s REAL NOT NULL DEFAULT 0;
ALTER TABLE skills ADD COLUMN last_run TEXT NOT NULL DEFAULT '';
CREATE VIRTUAL TABLE skills_fts USING fts5(name, description, parameters);
CREATE TRIGGER skills_fts_insert AFTER INSERT ON skills BEGIN
  INSERT INTO skills_fts(rowid, name, description, parameters)
  VALUES (new.id, new.name, new.description, '');
END;
CREATE TRIGGER skills_fts_update AFTER UPDATE OF name, description ON skills BEGIN
  UPDATE skills_fts SET name = new.name, description = new.description WHERE rowid = new.id;
END;
CREATE TRIGGER skills_fts_delete AFTER DELETE ON skills BEGIN
  DELETE FROM skills_fts WHERE rowid = old.id;
END;
CREATE TRIGGER parameters_fts_insert AFTER INSERT ON parameters BEGIN
  UPDATE skills_fts SET parameters =
    (SELECT group_concat(name, ' ') FROM parameters WHERE skill_id = new.skill_id)
  WHERE rowid = new.skill_id;
END;
CREATE TRIGGER parameters_fts_delete AFTER DELETE ON parameters BEGIN
  UPDATE skills_fts SET parameters =
    coalesce((SELECT group_concat(name, ' ') FROM parameters WHERE skill_id = old.skill_id), '')
  WHERE rowid = old.skill_id;
END;
INSERT INTO skills_fts(rowid, name, description, parameters)
  SELECT id, name, description,
         coalesce((SELECT group_concat(p.name, ' ') FROM parameters p WHERE p.skill_id = s.id), '')
  FROM skills s;
)sql";

// Assembly matings a skill makes and where each parameter's value goes in the specification.
constexpr const char* kV3 = R"sql(
ALTER TABLE skills ADD COLUMN matings TEXT NOT NULL DEFAULT '';
ALTER TABLE parameters ADD COLUMN at TEXT NOT NULL DEFAULT '';
)sql";

}  // namespace

const char* LibrarySchemaV1Sql() { return kV1; }

void MigrateLibrary(sql::Database& db) {
  // migrations[i] takes the schema from version i to i + 1.
  const std::vector<const char*> migrations = {kV1, kV2, kV3};
  static_assert(kLibrarySchemaVersion == 3);
  const int version = db.UserVersion();
  if (version > kLibrarySchemaVersion)
    throw InputError(db.path(), 0, "user_version",
                     "skill library schema version " + std::to_string(version) +
                         " is newer than this forcecell reads (" +
                         std::to_string(kLibrarySchemaVersion) + ")");
  if (version == 0) {
    // Version 0 is a new, empty file; anything with tables in it is not ours.
    sql::Statement s(db, "SELECT count(*) FROM sqlite_schema");
    s.Step();
    if (s.Int(0) != 0)
      throw InputError(db.path(), 0, "user_version",
                       "not a forcecell skill library (user_version 0 but it has tables)");
  }
  for (int v = version; v < kLibrarySchemaVersion; ++v) {
    sql::Transaction t(db);
    db.Exec(migrations[v]);
    db.SetUserVersion(v + 1);
    t.Commit();
  }
}

}  // namespace fc
