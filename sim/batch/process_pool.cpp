#include "sim/batch/process_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <map>
#include <stdexcept>

namespace smartobj::sim::batch {

namespace {

pid_t start(const Task& task, pid_t parent) {
  std::vector<char*> argv;
  for (const std::string& a : task.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(126);  // the parent died before prctl took effect
    const int fd = ::open(task.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    ::execv(argv[0], argv.data());
    const char msg[] = "cannot execute the worker\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  return pid;
}

}  // namespace

void run_tasks(const std::vector<Task>& tasks, int jobs, const std::function<void(const TaskResult&)>& on_done) {
  if (jobs < 1) jobs = 1;
  const pid_t self = ::getpid();
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && running.size() < static_cast<std::size_t>(jobs)) {
      running[start(tasks[next], self)] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    TaskResult r;
    r.index = it->second;
    running.erase(it);
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    on_done(r);
  }
}

std::string self_executable() {
  // Exec "/proc/self/exe" itself rather than the path it points to: a forked child's /proc/self/exe is the
  // parent's binary even if that file has since been rebuilt or deleted, so every run of a batch uses the
  // same program as the batch that started it.
  char buf[PATH_MAX];
  if (::readlink("/proc/self/exe", buf, sizeof buf - 1) <= 0)
    throw std::runtime_error("cannot find the running executable (/proc/self/exe)");
  return "/proc/self/exe";
}

}  // namespace smartobj::sim::batch
