#pragma once
// What the tests of `tandem execute` share: temporary paths, result.json's accepted flag
// changes, scenario 6 planned, UDP links on the loopback and `tandem ecu` in a process
// of its own.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace tandem::execute_test {

using cli_test::CliRun;
using cli_test::tandem;

inline std::string temp_path(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / name).string();
}

inline nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

inline std::vector<std::pair<std::string, std::string>> accepted_changes(
    const nlohmann::json& result) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : result.at("flag_changes")) {
    if (f.at("accepted").get<bool>())
      out.emplace_back(f.at("flag").get<std::string>(), f.at("value").get<std::string>());
  }
  return out;
}

// The paper's scenario 6, planned into `dir`.
inline CliRun plan_scenario_six(const std::string& dir) {
  return tandem(
      "plan \"Excavate the soil once and transport it to the dumping site using a dump "
      "truck.\" -o " +
      dir);
}

// A free UDP port on 127.0.0.1 (bound and released; the test's own ports only).
inline int free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t size = sizeof a;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &size) != 0)
    return -1;
  close(fd);
  return ntohs(a.sin_port);
}

// The two ends of one UDP link on the loopback: what `tandem ecu` and `tandem execute`
// are each given as --bus.
struct BusPair {
  int ecu_port = free_udp_port(), controller_port = free_udp_port();
  std::string ecu = "udp://127.0.0.1:" + std::to_string(ecu_port) +
                    ",127.0.0.1:" + std::to_string(controller_port);
  std::string controller = "udp://127.0.0.1:" + std::to_string(controller_port) +
                           ",127.0.0.1:" + std::to_string(ecu_port);
  [[nodiscard]] bool ok() const { return ecu_port > 0 && controller_port > 0; }
};

// `tandem SUBCOMMAND ARGS...` in a process of its own, its output to `log`.
class TandemProcess {
 public:
  TandemProcess(const std::string& subcommand, const std::vector<std::string>& args,
                const std::string& log) {
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      std::vector<char*> argv{const_cast<char*>(TANDEM_BINARY),
                              const_cast<char*>(subcommand.c_str())};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(TANDEM_BINARY, argv.data());
      _exit(127);
    }
  }
  /// Sends `signal` (SIGTERM: stop; SIGKILL: a crash) if it still runs and waits for
  /// it; its exit code, -1 when a signal ended it.
  int stop(int signal = SIGTERM) {
    if (pid_ <= 0) return -1;
    kill(pid_, signal);
    return wait();
  }
  /// Waits for it to end by itself; its exit code, -1 when a signal ended it.
  int wait() {
    if (pid_ <= 0) return -1;
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~TandemProcess() { stop(); }
  TandemProcess(const TandemProcess&) = delete;
  TandemProcess& operator=(const TandemProcess&) = delete;

 private:
  pid_t pid_ = -1;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace tandem::execute_test
