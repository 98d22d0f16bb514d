// src/cli/batch_process.hpp — (internal to the CLI) runs commands as child processes, at
// most N at once, for `certmesh batch`.
//
// Why processes (not threads): an input that crashes, exhausts memory or hits a limit ends
// only its own process; every other input still runs, and the peak memory of each input is
// its own process's (wait4's ru_maxrss), not a share of one address space.
//
//   start: posix_spawn(argv), stdin and stdout /dev/null, stderr to the task's log file
//   wait:  SIGCHLD stays blocked in the parent and is taken with sigtimedwait (no handler,
//          no lost wake-up), children reaped with wait4(WNOHANG); tick() about once a second
//
// Children are started in task order; `done` is called in the order they end.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace certmesh::cli {

struct ProcessTask {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::string log;                // its standard error goes here
};

struct ProcessEnd {
  std::size_t task = 0;
  int exit_code = 0;       // when it exited
  int signal = 0;          // when a signal ended it (exit_code then meaningless)
  bool spawn_failed = false;
  std::string spawn_error;
  long long wall_ms = 0;
  long long peak_rss_kib = 0;
};

void run_processes(const std::vector<ProcessTask>& tasks, int jobs, const std::function<void(const ProcessEnd&)>& done,
                   const std::function<void()>& tick);

// The path of the running executable (/proc/self/exe), so that children run the same build.
std::string own_executable();

}  // namespace certmesh::cli
