#include "executor/postgres_global_blackboard.hpp"

#include <libpq-fe.h>
#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "executor/postgres_schema.hpp"
#include "executor/stored_value.hpp"
#include "site/site.hpp"

namespace tandem::executor {
namespace {

struct ResultDeleter {
  void operator()(PGresult* r) const { PQclear(r); }
};
using Result = std::unique_ptr<PGresult, ResultDeleter>;

std::string error_of(pg_conn* conn) {
  std::string e = conn != nullptr ? PQerrorMessage(conn) : "out of memory";
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  return e;
}

bool ok(const Result& r) {
  const ExecStatusType s = r ? PQresultStatus(r.get()) : PGRES_FATAL_ERROR;
  return s == PGRES_COMMAND_OK || s == PGRES_TUPLES_OK;
}

// Without parameters, the simple protocol: a migration is several statements.
Result run(pg_conn* conn, const std::string& sql, const std::vector<std::string>& params = {}) {
  if (params.empty()) return Result(PQexec(conn, sql.c_str()));
  std::vector<const char*> values;
  values.reserve(params.size());
  for (const std::string& p : params) values.push_back(p.c_str());
  return Result(PQexecParams(conn, sql.c_str(), static_cast<int>(values.size()), nullptr,
                             values.data(), nullptr, nullptr, 0));
}

std::string text_at(const PGresult* r, int row, int column) {
  return PQgetisnull(r, row, column) ? std::string() : std::string(PQgetvalue(r, row, column));
}

std::string decimal(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// A site glob ('*' any run of characters) as a LIKE pattern with '\' as its escape.
std::string like_of_glob(const std::string& glob) {
  std::string out;
  for (const char c : glob) {
    if (c == '*') {
      out += '%';
    } else {
      if (c == '%' || c == '_' || c == '\\') out += '\\';
      out += c;
    }
  }
  return out;
}

std::string array_literal(const std::vector<std::string>& items) {
  std::string out = "{";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += i == 0 ? "\"" : ",\"";
    for (const char c : items[i]) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    out += '"';
  }
  return out + "}";
}

// Unique among every process that writes to the database: host, process and a random
// draw, so a retried request is recognised and no two writers' requests collide.
std::string new_request_prefix() {
  char host[64] = "host";
  (void)gethostname(host, sizeof host - 1);
  std::random_device device;
  const std::uint64_t draw = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%s:%d:%016llx:", host, static_cast<int>(getpid()),
                static_cast<unsigned long long>(draw));
  return buffer;
}

}  // namespace

PostgresGlobalBlackboard::PostgresGlobalBlackboard(const std::string& uri,
                                                   PostgresBlackboardOptions options)
    : options_(options), request_prefix_(new_request_prefix()) {
  // The URI's own settings win over these defaults (later keywords override earlier).
  const char* keys[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* values[] = {"2", "tandem", uri.c_str(), nullptr};
  conn_ = PQconnectdbParams(keys, values, 1);
  if (conn_ == nullptr || PQstatus(conn_) != CONNECTION_OK) {
    const std::string why = error_of(conn_);
    PQfinish(conn_);
    conn_ = nullptr;
    throw std::runtime_error("cannot connect to the Global Blackboard database: " + why);
  }
  description_ = std::string("postgres ") + PQhost(conn_) + ":" + PQport(conn_) + "/" +
                 PQdb(conn_) + " as " + PQuser(conn_);
  try {
    set_up_schema();
    listen_and_resync_or_throw();
  } catch (...) {
    PQfinish(conn_);
    conn_ = nullptr;
    throw;
  }
}

PostgresGlobalBlackboard::~PostgresGlobalBlackboard() { PQfinish(conn_); }

void PostgresGlobalBlackboard::abort_transaction(const std::string& what) {
  const std::string why = error_of(conn_);
  (void)run(conn_, "ROLLBACK");
  throw std::runtime_error(description_ + ": " + what + ": " + why);
}

void PostgresGlobalBlackboard::begin_locked() {
  // One process migrates or installs at a time; the others wait here, then find it done.
  if (!ok(run(conn_, "BEGIN"))) abort_transaction("cannot begin a transaction");
  if (!ok(run(conn_,
              "SELECT pg_advisory_xact_lock(" + std::to_string(postgres::kMigrationLock) + ")")))
    abort_transaction("cannot take the schema's lock");
}

void PostgresGlobalBlackboard::set_up_schema() {
  const auto fail = [&](const std::string& what) { abort_transaction(what); };
  begin_locked();
  Result exists = run(conn_, "SELECT to_regclass('tandem.schema_version') IS NOT NULL");
  if (!ok(exists)) fail("cannot look for the tandem schema");
  int version = 0;
  if (text_at(exists.get(), 0, 0) == "t") {
    Result v = run(conn_, "SELECT max(version) FROM tandem.schema_version");
    if (!ok(v)) fail("cannot read the schema version");
    // Each migration's transaction ends by recording the version it reached.
    version = std::stoi(text_at(v.get(), 0, 0).empty() ? "0" : text_at(v.get(), 0, 0));
  }
  if (version > postgres::kSchemaVersion) {
    (void)run(conn_, "ROLLBACK");
    throw std::runtime_error(description_ + ": the database's tandem schema is version " +
                             std::to_string(version) + ", newer than this build's (" +
                             std::to_string(postgres::kSchemaVersion) +
                             "): upgrade tandem before using it");
  }
  const std::vector<const char*>& steps = postgres::migrations();
  for (int k = version; k < postgres::kSchemaVersion; ++k) {
    if (!ok(run(conn_, steps[static_cast<std::size_t>(k)]))) {
      const bool denied = error_of(conn_).find("permission denied") != std::string::npos;
      fail("cannot apply schema migration " + std::to_string(k + 1) +
           (denied ? " (a role that may create the schema must connect first: tandem "
                     "blackboard setup)"
                   : ""));
    }
  }
  if (version < postgres::kSchemaVersion &&
      !ok(run(conn_, "UPDATE tandem.schema_version SET version = " +
                         std::to_string(postgres::kSchemaVersion))))
    fail("cannot record the schema version");
  if (!ok(run(conn_, "COMMIT"))) fail("cannot commit the schema");
}

void PostgresGlobalBlackboard::listen_and_resync_or_throw() {
  if (!listen_and_resync())
    throw std::runtime_error(description_ + ": cannot read the flags: " + error_of(conn_));
}

bool PostgresGlobalBlackboard::listen_and_resync() {
  // LISTEN before reading, so no change falls between the read and the first notice.
  return ok(run(conn_, "LISTEN tandem_flags")) && resync();
}

bool PostgresGlobalBlackboard::resync() {
  Result r = run(conn_, "SELECT name, type, value, version, sim_time, writer FROM tandem.flags");
  if (!ok(r)) {
    cache_valid_ = false;
    return false;
  }
  std::map<std::string, FlagRecord, std::less<>> fresh;
  for (int i = 0; i < PQntuples(r.get()); ++i) {
    FlagRecord f;
    f.value = stored_value(text_at(r.get(), i, 1), text_at(r.get(), i, 2));
    f.version = std::stoll(text_at(r.get(), i, 3));
    f.sim_time = std::stod(text_at(r.get(), i, 4));
    f.writer = text_at(r.get(), i, 5);
    fresh[text_at(r.get(), i, 0)] = std::move(f);
  }
  cache_ = std::move(fresh);
  cache_valid_ = true;
  last_sync_ = Clock::now();
  (void)drain_notifications();  // those queued before the read are already in it
  return true;
}

void PostgresGlobalBlackboard::remember(const std::string& name, FlagRecord record) {
  auto it = cache_.find(name);
  if (it == cache_.end()) {
    cache_.emplace(name, std::move(record));
  } else if (record.version > it->second.version) {
    it->second = std::move(record);
  }
}

int PostgresGlobalBlackboard::drain_notifications() {
  int changes = 0;
  while (PGnotify* n = PQnotifies(conn_)) {
    const nlohmann::json j = nlohmann::json::parse(n->extra, nullptr, false);
    PQfreemem(n);
    if (!j.is_object() || !j.contains("name") || !j.contains("version")) {
      cache_valid_ = false;  // not ours or damaged: the next read re-reads everything
      continue;
    }
    FlagRecord f;
    f.value = stored_value(j.value("type", "string"), j.value("value", ""));
    f.version = j.value("version", std::int64_t{0});
    f.sim_time = j.value("sim_time", 0.0);
    f.writer = j.value("writer", "");
    remember(j.value("name", ""), std::move(f));
    ++changes;
  }
  return changes;
}

bool PostgresGlobalBlackboard::connected() const {
  return conn_ != nullptr && PQstatus(conn_) == CONNECTION_OK;
}

bool PostgresGlobalBlackboard::reconnect() {
  const Clock::time_point now = Clock::now();
  if (now < next_reconnect_) return false;
  PQreset(conn_);
  if (PQstatus(conn_) != CONNECTION_OK || !listen_and_resync()) {
    // Retried no sooner than the backoff, which doubles to a second while it fails.
    next_reconnect_ = now + reconnect_backoff_;
    reconnect_backoff_ = std::min(reconnect_backoff_ * 2, std::chrono::milliseconds(1000));
    return false;
  }
  reconnect_backoff_ = std::chrono::milliseconds(50);
  unreachable_ = false;
  ++reconnects_;
  std::fprintf(stderr, "blackboard: reconnected to %s (reconnect %d)\n", description_.c_str(),
               reconnects_);
  return true;
}

bool PostgresGlobalBlackboard::consume_input() {
  if (!connected() || PQconsumeInput(conn_) == 0) return false;
  // A server that shut down sends its farewell and then closes: the close is seen only
  // by a second read, which the socket says is waiting.
  pollfd p{PQsocket(conn_), POLLIN, 0};
  if (::poll(&p, 1, 0) > 0 && PQconsumeInput(conn_) == 0) return false;
  return connected();
}

bool PostgresGlobalBlackboard::ensure_current() {
  if (!consume_input()) {
    if (cache_valid_)
      std::fprintf(stderr, "blackboard: lost the connection to %s: %s\n", description_.c_str(),
                   error_of(conn_).c_str());
    cache_valid_ = false;
    return reconnect();
  }
  (void)drain_notifications();
  if (!cache_valid_ || Clock::now() - last_sync_ > std::chrono::duration<double>(options_.resync_s))
    return resync() || reconnect();
  return true;
}

std::optional<FlagRecord> PostgresGlobalBlackboard::read(std::string_view flag) {
  if (!ensure_current()) return std::nullopt;  // unknown while the server is out of reach
  const auto it = cache_.find(flag);
  if (it == cache_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::string> PostgresGlobalBlackboard::write(std::string_view flag,
                                                           const Value& value,
                                                           std::string_view writer,
                                                           double sim_time) {
  const std::string request = request_prefix_ + std::to_string(++requests_);
  const std::vector<std::string> params = {
      request,           std::string(flag),  stored_type(value), common::to_string(value),
      decimal(sim_time), std::string(writer)};
  // Once a write has waited out a lost server, the next ones try once until the
  // connection is back: a tick thread should not wait the whole bound at every write.
  const Clock::time_point deadline =
      Clock::now() + (unreachable_ ? Clock::duration::zero()
                                   : std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(options_.write_retry_s)));
  std::chrono::milliseconds backoff(10);
  std::string last_error;
  for (;;) {
    if (connected() || reconnect()) {
      Result r = run(conn_,
                     "SELECT out_version, out_refusal FROM tandem.write($1, $2, $3, $4, "
                     "$5::double precision, $6)",
                     params);
      if (ok(r)) {
        unreachable_ = false;
        const std::string refusal = text_at(r.get(), 0, 1);
        if (!PQgetisnull(r.get(), 0, 1)) return refusal;
        FlagRecord f;
        f.value = value;
        f.version = std::stoll(text_at(r.get(), 0, 0));
        f.sim_time = sim_time;
        f.writer = std::string(writer);
        remember(std::string(flag), std::move(f));
        return std::nullopt;
      }
      last_error = error_of(conn_);
      // The server answered with an error: retrying the same call would get the same.
      if (connected()) return description_ + " refused the call: " + last_error;
      cache_valid_ = false;
    } else {
      last_error = error_of(conn_);
    }
    if (Clock::now() + backoff > deadline) break;
    std::this_thread::sleep_for(backoff);
    backoff = std::min(backoff * 2, std::chrono::milliseconds(500));
  }
  unreachable_ = true;
  char bound[32];
  std::snprintf(bound, sizeof bound, "%.1f", options_.write_retry_s);
  return std::string(kNotWritten) + description_ + " could not be reached within " + bound +
         " s (" + last_error +
         "); the write was not confirmed, and retried writes are "
         "never applied twice";
}

std::vector<AuditEntry> PostgresGlobalBlackboard::audit() const {
  Result r = run(conn_,
                 "SELECT name, type, value, version, sim_time, writer, accepted, reason "
                 "FROM tandem.audit ORDER BY id");
  if (!ok(r))
    throw std::runtime_error(description_ + ": cannot read the audit log: " + error_of(conn_));
  std::vector<AuditEntry> out;
  out.reserve(static_cast<std::size_t>(PQntuples(r.get())));
  for (int i = 0; i < PQntuples(r.get()); ++i) {
    AuditEntry e;
    e.flag = text_at(r.get(), i, 0);
    e.value = stored_value(text_at(r.get(), i, 1), text_at(r.get(), i, 2));
    e.version = std::stoll(text_at(r.get(), i, 3));
    e.sim_time = std::stod(text_at(r.get(), i, 4));
    e.writer = text_at(r.get(), i, 5);
    e.accepted = text_at(r.get(), i, 6) == "t";
    e.reason = text_at(r.get(), i, 7);
    out.push_back(std::move(e));
  }
  last_audit_size_ = out.size();
  return out;
}

std::size_t PostgresGlobalBlackboard::audit_size() const {
  if (!connected()) return last_audit_size_;
  Result r = run(conn_, "SELECT count(*) FROM tandem.audit");
  if (ok(r)) last_audit_size_ = std::stoull(text_at(r.get(), 0, 0));
  return last_audit_size_;
}

bool PostgresGlobalBlackboard::wait_for_change(double timeout_s) {
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(timeout_s));
  for (;;) {
    if (!connected() && !reconnect()) return false;
    if (!consume_input()) {
      cache_valid_ = false;
      continue;
    }
    if (drain_notifications() > 0) return true;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return false;
    pollfd p{PQsocket(conn_), POLLIN, 0};
    (void)::poll(&p, 1, static_cast<int>(left.count()));
  }
}

void PostgresGlobalBlackboard::install_site(const site::Site& site) {
  const auto fail = [&](const std::string& what) { abort_transaction(what); };
  begin_locked();
  std::set<std::string> writers;
  for (const site::Machine& m : site.machines) writers.insert(m.id);
  for (const site::DefaultFlag& d : site.default_flags) writers.insert(d.owner);
  for (const site::WriteRule& w : site.write_rules) writers.insert(w.writer);
  for (const std::string& w : writers) {
    Result found = run(conn_, "SELECT 1 FROM pg_roles WHERE rolname = $1", {w});
    if (!ok(found)) fail("cannot look up role " + w);
    if (PQntuples(found.get()) > 0) continue;
    char* ident = PQescapeIdentifier(conn_, w.c_str(), w.size());
    if (ident == nullptr) fail("cannot quote the role name " + w);
    const std::string sql = std::string("CREATE ROLE ") + ident + " LOGIN";
    PQfreemem(ident);
    if (!ok(run(conn_, sql))) fail("cannot create the role of " + w);
  }
  if (!ok(run(conn_, "DELETE FROM tandem.write_grants")) ||
      !ok(run(conn_, "DELETE FROM tandem.default_flags")) ||
      !ok(run(conn_, "DELETE FROM tandem.machines")) ||
      !ok(run(conn_, "UPDATE tandem.settings SET machines_reset_default_flags = $1",
              {site.machines_reset_default_flags ? "true" : "false"})))
    fail("cannot replace the permissions");
  for (const site::WriteRule& w : site.write_rules) {
    std::vector<std::string> vals;
    if (w.values) {
      for (const common::FlagValue& v : *w.values)
        vals.push_back(std::string(stored_type(v)) + ":" + common::to_string(v));
    }
    for (const std::string& p : w.patterns) {
      Result r =
          w.values ? run(conn_,
                         "INSERT INTO tandem.write_grants (writer, pattern, vals) "
                         "VALUES ($1, $2, $3::text[])",
                         {w.writer, like_of_glob(p), array_literal(vals)})
                   : run(conn_, "INSERT INTO tandem.write_grants (writer, pattern) VALUES ($1, $2)",
                         {w.writer, like_of_glob(p)});
      if (!ok(r)) fail("cannot grant " + w.writer + " " + p);
    }
  }
  for (const site::Machine& m : site.machines) {
    if (!ok(run(conn_, "INSERT INTO tandem.machines (id) VALUES ($1)", {m.id})))
      fail("cannot record machine " + m.id);
  }
  for (const site::DefaultFlag& d : site.default_flags) {
    if (!ok(run(conn_, "INSERT INTO tandem.default_flags (name, owner) VALUES ($1, $2)",
                {d.name, d.owner})))
      fail("cannot record default flag " + d.name);
    const std::vector<std::string> row = {d.name, stored_type(d.initial),
                                          common::to_string(d.initial)};
    Result seeded = run(conn_,
                        "INSERT INTO tandem.flags (name, type, value, version, sim_time, writer) "
                        "VALUES ($1, $2, $3, 1, 0, 'site') ON CONFLICT (name) DO NOTHING "
                        "RETURNING name",
                        row);
    if (!ok(seeded)) fail("cannot seed " + d.name);
    if (PQntuples(seeded.get()) == 0) continue;
    if (!ok(run(conn_,
                "INSERT INTO tandem.audit (name, type, value, version, sim_time, writer, "
                "accepted, reason) VALUES ($1, $2, $3, 1, 0, 'site', true, '')",
                row)))
      fail("cannot audit the seed of " + d.name);
    if (!ok(run(conn_,
                "SELECT pg_notify('tandem_flags', json_build_object('name', $1::text, 'type', "
                "$2::text, 'value', $3::text, 'version', 1, 'sim_time', 0, 'writer', "
                "'site')::text)",
                row)))
      fail("cannot announce the seed of " + d.name);
  }
  if (!ok(run(conn_, "COMMIT"))) fail("cannot commit the permissions");
  listen_and_resync_or_throw();
}

}  // namespace tandem::executor
