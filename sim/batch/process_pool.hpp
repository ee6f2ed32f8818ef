#pragma once
// Runs commands as child processes, at most `jobs` at a time. Each run of a batch is its own process
// (fork + exec of the smartobj binary): a crash, an abort or a leak in one run cannot take the batch or
// its other runs down, and no state can be shared between runs by accident.
#include <functional>
#include <string>
#include <vector>

namespace smartobj::sim::batch {

struct Task {
  std::vector<std::string> argv;  // argv[0] is the executable path
  std::string log_path;           // the child's stdout and stderr go here
};

struct TaskResult {
  std::size_t index = 0;  // into the task list
  int exit_code = -1;     // -1 when killed by a signal
  int signal = 0;
  bool ok() const { return exit_code == 0; }
};

// Starts tasks in list order; calls on_done as each finishes (in completion order: the caller must not let
// that order reach any output). Children get SIGKILL if this process dies, so a killed batch leaves no workers.
void run_tasks(const std::vector<Task>& tasks, int jobs, const std::function<void(const TaskResult&)>& on_done);

// "/proc/self/exe", to re-launch this very binary as a worker (checked to exist).
std::string self_executable();

}  // namespace smartobj::sim::batch
