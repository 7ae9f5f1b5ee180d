#include "tamp/common/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <thread>

extern char** environ;

namespace tamp::common {
namespace {

/// posix_spawn_file_actions_t with its destroy on every path out.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

}  // namespace

ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& stdout_path,
                         const std::string& stderr_path, double timeout_s) {
  ProcessResult result;
  if (argv.empty()) return result;
  FileActions actions;
  const int flags = O_WRONLY | O_CREAT | O_TRUNC;
  if (!stdout_path.empty())
    posix_spawn_file_actions_addopen(actions.get(), 1, stdout_path.c_str(), flags, 0644);
  if (!stderr_path.empty())
    posix_spawn_file_actions_addopen(actions.get(), 2, stderr_path.c_str(), flags, 0644);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], actions.get(), nullptr, args.data(), environ) != 0) return result;
  int status = 0;
  if (timeout_s > 0) {
    // Polled: waitpid has no timeout, and a SIGALRM or SIGCHLD handler would be process-wide
    // state a library must not take over. The poll interval grows to 20 ms, a small cost
    // against runs of seconds.
    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    auto pause = std::chrono::microseconds(200);
    for (;;) {
      const pid_t done = waitpid(pid, &status, WNOHANG);
      if (done == pid) break;
      if (done < 0 && errno != EINTR) return result;
      if (Clock::now() >= deadline) {
        kill(pid, SIGKILL);
        result.timed_out = true;
        while (waitpid(pid, &status, 0) < 0)
          if (errno != EINTR) return result;
        break;
      }
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(20'000));
    }
  } else {
    while (waitpid(pid, &status, 0) < 0)
      if (errno != EINTR) return result;
  }
  // glibc's posix_spawnp reports a program it cannot execute as an error above, not as 127.
  result.started = true;
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.term_signal = WTERMSIG(status);
  return result;
}

bool endWithParent(long parent_pid) {
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) return true;  // not Linux: nothing more to do
  // The parent may have died before the request: the process was then adopted already.
  return getppid() == static_cast<pid_t>(parent_pid);
}

}  // namespace tamp::common
