#include "tests/support/postgres_server.hpp"

#include <arpa/inet.h>
#include <libpq-fe.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tandem::testing {
namespace {

// A port no one listens on now (the kernel's pick for an ephemeral bind).
int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof a;
  if (s < 0 || ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n) != 0) {
    if (s >= 0) ::close(s);
    throw std::runtime_error("cannot find a free port on 127.0.0.1");
  }
  const int port = ntohs(a.sin_port);
  ::close(s);
  return port;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

PostgresServer::PostgresServer() {
  char pattern[] = "/tmp/tandem-pg-XXXXXX";
  if (::mkdtemp(pattern) == nullptr) throw std::runtime_error("cannot make a temporary directory");
  dir_ = pattern;
  if (::geteuid() == 0) {
    // initdb refuses root; the server's files belong to the user it runs as.
    const passwd* pg = ::getpwnam("postgres");
    if (pg == nullptr)
      throw std::runtime_error(
          "running as root and there is no 'postgres' user to run the "
          "server as (scripts/install-deps.sh installs PostgreSQL)");
    if (::chown(dir_.c_str(), pg->pw_uid, pg->pw_gid) != 0)
      throw std::runtime_error("cannot hand " + dir_ + " to the postgres user");
  }
  run_tool(std::string(TANDEM_PG_BINDIR) + "/initdb -D " + dir_ + "/data -U " + kAdmin +
           " --auth=trust -E UTF8 --no-sync");
  // Tests run in parallel processes: another may take the port between the pick and
  // the server's bind, so a failed start tries another.
  for (int attempt = 1;; ++attempt) {
    port_ = free_port();
    try {
      start();
      return;
    } catch (const std::runtime_error&) {
      if (attempt == 3) throw;
    }
  }
}

PostgresServer::~PostgresServer() {
  try {
    if (running_) stop();
  } catch (...) {
    // A server that will not stop dies with its directory below.
  }
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

void PostgresServer::run_tool(const std::string& command) const {
  const std::string as = ::geteuid() == 0 ? "runuser -u postgres -- " : "";
  const std::string log = dir_ + "/tool.log";
  const std::string line = as + command + " > " + log + " 2>&1";
  if (std::system(line.c_str()) != 0)
    throw std::runtime_error("'" + command + "' failed:\n" + read_all(log) +
                             read_all(dir_ + "/server.log"));
}

void PostgresServer::start() {
  // No durability to wait for: the data dies with the test.
  run_tool(std::string(TANDEM_PG_BINDIR) + "/pg_ctl -D " + dir_ + "/data -l " + dir_ +
           "/server.log -w -t 60 -o \"-p " + std::to_string(port_) + " -k " + dir_ +
           " -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off"
           " -c full_page_writes=off\" start");
  running_ = true;
}

void PostgresServer::stop() {
  run_tool(std::string(TANDEM_PG_BINDIR) + "/pg_ctl -D " + dir_ + "/data -m fast -w -t 60 stop");
  running_ = false;
}

std::string PostgresServer::uri(const std::string& database, const std::string& user) const {
  return "postgres://" + user + "@127.0.0.1:" + std::to_string(port_) + "/" + database;
}

std::string PostgresServer::create_database() {
  const std::string name = "test_" + std::to_string(++databases_);
  PGconn* c = PQconnectdb(uri("postgres").c_str());
  const bool connected = PQstatus(c) == CONNECTION_OK;
  PGresult* r = connected ? PQexec(c, ("CREATE DATABASE " + name).c_str()) : nullptr;
  const bool created = r != nullptr && PQresultStatus(r) == PGRES_COMMAND_OK;
  const std::string error = PQerrorMessage(c);
  PQclear(r);
  PQfinish(c);
  if (!created) throw std::runtime_error("cannot create database " + name + ": " + error);
  return name;
}

}  // namespace tandem::testing
