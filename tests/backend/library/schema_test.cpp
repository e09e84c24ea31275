// Schema migrations: a version-1 database built here with raw SQL (the v1 layout as it was
// shipped, written out independently of schema.cpp) opens as version 2 with its data kept
// and full-text search working over it.

#include <gtest/gtest.h>

#include "backend/library/schema.h"
#include "backend/library/skill_library.h"
#include "library_test_util.h"
#include "station/errors.h"

namespace fc {
namespace {

using testing::TempDir;

constexpr const char* kV1Schema = R"sql(
CREATE TABLE skills (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, version INTEGER NOT NULL CHECK (version >= 1),
  description TEXT NOT NULL DEFAULT '', robot_kinds TEXT NOT NULL DEFAULT '',
  arms INTEGER NOT NULL DEFAULT 1 CHECK (arms IN (1, 2)), grippers TEXT NOT NULL DEFAULT '',
  force_sensing TEXT NOT NULL DEFAULT 'any', needs_fixture INTEGER NOT NULL DEFAULT 0,
  format TEXT NOT NULL, specification TEXT NOT NULL, content_hash TEXT NOT NULL,
  UNIQUE (name, version));
CREATE TABLE parameters (
  skill_id INTEGER NOT NULL REFERENCES skills(id) ON DELETE CASCADE,
  position INTEGER NOT NULL, name TEXT NOT NULL, type TEXT NOT NULL,
  unit TEXT NOT NULL DEFAULT '', default_value TEXT NOT NULL DEFAULT '',
  min_value REAL, max_value REAL,
  visibility TEXT NOT NULL DEFAULT 'basic' CHECK (visibility IN ('basic', 'expert')),
  description TEXT NOT NULL DEFAULT '', PRIMARY KEY (skill_id, name));
CREATE INDEX parameters_by_name ON parameters(name);
PRAGMA user_version = 1;
)sql";

void BuildV1(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const SkillRecord a = testing::MakeRecord("wiggle", -4.0);
  std::string sql = kV1Schema;
  // Two versions of one skill and one of another, with parameters.
  sql += "INSERT INTO skills VALUES (1, 'wiggle', 1, 'wiggle the peg into the chamfer', 'yumi', 1, "
         "'parallel', 'ft_table', 1, 'forcecell_skill', '" + a.specification + "', 'h1');";
  sql += "INSERT INTO skills VALUES (2, 'wiggle', 2, 'wiggle faster', 'yumi', 1, 'parallel', "
         "'ft_table', 1, 'forcecell_skill', '" + a.specification + "', 'h2');";
  sql += "INSERT INTO skills VALUES (3, 'press', 1, 'press a lid down', '', 1, '', 'any', 0, "
         "'forcecell_skill', '" + a.specification + "', 'h3');";
  sql += "INSERT INTO parameters VALUES (1, 0, 'wiggle_amplitude', 'double', 'deg', '2', 0, 10, "
         "'basic', 'peak rotation');";
  sql += "INSERT INTO parameters VALUES (3, 0, 'lid_force', 'double', 'N', '5', 0, 20, 'expert', '');";
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_close(db);
}

TEST(LibrarySchema, MigratesVersion1KeepingDataAndIndexingIt) {
  TempDir dir;
  const std::string path = dir / "old.db";
  BuildV1(path);
  SkillLibrary lib(path);
  EXPECT_EQ(lib.db().UserVersion(), kLibrarySchemaVersion);
  EXPECT_EQ(kLibrarySchemaVersion, 3);
  EXPECT_EQ(lib.CountRecords(), 3);

  const SkillRecord w1 = lib.Show("wiggle", 1);
  EXPECT_EQ(w1.description, "wiggle the peg into the chamfer");
  EXPECT_EQ(w1.content_hash, "h1");  // kept as stored
  EXPECT_EQ(w1.requirements.robot_kinds, std::vector<std::string>{"yumi"});
  EXPECT_TRUE(w1.requirements.fixture);
  ASSERT_EQ(w1.parameters.size(), 1u);
  // v3's fields on old records: no matings, parameters without places
  EXPECT_TRUE(w1.matings.empty());
  EXPECT_EQ(w1.parameters[0].at, "");
  EXPECT_EQ(w1.parameters[0].name, "wiggle_amplitude");
  EXPECT_EQ(w1.parameters[0].max, 10.0);
  // The v2 provenance columns start empty.
  EXPECT_EQ(w1.provenance.runs, 0);
  EXPECT_EQ(w1.provenance.created, "");
  EXPECT_EQ(lib.Show("wiggle").version, 2);

  // The FTS index covers the old rows: description words and parameter names. Searches see
  // the latest version of each skill: "chamfer" is only in wiggle v1.
  std::vector<SkillRecord> hits = lib.SearchText("lid");
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].name, "press");
  hits = lib.SearchText("lid_force");
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].name, "press");
  EXPECT_TRUE(lib.SearchText("chamfer").empty());
  hits = lib.SearchText("faster");
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].version, 2);

  // And it is kept up to date after the migration.
  lib.Add(testing::MakeRecord("screwdriver"));
  EXPECT_EQ(lib.SearchText("screwdriver").size(), 1u);
  EXPECT_EQ(lib.WithParameter("search_speed").size(), 1u);
  lib.RecordRun("wiggle", 1, true, 2.5);
  EXPECT_EQ(lib.Show("wiggle", 1).provenance.runs, 1);
}

TEST(LibrarySchema, OpensWithWalAndForeignKeys) {
  TempDir dir;
  SkillLibrary lib(dir / "new.db");
  sql::Statement j(lib.db(), "PRAGMA journal_mode");
  ASSERT_TRUE(j.Step());
  EXPECT_EQ(j.Text(0), "wal");
  sql::Statement f(lib.db(), "PRAGMA foreign_keys");
  ASSERT_TRUE(f.Step());
  EXPECT_EQ(f.Int(0), 1);
  sql::Statement fts(lib.db(), "SELECT count(*) FROM sqlite_schema WHERE name = 'skills_fts'");
  ASSERT_TRUE(fts.Step());
  EXPECT_EQ(fts.Int(0), 1);
}

TEST(LibrarySchema, RejectsNewerAndForeignDatabases) {
  TempDir dir;
  {
    sql::Database db(dir / "future.db");
    db.SetUserVersion(kLibrarySchemaVersion + 1);
  }
  try {
    SkillLibrary lib(dir / "future.db");
    FAIL() << "opened a newer schema";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("newer than this forcecell"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), dir / "future.db");
  }
  {
    sql::Database db(dir / "other.db");
    db.Exec("CREATE TABLE photos (id INTEGER)");
  }
  EXPECT_THROW(SkillLibrary(dir / "other.db"), InputError);
}

TEST(LibrarySchema, FailedMigrationLeavesTheFileAsItWas) {
  TempDir dir;
  const std::string path = dir / "broken.db";
  BuildV1(path);
  {
    // A table in the way of v2's FTS table makes the v2 migration fail half-way.
    sql::Database db(path);
    db.Exec("CREATE TABLE skills_fts (x)");
  }
  EXPECT_THROW(SkillLibrary lib(path), InputError);
  sql::Database db(path);
  EXPECT_EQ(db.UserVersion(), 1);
  sql::Statement s(db, "SELECT count(*) FROM pragma_table_info('skills') WHERE name = 'author'");
  ASSERT_TRUE(s.Step());
  EXPECT_EQ(s.Int(0), 0);  // the ALTER TABLEs before the failure were rolled back
}

}  // namespace
}  // namespace fc
