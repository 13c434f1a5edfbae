#include "apps/process_pool.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

extern char** environ;

namespace tandem::apps {
namespace {

pid_t spawn(const ProcessJob& job) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::vector<std::string> args = {self};
  args.insert(args.end(), job.args.begin(), job.args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = job.log.string();
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

}  // namespace

void run_processes(const std::vector<ProcessJob>& all, int jobs,
                   const std::function<void(std::size_t, const ProcessEnd&)>& done) {
  const std::size_t at_once = static_cast<std::size_t>(std::max(1, jobs));
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, ended = 0;
  while (ended < all.size()) {
    while (running.size() < at_once && next < all.size()) {
      const std::size_t i = next++;
      const pid_t pid = spawn(all[i]);
      if (pid < 0) {
        ++ended;
        done(i, ProcessEnd{127 << 8, {}});
        continue;
      }
      running[pid] = i;
    }
    if (running.empty()) continue;
    ProcessEnd end;
    const pid_t pid = wait4(-1, &end.status, 0, &end.usage);
    if (pid < 0) break;  // no children left to wait for: nothing more will end
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    ++ended;
    done(i, end);
  }
}

std::string describe_status(int status) {
  return WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                             : "exited " + std::to_string(WEXITSTATUS(status));
}

bool fresh_directory(const std::filesystem::path& dir, const char* result) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) std::filesystem::remove(dir / result, ec);
  if (ec) std::cout << dir.string() << ": error: cannot create the directory\n";
  return !ec;
}

void progress(std::size_t done, std::size_t total, const std::string& last) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40s", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, last.c_str());
  if (!isatty(2) || done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace tandem::apps
