#pragma once
// A thin RAII layer over the SQLite C API: a connection, prepared statements and a
// transaction that rolls back unless committed. No ORM: callers write SQL.
//
// Every failure is an InputError naming the database file and the SQL (or the operation),
// with SQLite's own message: a database is input from outside (STYLE.md 4).

#include <sqlite3.h>

#include <optional>
#include <string>
#include <string_view>

namespace fc::sql {

class Database {
 public:
  enum class Mode { kReadWriteCreate, kReadOnly };
  // Opens (creating it when allowed) with foreign keys on; read-write files use WAL.
  explicit Database(const std::string& path, Mode mode = Mode::kReadWriteCreate);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;

  // Runs one or more statements without results.
  void Exec(const std::string& sql);
  int UserVersion();
  void SetUserVersion(int v);
  int64_t LastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }
  int Changes() const { return sqlite3_changes(db_); }

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void Fail(const std::string& what) const;  // with sqlite3_errmsg

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based as in SQLite.
  Statement& Bind(int i, int64_t v);
  Statement& Bind(int i, int v) { return Bind(i, int64_t(v)); }
  Statement& Bind(int i, double v);
  Statement& Bind(int i, std::string_view v);
  Statement& Bind(int i, const char* v) { return Bind(i, std::string_view(v)); }
  Statement& Bind(int i, const std::string& v) { return Bind(i, std::string_view(v)); }
  Statement& Bind(int i, std::optional<double> v);
  Statement& BindNull(int i);

  // true while there is a row; false when done. Throws on errors.
  bool Step();
  void Run();  // Step() for statements without rows
  void Reset();

  int64_t Int(int col) const;
  double Double(int col) const;
  std::string Text(int col) const;
  std::optional<double> OptDouble(int col) const;
  bool IsNull(int col) const;

 private:
  Database* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

// BEGIN IMMEDIATE on construction; ROLLBACK in the destructor unless Commit() ran. A
// process killed inside leaves the database as it was (SQLite's journal).
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void Commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace fc::sql
