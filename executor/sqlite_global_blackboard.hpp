#pragma once
// SQLite backend of the Global Blackboard: one file in WAL mode that several
// processes (one per machine's executor, sensing, an operator's console) open at
// once. Each write is one IMMEDIATE transaction that bumps the flag's version and
// appends to the audit table.

#include <filesystem>
#include <functional>
#include <memory>

#include "executor/global_blackboard.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace tandem::executor {

class SqliteGlobalBlackboard final : public GlobalBlackboard {
 public:
  /// Opens (creating if needed) the database at `path`. With a site, writes are
  /// checked against its permissions and missing default flags are seeded. Throws
  /// std::runtime_error naming the file when it cannot be opened or set up.
  /// `wall_clock` stamps audit rows (ISO 8601 UTC); the system clock by default.
  explicit SqliteGlobalBlackboard(const std::filesystem::path& path,
                                  const site::Site* site = nullptr,
                                  std::function<std::string()> wall_clock = {});
  ~SqliteGlobalBlackboard() override;
  SqliteGlobalBlackboard(const SqliteGlobalBlackboard&) = delete;
  SqliteGlobalBlackboard& operator=(const SqliteGlobalBlackboard&) = delete;

  [[nodiscard]] std::optional<FlagRecord> read(std::string_view flag) override;
  [[nodiscard]] std::optional<std::string> write(std::string_view flag, const Value& value,
                                                 std::string_view writer, double sim_time) override;
  [[nodiscard]] std::vector<AuditEntry> audit() const override;

 private:
  void exec(const char* sql) const;
  [[noreturn]] void fail(const std::string& what) const;
  sqlite3_stmt* prepare(const char* sql) const;
  void append_audit(std::string_view flag, const Value& value, std::int64_t version,
                    double sim_time, std::string_view writer, bool accepted,
                    const std::string& reason);

  std::string path_;
  const site::Site* site_;
  std::function<std::string()> wall_clock_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* select_ = nullptr;
  sqlite3_stmt* upsert_ = nullptr;
  sqlite3_stmt* insert_audit_ = nullptr;
};

}  // namespace tandem::executor
