#include "executor/sqlite_global_blackboard.hpp"

#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <stdexcept>

#include "executor/stored_value.hpp"
#include "site/site.hpp"

namespace tandem::executor {
namespace {

std::string column_text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(t));
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[40];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", buffer, static_cast<int>(ms));
  return out;
}

// Resets a cached statement whatever happens, so the next use starts clean.
struct StatementReset {
  sqlite3_stmt* s;
  ~StatementReset() {
    sqlite3_reset(s);
    sqlite3_clear_bindings(s);
  }
};

}  // namespace

SqliteGlobalBlackboard::SqliteGlobalBlackboard(const std::filesystem::path& path,
                                               const site::Site* site,
                                               std::function<std::string()> wall_clock)
    : path_(path.string()), site_(site), wall_clock_(wall_clock ? std::move(wall_clock) : utc_now) {
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path_ + ": cannot open the Global Blackboard database: " + message);
  }
  try {
    // Other processes may hold the write lock for a moment: wait rather than fail.
    sqlite3_busy_timeout(db_, 5000);
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");
    exec(
        "CREATE TABLE IF NOT EXISTS flags (name TEXT PRIMARY KEY, type TEXT NOT NULL, "
        "value TEXT NOT NULL, version INTEGER NOT NULL, sim_time REAL NOT NULL, "
        "writer TEXT NOT NULL, wall_time TEXT NOT NULL)");
    exec(
        "CREATE TABLE IF NOT EXISTS audit (id INTEGER PRIMARY KEY AUTOINCREMENT, "
        "name TEXT NOT NULL, type TEXT NOT NULL, value TEXT NOT NULL, version INTEGER NOT NULL, "
        "sim_time REAL NOT NULL, wall_time TEXT NOT NULL, writer TEXT NOT NULL, "
        "accepted INTEGER NOT NULL, reason TEXT NOT NULL)");
    select_ = prepare("SELECT type, value, version, sim_time, writer FROM flags WHERE name = ?1");
    upsert_ = prepare(
        "INSERT INTO flags (name, type, value, version, sim_time, writer, wall_time) "
        "VALUES (?1, ?2, ?3, 1, ?4, ?5, ?6) ON CONFLICT(name) DO UPDATE SET type = ?2, "
        "value = ?3, version = version + 1, sim_time = ?4, writer = ?5, wall_time = ?6 "
        "RETURNING version");
    insert_audit_ = prepare(
        "INSERT INTO audit (name, type, value, version, sim_time, wall_time, writer, accepted, "
        "reason) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
    if (site_ != nullptr) {
      exec("BEGIN IMMEDIATE");
      for (const site::DefaultFlag& f : site_->default_flags) {
        if (read(f.name)) continue;
        {
          StatementReset reset{upsert_};
          sqlite3_bind_text(upsert_, 1, f.name.c_str(), -1, SQLITE_TRANSIENT);
          sqlite3_bind_text(upsert_, 2, stored_type(f.initial), -1, SQLITE_STATIC);
          const std::string text = common::to_string(f.initial);
          sqlite3_bind_text(upsert_, 3, text.c_str(), -1, SQLITE_TRANSIENT);
          sqlite3_bind_double(upsert_, 4, 0.0);
          sqlite3_bind_text(upsert_, 5, "site", -1, SQLITE_STATIC);
          const std::string wall = wall_clock_();
          sqlite3_bind_text(upsert_, 6, wall.c_str(), -1, SQLITE_TRANSIENT);
          if (sqlite3_step(upsert_) != SQLITE_ROW) fail("seeding " + f.name);
        }
        append_audit(f.name, f.initial, 1, 0.0, "site", true, "");
      }
      exec("COMMIT");
    }
  } catch (...) {
    sqlite3_finalize(select_);
    sqlite3_finalize(upsert_);
    sqlite3_finalize(insert_audit_);
    sqlite3_close(db_);
    throw;
  }
}

SqliteGlobalBlackboard::~SqliteGlobalBlackboard() {
  sqlite3_finalize(select_);
  sqlite3_finalize(upsert_);
  sqlite3_finalize(insert_audit_);
  sqlite3_close(db_);
}

void SqliteGlobalBlackboard::fail(const std::string& what) const {
  throw std::runtime_error(path_ + ": " + what + ": " + sqlite3_errmsg(db_));
}

void SqliteGlobalBlackboard::exec(const char* sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(path_ + ": " + message + " (in: " + sql + ")");
  }
}

sqlite3_stmt* SqliteGlobalBlackboard::prepare(const char* sql) const {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, &s, nullptr) != SQLITE_OK) {
    fail("preparing a statement");
  }
  return s;
}

std::optional<FlagRecord> SqliteGlobalBlackboard::read(std::string_view flag) {
  StatementReset reset{select_};
  sqlite3_bind_text(select_, 1, flag.data(), static_cast<int>(flag.size()), SQLITE_STATIC);
  const int rc = sqlite3_step(select_);
  if (rc == SQLITE_DONE) return std::nullopt;
  if (rc != SQLITE_ROW) fail("reading " + std::string(flag));
  FlagRecord r;
  r.value = stored_value(column_text(select_, 0), column_text(select_, 1));
  r.version = sqlite3_column_int64(select_, 2);
  r.sim_time = sqlite3_column_double(select_, 3);
  r.writer = column_text(select_, 4);
  return r;
}

void SqliteGlobalBlackboard::append_audit(std::string_view flag, const Value& value,
                                          std::int64_t version, double sim_time,
                                          std::string_view writer, bool accepted,
                                          const std::string& reason) {
  StatementReset reset{insert_audit_};
  const std::string text = common::to_string(value);
  const std::string wall = wall_clock_();
  sqlite3_bind_text(insert_audit_, 1, flag.data(), static_cast<int>(flag.size()), SQLITE_STATIC);
  sqlite3_bind_text(insert_audit_, 2, stored_type(value), -1, SQLITE_STATIC);
  sqlite3_bind_text(insert_audit_, 3, text.c_str(), -1, SQLITE_STATIC);
  sqlite3_bind_int64(insert_audit_, 4, version);
  sqlite3_bind_double(insert_audit_, 5, sim_time);
  sqlite3_bind_text(insert_audit_, 6, wall.c_str(), -1, SQLITE_STATIC);
  sqlite3_bind_text(insert_audit_, 7, writer.data(), static_cast<int>(writer.size()),
                    SQLITE_STATIC);
  sqlite3_bind_int(insert_audit_, 8, accepted ? 1 : 0);
  sqlite3_bind_text(insert_audit_, 9, reason.c_str(), -1, SQLITE_STATIC);
  if (sqlite3_step(insert_audit_) != SQLITE_DONE) fail("appending to the audit table");
}

std::optional<std::string> SqliteGlobalBlackboard::write(std::string_view flag, const Value& value,
                                                         std::string_view writer, double sim_time) {
  exec("BEGIN IMMEDIATE");
  try {
    std::optional<std::string> refusal;
    if (site_ != nullptr) refusal = site_->write_refusal(writer, flag, value);
    std::int64_t version = 0;
    if (!refusal) {
      StatementReset reset{upsert_};
      const std::string text = common::to_string(value);
      const std::string wall = wall_clock_();
      sqlite3_bind_text(upsert_, 1, flag.data(), static_cast<int>(flag.size()), SQLITE_STATIC);
      sqlite3_bind_text(upsert_, 2, stored_type(value), -1, SQLITE_STATIC);
      sqlite3_bind_text(upsert_, 3, text.c_str(), -1, SQLITE_STATIC);
      sqlite3_bind_double(upsert_, 4, sim_time);
      sqlite3_bind_text(upsert_, 5, writer.data(), static_cast<int>(writer.size()), SQLITE_STATIC);
      sqlite3_bind_text(upsert_, 6, wall.c_str(), -1, SQLITE_STATIC);
      if (sqlite3_step(upsert_) != SQLITE_ROW) fail("writing " + std::string(flag));
      version = sqlite3_column_int64(upsert_, 0);
    }
    append_audit(flag, value, version, sim_time, writer, !refusal, refusal.value_or(""));
    exec("COMMIT");
    return refusal;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<AuditEntry> SqliteGlobalBlackboard::audit() const {
  sqlite3_stmt* s = prepare(
      "SELECT name, type, value, version, sim_time, writer, accepted, reason FROM audit "
      "ORDER BY id");
  std::vector<AuditEntry> out;
  while (sqlite3_step(s) == SQLITE_ROW) {
    AuditEntry e;
    e.flag = column_text(s, 0);
    e.value = stored_value(column_text(s, 1), column_text(s, 2));
    e.version = sqlite3_column_int64(s, 3);
    e.sim_time = sqlite3_column_double(s, 4);
    e.writer = column_text(s, 5);
    e.accepted = sqlite3_column_int(s, 6) != 0;
    e.reason = column_text(s, 7);
    out.push_back(std::move(e));
  }
  sqlite3_finalize(s);
  return out;
}

}  // namespace tandem::executor
