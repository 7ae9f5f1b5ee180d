#pragma once
// Running a helper program (Graphviz' `dot`, the `tamp` binary in end-to-end tests) from an
// argument vector, never through a shell: a file name is passed as one argument whatever
// characters it holds, so it can neither break the command nor inject another one.
#include <string>
#include <vector>

namespace tamp::common {

struct ProcessResult {
  bool started = false;    ///< false when the program could not be run (e.g. not on the PATH)
  int exit_code = -1;      ///< the program's exit status; -1 when a signal ended it
  int term_signal = 0;     ///< the signal that ended it (SIGKILL after a timeout); 0: none
  bool timed_out = false;  ///< killed because it outlived `timeout_s`
};

/// Runs argv[0], looked up on the PATH, with `argv`, and waits for it. A non-empty
/// `stdout_path` / `stderr_path` receives that stream (truncated first); empty inherits ours.
/// With `timeout_s` > 0 the program is killed (SIGKILL, which it cannot catch or ignore) once it
/// has run that long, so a hung child cannot hang its caller.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& stdout_path = "",
                         const std::string& stderr_path = "", double timeout_s = 0);

/// For a child that must not outlive the process that started it (a sweep's isolated run, when
/// the sweep is ended by SIGTERM or SIGKILL, which it cannot pass on): asks the kernel to kill
/// this process when its parent dies (Linux's PR_SET_PDEATHSIG). Returns false when the parent
/// `parent_pid` is gone already, so the request came too late and the caller should stop.
bool endWithParent(long parent_pid);

}  // namespace tamp::common
