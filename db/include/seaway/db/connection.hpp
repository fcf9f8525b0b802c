#pragma once
/// \file
/// A thin RAII layer over the SQLite C API. Every failure is a seaway::StorageError naming the
/// database path and SQLite's message.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace seaway::db {

/// How a connection is opened.
enum class OpenMode {
  read_write_create,  ///< create the file if missing
  read_write,         ///< the file must exist
  read_only,
};

/// A prepared statement; bind parameters are 1-based, columns 0-based.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;

  Statement& bind(int index, double value);
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, const std::string& text);
  /// Binds a blob; an empty one is a zero-length blob, never NULL.
  Statement& bind(int index, const std::vector<unsigned char>& blob);
  Statement& bind_null(int index);
  /// Steps once: true while a row is available, false when done. Throws StorageError on error.
  bool step();
  /// Resets for re-use with new bindings.
  void reset();

  [[nodiscard]] double column_double(int column) const;
  [[nodiscard]] std::int64_t column_int(int column) const;
  [[nodiscard]] std::string column_text(int column) const;
  [[nodiscard]] std::vector<unsigned char> column_blob(int column) const;
  [[nodiscard]] bool column_is_null(int column) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string path_;
};

/// One SQLite connection (not shared between threads).
class Connection {
 public:
  /// Opens `path`; throws StorageError (naming the path) if it cannot be opened.
  Connection(const std::string& path, OpenMode mode);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// Executes one or more statements without results.
  void exec(const std::string& sql);
  [[nodiscard]] Statement prepare(const std::string& sql);
  /// The single integer result of `sql`, or nullopt if it returns no row.
  [[nodiscard]] std::optional<std::int64_t> scalar_int(const std::string& sql);
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

/// A transaction committed by commit(), rolled back if destroyed before.
class Transaction {
 public:
  /// BEGIN IMMEDIATE: takes the write lock at once.
  explicit Transaction(Connection& connection);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& connection_;
  bool done_ = false;
};

}  // namespace seaway::db
