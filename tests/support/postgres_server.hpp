#pragma once
// A real PostgreSQL server for tests: initdb in a fresh temporary directory, started on
// a free port of 127.0.0.1 (and a socket in that directory), stopped and removed when
// the object goes. Run as root, the server runs as the `postgres` user, as initdb
// insists. Trust authentication: any role may connect as itself without a password,
// which is what lets a test act as a machine's role with hand-written SQL.

#include <string>

namespace tandem::testing {

class PostgresServer {
 public:
  /// Throws std::runtime_error with the tools' output when the server cannot start.
  PostgresServer();
  ~PostgresServer();
  PostgresServer(const PostgresServer&) = delete;
  PostgresServer& operator=(const PostgresServer&) = delete;

  /// The superuser every test connects as to set up.
  static constexpr const char* kAdmin = "tandem_admin";

  /// A new, empty database; its name.
  std::string create_database();
  /// postgres://USER@127.0.0.1:PORT/DB
  [[nodiscard]] std::string uri(const std::string& database,
                                const std::string& user = kAdmin) const;
  [[nodiscard]] int port() const { return port_; }

  /// Stops the server (fast shutdown: connections are closed) and starts it again, on
  /// the same port and data.
  void stop();
  void start();

 private:
  void run_tool(const std::string& command) const;

  std::string dir_;
  int port_ = 0;
  int databases_ = 0;
  bool running_ = false;
};

}  // namespace tandem::testing
