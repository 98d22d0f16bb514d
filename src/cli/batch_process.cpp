// Implementation of src/cli/batch_process.hpp (POSIX: posix_spawn, wait4, sigtimedwait).
#include "batch_process.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <map>
#include <spawn.h>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace certmesh::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Blocks SIGCHLD for the lifetime of the object (restored afterwards).
class BlockChildSignal {
 public:
  BlockChildSignal() {
    sigemptyset(&chld_);
    sigaddset(&chld_, SIGCHLD);
    sigprocmask(SIG_BLOCK, &chld_, &old_);
  }
  ~BlockChildSignal() { sigprocmask(SIG_SETMASK, &old_, nullptr); }
  const sigset_t& child() const { return chld_; }
  const sigset_t& old() const { return old_; }

 private:
  sigset_t chld_, old_;
};

struct Running {
  std::size_t task;
  Clock::time_point start;
};

// Starts one task; the child gets the parent's original signal mask back.
pid_t spawn(const ProcessTask& t, const sigset_t& mask, std::string& error) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, t.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setsigmask(&attr, &mask);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> argv;
  for (const std::string& a : t.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    error = "cannot start " + t.argv[0] + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

}  // namespace

std::string own_executable() {
  std::vector<char> buf(4096);
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw std::runtime_error("batch: cannot find the certmesh executable (/proc/self/exe)");
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

void run_processes(const std::vector<ProcessTask>& tasks, int jobs, const std::function<void(const ProcessEnd&)>& done,
                   const std::function<void()>& tick) {
  const BlockChildSignal blocked;
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  auto last_tick = Clock::now();
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && running.size() < static_cast<std::size_t>(jobs)) {
      std::string error;
      const pid_t pid = spawn(tasks[next], blocked.old(), error);
      if (pid < 0) {
        ProcessEnd e;
        e.task = next;
        e.spawn_failed = true;
        e.spawn_error = error;
        done(e);
      } else {
        running[pid] = {next, Clock::now()};
      }
      ++next;
    }
    bool reaped = false;
    for (;;) {
      int status = 0;
      rusage ru{};
      const pid_t pid = wait4(-1, &status, WNOHANG, &ru);
      if (pid <= 0) break;
      auto it = running.find(pid);
      if (it == running.end()) continue;  // not one of ours
      ProcessEnd e;
      e.task = it->second.task;
      e.wall_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - it->second.start).count();
      e.peak_rss_kib = ru.ru_maxrss;  // Linux: kibibytes
      if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
      else e.exit_code = WEXITSTATUS(status);
      running.erase(it);
      done(e);
      reaped = true;
    }
    if (!reaped && !running.empty()) {
      const timespec one_second{1, 0};
      sigtimedwait(&blocked.child(), nullptr, &one_second);  // a child ended, or the tick
    }
    if (Clock::now() - last_tick >= std::chrono::seconds(1) || reaped) {
      last_tick = Clock::now();
      tick();
    }
  }
}

}  // namespace certmesh::cli
