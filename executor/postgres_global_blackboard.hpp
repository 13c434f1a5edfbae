#pragma once
// PostgreSQL backend of the Global Blackboard: the site-wide store, for one executor
// per machine on its own computer and a sensing process on another. The database
// enforces who writes what (a role per writer; see postgres_schema.cpp), pushes every
// change with LISTEN/NOTIFY, and keeps versions and the audit log.
//
// Reads come from a local copy kept current by notifications, and re-read whole at
// least every `resync_s` and after every reconnect, so a lost notification costs at
// most that long. While the server cannot be reached reads fail (a gate on a flag
// reads false, so a reactive sequence halts its action) and the connection is retried
// in the background of each call; writes retry with backoff and report a write not
// confirmed as not written.

#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "executor/global_blackboard.hpp"

struct pg_conn;

namespace tandem::executor {

struct PostgresBlackboardOptions {
  /// How long a write keeps retrying a lost connection before it reports that it was
  /// not written. Writes after one that gave up try once, until the connection is back.
  double write_retry_s = 2.0;
  /// The whole table is re-read at least this often, whatever notifications said.
  double resync_s = 1.0;
};

class PostgresGlobalBlackboard final : public GlobalBlackboard {
 public:
  /// Connects to `uri` (postgres://USER@HOST:PORT/DB or any libpq connection string),
  /// applies the schema's migrations the database lacks (refusing one newer than this
  /// build) and starts listening. Throws std::runtime_error naming the server when it
  /// cannot connect or set up.
  explicit PostgresGlobalBlackboard(const std::string& uri, PostgresBlackboardOptions options = {});
  ~PostgresGlobalBlackboard() override;
  PostgresGlobalBlackboard(const PostgresGlobalBlackboard&) = delete;
  PostgresGlobalBlackboard& operator=(const PostgresGlobalBlackboard&) = delete;

  [[nodiscard]] std::optional<FlagRecord> read(std::string_view flag) override;
  /// As the database decides: nullopt once committed; its refusal; or one that
  /// is_not_written() recognises when the server could not be reached within
  /// `write_retry_s` (the write may be made again).
  [[nodiscard]] std::optional<std::string> write(std::string_view flag, const Value& value,
                                                 std::string_view writer, double sim_time) override;
  /// The audit log, read from the server. Throws std::runtime_error when it cannot be.
  [[nodiscard]] std::vector<AuditEntry> audit() const override;
  /// The audit log's length; the last one known while the server cannot be reached.
  [[nodiscard]] std::size_t audit_size() const override;

  /// Installs `site`'s write permissions in the database (each machine's, each default
  /// flag's owner, the reset policy), creates a login role for every writer that has
  /// none, and seeds missing default flags (writer "site"). Needs a role that owns the
  /// schema and may create roles. Replaces what an earlier install said.
  void install_site(const site::Site& site);

  /// Waits up to `timeout_s` for a change another connection made; true when one came
  /// (the local copy holds it).
  [[nodiscard]] bool wait_for_change(double timeout_s);
  /// Whether the connection is up now.
  [[nodiscard]] bool connected() const;
  /// The server and role, for messages (never the password).
  [[nodiscard]] const std::string& describe() const { return description_; }
  /// Times the connection was lost and made again.
  [[nodiscard]] int reconnects() const { return reconnects_; }

 private:
  using Clock = std::chrono::steady_clock;
  /// Rolls back and throws `what` with the server's error.
  [[noreturn]] void abort_transaction(const std::string& what);
  /// Begins a transaction holding the schema's advisory lock.
  void begin_locked();
  void set_up_schema();
  void listen_and_resync_or_throw();
  [[nodiscard]] bool listen_and_resync();
  [[nodiscard]] bool resync();
  [[nodiscard]] bool consume_input();
  [[nodiscard]] bool ensure_current();
  [[nodiscard]] bool reconnect();
  /// Applies the notifications that arrived; how many.
  int drain_notifications();
  void remember(const std::string& name, FlagRecord record);

  pg_conn* conn_ = nullptr;
  PostgresBlackboardOptions options_;
  std::string description_;
  std::string request_prefix_;
  std::uint64_t requests_ = 0;
  std::map<std::string, FlagRecord, std::less<>> cache_;
  bool cache_valid_ = false;
  Clock::time_point last_sync_{};
  Clock::time_point next_reconnect_{};
  std::chrono::milliseconds reconnect_backoff_{50};
  int reconnects_ = 0;
  bool unreachable_ = false;  ///< a write gave up since the connection was last good
  mutable std::size_t last_audit_size_ = 0;
};

}  // namespace tandem::executor
