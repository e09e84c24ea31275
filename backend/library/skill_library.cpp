#include "backend/library/skill_library.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <unordered_map>
#include <utility>

#include <unistd.h>

#include "backend/library/library_bundle.h"
#include "backend/library/schema.h"
#include "station/errors.h"
#include "station/xml_util.h"

namespace fc {
namespace {

namespace fs = std::filesystem;

constexpr const char* kColumns =
    "s.id, s.name, s.version, s.description, s.robot_kinds, s.arms, s.grippers, "
    "s.force_sensing, s.needs_fixture, s.format, s.specification, s.content_hash, s.author, "
    "s.created, s.runs, s.successes, s.mean_cycle_time_s, s.last_run, s.matings";

// Restricts a query to the latest version of each name.
constexpr const char* kLatest =
    "s.version = (SELECT max(l.version) FROM skills l WHERE l.name = s.name)";

SkillRecord ReadRow(const sql::Statement& s) {
  SkillRecord r;
  r.id = s.Int(0);
  r.name = s.Text(1);
  r.version = static_cast<int>(s.Int(2));
  r.description = s.Text(3);
  r.requirements.robot_kinds = SplitWords(s.Text(4));
  r.requirements.arms = static_cast<int>(s.Int(5));
  r.requirements.grippers = SplitWords(s.Text(6));
  r.requirements.force_sensing = SplitWords(s.Text(7));
  r.requirements.fixture = s.Int(8) != 0;
  r.format = s.Text(9);
  r.specification = s.Text(10);
  r.content_hash = s.Text(11);
  r.provenance.author = s.Text(12);
  r.provenance.created = s.Text(13);
  r.provenance.runs = static_cast<int>(s.Int(14));
  r.provenance.successes = static_cast<int>(s.Int(15));
  r.provenance.mean_cycle_time_s = s.Double(16);
  r.provenance.last_run = s.Text(17);
  r.matings = SplitWords(s.Text(18));
  return r;
}

// The columns of a parameter row, in the order ReadParameter reads them.
constexpr const char* kParameterColumns =
    "name, type, unit, default_value, min_value, max_value, visibility, description, at";

SkillParameter ReadParameter(const sql::Statement& s, const std::string& db_path,
                             const std::string& skill) {
  SkillParameter p;
  p.name = s.Text(0);
  if (!ParseParameterType(s.Text(1), &p.type))
    throw InputError(db_path, 0, "parameters.type",
                     "skill " + skill + ": unknown parameter type \"" + s.Text(1) + "\"");
  p.unit = s.Text(2);
  p.default_value = s.Text(3);
  p.min = s.OptDouble(4);
  p.max = s.OptDouble(5);
  p.expert = s.Text(6) == "expert";
  p.description = s.Text(7);
  p.at = s.Text(8);
  return p;
}

// The parameters of every record, by position, from one scan of the parameters table in row
// order: for many records cheaper than an index seek (and a sort) per record.
void LoadAllParameters(sql::Database& db, std::vector<SkillRecord>* records) {
  std::unordered_map<int64_t, size_t> index;
  for (size_t i = 0; i < records->size(); ++i) index.emplace((*records)[i].id, i);
  std::vector<std::vector<std::pair<int64_t, SkillParameter>>> found(records->size());
  sql::Statement s(db, std::string("SELECT ") + kParameterColumns +
                           ", skill_id, position FROM parameters NOT INDEXED");
  while (s.Step()) {
    const auto it = index.find(s.Int(9));
    if (it == index.end()) continue;
    found[it->second].emplace_back(s.Int(10), ReadParameter(s, db.path(), (*records)[it->second].name));
  }
  for (size_t i = 0; i < records->size(); ++i) {
    std::sort(found[i].begin(), found[i].end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<SkillParameter>& out = (*records)[i].parameters;
    out.clear();
    for (auto& [position, p] : found[i]) out.push_back(std::move(p));
  }
}

// One read snapshot for several statements (a deferred BEGIN; nothing when the connection is
// inside a transaction already).
class ReadSnapshot {
 public:
  explicit ReadSnapshot(sql::Database& db) : db_(db), own_(sqlite3_get_autocommit(db.handle()) != 0) {
    if (own_) db_.Exec("BEGIN");
  }
  ~ReadSnapshot() {
    // a read-only transaction: COMMIT cannot lose anything, and fails only when unused
    if (own_) sqlite3_exec(db_.handle(), "COMMIT", nullptr, nullptr, nullptr);
  }
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;

 private:
  sql::Database& db_;
  bool own_;
};

// A WHERE condition on the requirement columns that every record CanRun(station, ...) accepts
// passes (a superset: CanRun stays the judge, this only spares reading the others). A word
// list passes when it contains one of the station's words as a substring, or is blank
// (SplitWords: no words). The station's words are bound as ?1, ?2, ... in `words`.
std::string RunnablePrefilter(const StationCapabilities& st, std::vector<std::string>* words) {
  // the characters SplitWords (std::isspace) separates at: space \t \n \v \f \r
  const std::string blank = "' ' || char(9, 10, 11, 12, 13)";
  const auto any_of = [&](const char* column, const std::vector<std::string>& station_words) {
    std::string sql = "(";
    for (const std::string& w : station_words) {
      words->push_back(w);
      sql += "instr(s." + std::string(column) + ", ?" + std::to_string(words->size()) + ") > 0 OR ";
    }
    return sql + "trim(s." + column + ", " + blank + ") = '')";
  };
  std::string sql = "s.arms <= " + std::to_string(st.arms);
  sql += " AND " + any_of("robot_kinds", st.robot_kinds);
  std::vector<std::string> grippers = st.grippers;
  grippers.push_back("none");
  sql += " AND " + any_of("grippers", grippers);
  if (st.force_sensing.empty()) {
    sql += " AND 0";  // {"any"} needs some sensing; any other list one of the station's
  } else {
    std::vector<std::string> sensing = st.force_sensing;
    sensing.push_back("any");
    // blank is no match here (CanRun: no alternative met), but kept: a superset is enough
    sql += " AND " + any_of("force_sensing", sensing);
  }
  if (!st.fixture) sql += " AND s.needs_fixture = 0";
  return sql;
}

bool IsSqliteFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof head);
  return in.gcount() == 16 && std::string(head, 16) == std::string("SQLite format 3\0", 16);
}

}  // namespace

bool ParseConflictPolicy(const std::string& s, ConflictPolicy* p) {
  if (s == "fail") *p = ConflictPolicy::kFail;
  else if (s == "rename") *p = ConflictPolicy::kRename;
  else if (s == "overwrite") *p = ConflictPolicy::kOverwrite;
  else return false;
  return true;
}

const char* ToString(ImportedSkill::Action a) {
  switch (a) {
    case ImportedSkill::Action::kAdded: return "added";
    case ImportedSkill::Action::kIdentical: return "identical";
    case ImportedSkill::Action::kRenamed: return "renamed";
    case ImportedSkill::Action::kOverwritten: return "overwritten";
  }
  return "added";
}

int ImportReport::Count(ImportedSkill::Action a) const {
  return static_cast<int>(std::count_if(skills.begin(), skills.end(),
                                        [a](const ImportedSkill& s) { return s.action == a; }));
}

SkillSelector ParseSkillSelector(const std::string& s) {
  SkillSelector sel;
  const size_t at = s.rfind('@');
  sel.name = s.substr(0, at);
  if (at != std::string::npos) {
    const std::string v = s.substr(at + 1);
    FC_THROW_UNLESS(!v.empty() && v.find_first_not_of("0123456789") == std::string::npos &&
                        v.size() < 9 && std::stoi(v) >= 1,
                    "", 0, "selection", "\"" + s + "\": expected NAME or NAME@VERSION");
    sel.version = std::stoi(v);
  }
  return sel;
}

std::string UtcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

SkillLibrary::SkillLibrary(const std::string& path) : db_(path) {
  MigrateLibrary(db_);
  // Up to 32 MiB of pages (SQLite's default is 2 MiB): a search that scans a library of
  // 10,000 skills (10 MB) then finds it in memory instead of reading it again.
  db_.Exec("PRAGMA cache_size = -32768");
}

std::vector<SkillRecord> SkillLibrary::Query(const std::string& where_sql,
                                             const std::function<void(sql::Statement&)>& bind,
                                             const std::string& order_sql,
                                             const std::function<bool(const SkillRecord&)>& keep) {
  sql::Statement s(db_, std::string("SELECT ") + kColumns + " FROM skills s " + where_sql + " " +
                            order_sql);
  if (bind) bind(s);
  sql::Statement params(db_, std::string("SELECT ") + kParameterColumns +
                                 " FROM parameters WHERE skill_id = ? ORDER BY position");
  // Parameters are read while `s` is still stepping: one read transaction for the whole
  // query instead of one (WAL snapshot, file locks, page-cache check) per record.
  std::vector<SkillRecord> out;
  while (s.Step()) {
    SkillRecord r = ReadRow(s);
    if (keep && !keep(r)) continue;
    LoadParameters(params, &r);
    out.push_back(std::move(r));
  }
  return out;
}

void SkillLibrary::LoadParameters(sql::Statement& s, SkillRecord* r) {
  s.Reset();
  s.Bind(1, r->id);
  r->parameters.clear();
  while (s.Step()) r->parameters.push_back(ReadParameter(s, db_.path(), r->name));
}

int64_t SkillLibrary::Insert(const SkillRecord& r) {
  sql::Statement s(db_,
                   "INSERT INTO skills (name, version, description, robot_kinds, arms, grippers, "
                   "force_sensing, needs_fixture, format, specification, content_hash, author, "
                   "created, runs, successes, mean_cycle_time_s, last_run, matings) VALUES "
                   "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18)");
  const DeviceRequirements& q = r.requirements;
  s.Bind(1, r.name).Bind(2, r.version).Bind(3, r.description).Bind(4, JoinWords(q.robot_kinds));
  s.Bind(5, q.arms).Bind(6, JoinWords(q.grippers)).Bind(7, JoinWords(q.force_sensing));
  s.Bind(8, q.fixture ? 1 : 0).Bind(9, r.format).Bind(10, r.specification);
  s.Bind(11, ContentHash(r)).Bind(12, r.provenance.author).Bind(13, r.provenance.created);
  s.Bind(14, r.provenance.runs).Bind(15, r.provenance.successes);
  s.Bind(16, r.provenance.mean_cycle_time_s).Bind(17, r.provenance.last_run);
  s.Bind(18, JoinWords(r.matings));
  s.Run();
  const int64_t id = db_.LastInsertRowId();
  sql::Statement p(db_,
                   "INSERT INTO parameters (skill_id, position, name, type, unit, default_value, "
                   "min_value, max_value, visibility, description, at) VALUES "
                   "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  for (size_t i = 0; i < r.parameters.size(); ++i) {
    const SkillParameter& sp = r.parameters[i];
    p.Reset();
    p.Bind(1, id).Bind(2, static_cast<int64_t>(i)).Bind(3, sp.name).Bind(4, ToString(sp.type));
    p.Bind(5, sp.unit).Bind(6, sp.default_value).Bind(7, sp.min).Bind(8, sp.max);
    p.Bind(9, sp.expert ? "expert" : "basic").Bind(10, sp.description).Bind(11, sp.at);
    p.Run();
  }
  return id;
}

int SkillLibrary::Add(SkillRecord r) {
  ValidateRecord(r, db_.path());
  if (r.provenance.created.empty()) r.provenance.created = UtcNow();
  sql::Transaction t(db_);
  const std::optional<SkillRecord> latest = Find(r.name);
  if (latest && latest->content_hash == ContentHash(r)) return latest->version;
  r.version = latest ? latest->version + 1 : 1;
  Insert(r);
  t.Commit();
  return r.version;
}

std::optional<SkillRecord> SkillLibrary::Find(const std::string& name, int version) {
  std::vector<SkillRecord> v =
      version > 0 ? Query("WHERE s.name = ?1 AND s.version = ?2",
                          [&](sql::Statement& s) { s.Bind(1, name).Bind(2, version); })
                  : Query(std::string("WHERE s.name = ?1 AND ") + kLatest,
                          [&](sql::Statement& s) { s.Bind(1, name); });
  if (v.empty()) return std::nullopt;
  return std::move(v.front());
}

SkillRecord SkillLibrary::Show(const std::string& name, int version) {
  std::optional<SkillRecord> r = Find(name, version);
  if (r) return std::move(*r);
  const std::vector<int> versions = Versions(name);
  if (versions.empty())
    throw InputError(db_.path(), 0, "name", "no skill named \"" + name + "\" in the library");
  std::string have;
  for (int v : versions) have += (have.empty() ? "" : ", ") + std::to_string(v);
  throw InputError(db_.path(), 0, "version",
                   "skill \"" + name + "\" has no version " + std::to_string(version) +
                       " (versions: " + have + ")");
}

std::vector<int> SkillLibrary::Versions(const std::string& name) {
  sql::Statement s(db_, "SELECT version FROM skills WHERE name = ? ORDER BY version");
  s.Bind(1, name);
  std::vector<int> v;
  while (s.Step()) v.push_back(static_cast<int>(s.Int(0)));
  return v;
}

std::vector<SkillRecord> SkillLibrary::List(bool all_versions) {
  return Query(all_versions ? "" : std::string("WHERE ") + kLatest, nullptr);
}

std::vector<SkillRecord> SkillLibrary::FindByName(const std::string& name, bool prefix) {
  if (!prefix)
    return Query(std::string("WHERE s.name = ?1 AND ") + kLatest,
                 [&](sql::Statement& s) { s.Bind(1, name); });
  // substr instead of LIKE: no wildcard characters to escape in the prefix.
  return Query(std::string("WHERE substr(s.name, 1, length(?1)) = ?1 AND ") + kLatest,
               [&](sql::Statement& s) { s.Bind(1, name); });
}

std::vector<SkillRecord> SkillLibrary::SearchText(const std::string& query) {
  try {
    return Query(std::string("JOIN skills_fts f ON f.rowid = s.id WHERE skills_fts MATCH ?1 AND ") +
                     kLatest,
                 // best first; a match in the name weighs ten in the description or parameters
                 [&](sql::Statement& s) { s.Bind(1, query); }, "ORDER BY bm25(skills_fts, 10.0, 1.0, 1.0), s.name");
  } catch (const InputError&) {
    // SQLite's own message of the failed step: "fts5: syntax error near ...",
    // "unterminated string", "unknown special query: ...".
    throw InputError(db_.path(), 0, "query",
                     "bad full-text query '" + query + "': " + sqlite3_errmsg(db_.handle()) +
                         " (use words, \"phrases\", prefix*, AND, OR, NOT, parentheses)");
  }
}

std::vector<SkillRecord> SkillLibrary::RunnableOn(const StationCapabilities& station) {
  std::vector<std::string> words;
  const std::string prefilter = RunnablePrefilter(station, &words);
  // NOT INDEXED and sorted here: a scan in row order reads each page once; walking the
  // (name, version) index for the order seeks a random page per row and thrashes the page
  // cache of a library larger than it. The parameters in a second scan, same snapshot.
  ReadSnapshot snapshot(db_);
  // The latest version of each name that has a version > 1 (any other name has one row):
  // one pass over the (name, version) index instead of kLatest's subquery per row.
  std::unordered_map<std::string, int64_t> latest;
  {
    sql::Statement v(db_, "SELECT name, max(version) FROM skills WHERE name IN "
                          "(SELECT name FROM skills WHERE version > 1) GROUP BY name");
    while (v.Step()) latest.emplace(v.Text(0), v.Int(1));
  }
  std::vector<SkillRecord> out;
  {
    sql::Statement s(db_, std::string("SELECT ") + kColumns + " FROM skills s NOT INDEXED WHERE " +
                              prefilter);
    for (size_t i = 0; i < words.size(); ++i) s.Bind(static_cast<int>(i + 1), words[i]);
    while (s.Step()) {
      if (!latest.empty()) {
        const auto it = latest.find(s.Text(1));
        if (it != latest.end() && it->second != s.Int(2)) continue;  // an older version
      }
      SkillRecord r = ReadRow(s);
      if (CanRun(station, r.requirements)) out.push_back(std::move(r));
    }
  }
  LoadAllParameters(db_, &out);
  // an order of indices, then one move per record (sorting records moves each many times)
  std::vector<size_t> order(out.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return out[a].name != out[b].name ? out[a].name < out[b].name : out[a].version < out[b].version;
  });
  std::vector<SkillRecord> sorted;
  sorted.reserve(out.size());
  for (size_t i : order) sorted.push_back(std::move(out[i]));
  return sorted;
}

std::vector<SkillRecord> SkillLibrary::WithSpecification(const std::string& text) {
  return Query("WHERE s.specification = ?1", [&](sql::Statement& q) { q.Bind(1, text); });
}

std::vector<SkillRecord> SkillLibrary::WithParameter(const std::string& parameter) {
  return Query(std::string("WHERE EXISTS (SELECT 1 FROM parameters p WHERE p.skill_id = s.id "
                           "AND p.name = ?1) AND ") +
                   kLatest,
               [&](sql::Statement& s) { s.Bind(1, parameter); });
}

int SkillLibrary::CountRecords() {
  sql::Statement s(db_, "SELECT count(*) FROM skills");
  s.Step();
  return static_cast<int>(s.Int(0));
}

void SkillLibrary::RecordRun(const std::string& name, int version, bool success,
                             double cycle_time_s) {
  FC_THROW_UNLESS(std::isfinite(cycle_time_s) && cycle_time_s >= 0.0, db_.path(), 0,
                  "cycle_time_s", "must be a finite time >= 0");
  sql::Transaction t(db_);
  // The right-hand sides read the row as it was before the update.
  sql::Statement s(db_,
                   "UPDATE skills SET runs = runs + 1, successes = successes + ?3, "
                   "mean_cycle_time_s = CASE WHEN ?3 = 1 THEN "
                   "(mean_cycle_time_s * successes + ?4) / (successes + 1) "
                   "ELSE mean_cycle_time_s END, last_run = ?5 "
                   "WHERE name = ?1 AND version = ?2");
  s.Bind(1, name).Bind(2, version).Bind(3, success ? 1 : 0).Bind(4, cycle_time_s).Bind(5, UtcNow());
  s.Run();
  if (db_.Changes() != 1) Show(name, version);  // throws naming what is missing
  t.Commit();
}

ImportReport SkillLibrary::Import(const std::vector<SkillRecord>& records,
                                  const ImportOptions& options) {
  ImportReport report;
  const std::string source = options.source.empty() ? db_.path() : options.source;
  sql::Transaction t(db_);
  size_t done = 0;
  for (const SkillRecord& in : records) {
    ValidateRecord(in, source);
    FC_THROW_UNLESS(in.version >= 1, source, 0, "skill " + in.name + ": version",
                    "an imported record needs a version >= 1");
    SkillRecord r = in;
    r.content_hash = ContentHash(r);
    ImportedSkill item{r.name, r.version, r.version, ImportedSkill::Action::kAdded};
    if (const std::optional<SkillRecord> have = Find(r.name, r.version)) {
      if (have->content_hash == r.content_hash) {
        item.action = ImportedSkill::Action::kIdentical;
      } else if (options.on_conflict == ConflictPolicy::kFail) {
        throw InputError(source, 0, "skill " + r.name + " version " + std::to_string(r.version),
                         "conflict: " + db_.path() + " has different content (hash " +
                             have->content_hash + ", imported " + r.content_hash +
                             "); use --on-conflict rename or overwrite");
      } else if (options.on_conflict == ConflictPolicy::kRename) {
        // An identical later version makes the rename a no-op.
        bool same = false;
        for (int v : Versions(r.name))
          if (const auto o = Find(r.name, v); o && o->content_hash == r.content_hash) {
            same = true;
            item.version = v;
          }
        if (same) {
          item.action = ImportedSkill::Action::kIdentical;
        } else {
          r.version = Versions(r.name).back() + 1;
          item.version = r.version;
          item.action = ImportedSkill::Action::kRenamed;
          Insert(r);
        }
      } else {
        sql::Statement del(db_, "DELETE FROM skills WHERE id = ?");
        del.Bind(1, have->id).Run();
        Insert(r);
        item.action = ImportedSkill::Action::kOverwritten;
      }
    } else {
      Insert(r);
    }
    report.skills.push_back(item);
    if (options.after_record) options.after_record(++done, records.size());
  }
  t.Commit();
  return report;
}

ImportReport SkillLibrary::ImportFile(const std::string& path, const ImportOptions& options) {
  FC_THROW_UNLESS(fs::exists(path), path, 0, "", "no such file");
  ImportOptions o = options;
  o.source = path;
  if (!IsSqliteFile(path)) return Import(LoadBundle(path), o);
  // Read from a temporary copy, migrated there when older: the user's file is never touched.
  static int counter = 0;
  const fs::path tmp = fs::temp_directory_path() /
                       ("forcecell-import-" + std::to_string(::getpid()) + "-" +
                        std::to_string(++counter) + ".fclib");
  fs::copy_file(path, tmp, fs::copy_options::overwrite_existing);
  if (fs::exists(path + "-wal"))
    fs::copy_file(path + "-wal", tmp.string() + "-wal", fs::copy_options::overwrite_existing);
  std::vector<SkillRecord> records;
  try {
    SkillLibrary src(tmp.string());
    records = src.List(true);
  } catch (const InputError& e) {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(tmp.string() + suffix);
    throw InputError(path, 0, "", std::string("cannot read the .fclib: ") + e.what());
  }
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(tmp.string() + suffix);
  for (SkillRecord& r : records) r.id = 0;
  return Import(records, o);
}

std::vector<SkillRecord> SkillLibrary::Select(const std::vector<SkillSelector>& selection) {
  if (selection.empty()) return List(true);
  std::vector<SkillRecord> out;
  for (const SkillSelector& sel : selection) {
    if (sel.version > 0) {
      out.push_back(Show(sel.name, sel.version));
      continue;
    }
    std::vector<SkillRecord> all = Query("WHERE s.name = ?1", [&](sql::Statement& s) { s.Bind(1, sel.name); });
    if (all.empty()) Show(sel.name);  // throws: no such skill
    for (SkillRecord& r : all) out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(), [](const SkillRecord& a, const SkillRecord& b) {
    return a.name != b.name ? a.name < b.name : a.version < b.version;
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const SkillRecord& a, const SkillRecord& b) { return a.id == b.id; }),
            out.end());
  return out;
}

void SkillLibrary::ExportFclib(const std::string& path, const std::vector<SkillSelector>& selection) {
  const std::vector<SkillRecord> keep = Select(selection);  // fails on unknown names first
  const fs::path out = fs::absolute(path);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  const fs::path tmp = out.string() + ".tmp";
  fs::remove(tmp);
  {
    sql::Statement s(db_, "VACUUM INTO ?1");
    s.Bind(1, tmp.string()).Run();
  }
  {
    sql::Database copy(tmp.string());
    if (!selection.empty()) {
      sql::Transaction t(copy);
      copy.Exec("CREATE TEMP TABLE keep (id INTEGER PRIMARY KEY)");
      sql::Statement ins(copy, "INSERT INTO keep (id) VALUES (?)");
      for (const SkillRecord& r : keep) {
        ins.Reset();
        ins.Bind(1, r.id).Run();
      }
      copy.Exec("DELETE FROM skills WHERE id NOT IN (SELECT id FROM keep)");
      t.Commit();
      copy.Exec("VACUUM");
    }
    copy.Exec("PRAGMA journal_mode = DELETE");
  }
  fs::rename(tmp, out);
}

void SkillLibrary::ExportBundle(const std::string& path, const std::vector<SkillSelector>& selection) {
  const std::string xml = WriteBundle(Select(selection));
  const fs::path out(path);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << xml;
    if (!f) throw InputError(path, 0, "", "cannot write the bundle");
  }
  fs::rename(tmp, path);
}

void SkillLibrary::ExportFile(const std::string& path, const std::vector<SkillSelector>& selection) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".fclib") return ExportFclib(path, selection);
  if (ext == ".xml") return ExportBundle(path, selection);
  throw InputError(path, 0, "", "export to a .fclib (SQLite) or .xml (bundle) file");
}

}  // namespace fc
