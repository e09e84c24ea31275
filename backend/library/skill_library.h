#pragma once
// The skill library: a SQLite database of versioned skill records (DESIGN.md "Skill
// library", schema in schema.h). Opened with WAL and foreign keys; every write runs in one
// transaction, so a process killed in the middle leaves the library as it was.
//
// Searches look at the latest version of each skill; Show() and Find() take a pinned
// version. Import and export move whole libraries or a selection, as a standalone .fclib
// file (a SQLite database with the same schema) or an XML bundle (library_bundle.h).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "backend/library/skill_record.h"
#include "backend/library/sqlite.h"

namespace fc {

enum class ConflictPolicy {
  kFail,       // same name + version, different content: error naming both hashes
  kRename,     // import it as the next free version of that name
  kOverwrite,  // replace the stored record
};
// "fail", "rename", "overwrite"; false when `s` is none of them.
bool ParseConflictPolicy(const std::string& s, ConflictPolicy* p);

struct ImportOptions {
  ConflictPolicy on_conflict = ConflictPolicy::kFail;
  // Called after each record is written, inside the transaction (progress; tests use it to
  // kill an import mid-way).
  std::function<void(size_t done, size_t total)> after_record;
  std::string source;  // the file errors name (ImportFile sets it); "" : this library
};

struct ImportedSkill {
  enum class Action { kAdded, kIdentical, kRenamed, kOverwritten };
  std::string name;
  int version_in = 0;     // the version in the source
  int version = 0;        // the version it has in this library
  Action action = Action::kAdded;
};
const char* ToString(ImportedSkill::Action a);

struct ImportReport {
  std::vector<ImportedSkill> skills;
  int Count(ImportedSkill::Action a) const;
};

// A selection for export: "name" (every version) or "name@N" (that version).
struct SkillSelector {
  std::string name;
  int version = 0;  // 0: all versions
};
SkillSelector ParseSkillSelector(const std::string& s);

class SkillLibrary {
 public:
  // Opens or creates the library at `path` and migrates it to the current schema.
  explicit SkillLibrary(const std::string& path);

  // Stores a new version of r.name: version N+1, or the latest version's number when its
  // content is the same (nothing is written then). Validates the record first (ValidateRecord).
  // Fills created (now, UTC) when empty. Returns the version.
  int Add(SkillRecord r);

  // version 0: the latest. Find: nullopt when absent; Show: InputError naming the library.
  std::optional<SkillRecord> Find(const std::string& name, int version = 0);
  SkillRecord Show(const std::string& name, int version = 0);
  std::vector<int> Versions(const std::string& name);

  // Sorted by name, then version. all_versions false: the latest version of each name.
  std::vector<SkillRecord> List(bool all_versions = false);
  // Name search: exact, or every name starting with `prefix`.
  std::vector<SkillRecord> FindByName(const std::string& name_or_prefix, bool prefix);
  // FTS5 query over name, description and parameter names, best match first (bm25). A
  // query-syntax error is an InputError with the field "query".
  std::vector<SkillRecord> SearchText(const std::string& fts_query);
  // Skills the station can run (CanRun), sorted by name.
  std::vector<SkillRecord> RunnableOn(const StationCapabilities& station);
  // Skills with a parameter of that name.
  std::vector<SkillRecord> WithParameter(const std::string& parameter);
  // Every version whose specification is `text`, character for character.
  std::vector<SkillRecord> WithSpecification(const std::string& text);
  int CountRecords();

  // One run of a pinned version: runs + 1, successes + success, the mean cycle time over
  // successful runs, last run = now. One UPDATE in a transaction.
  void RecordRun(const std::string& name, int version, bool success, double cycle_time_s);

  // Imports records in one transaction (all or none). Each record keeps its version unless
  // renamed; its hash is recomputed.
  ImportReport Import(const std::vector<SkillRecord>& records, const ImportOptions& options = {});
  // A .fclib (SQLite) or .xml bundle, told apart by content.
  ImportReport ImportFile(const std::string& path, const ImportOptions& options = {});

  // The records of a selection (empty: everything), sorted by name, then version.
  std::vector<SkillRecord> Select(const std::vector<SkillSelector>& selection);
  // .fclib: VACUUM INTO, then the unselected records deleted; a rollback-journal file so it
  // is one self-contained file. Replaces `path`.
  void ExportFclib(const std::string& path, const std::vector<SkillSelector>& selection = {});
  void ExportBundle(const std::string& path, const std::vector<SkillSelector>& selection = {});
  // .fclib or .xml by the extension of `path`.
  void ExportFile(const std::string& path, const std::vector<SkillSelector>& selection = {});

  const std::string& path() const { return db_.path(); }
  sql::Database& db() { return db_; }

 private:
  // Rows of the query; `keep` (when given) drops rows before their parameters are read.
  std::vector<SkillRecord> Query(const std::string& where_sql,
                                 const std::function<void(sql::Statement&)>& bind,
                                 const std::string& order_sql = "ORDER BY s.name, s.version",
                                 const std::function<bool(const SkillRecord&)>& keep = {});
  int64_t Insert(const SkillRecord& r);
  // Reads r's parameters with `s`, the prepared parameter query (reset and re-bound here).
  void LoadParameters(sql::Statement& s, SkillRecord* r);

  sql::Database db_;
};

// UTC now as "2015-06-01T12:00:00Z".
std::string UtcNow();

}  // namespace fc
