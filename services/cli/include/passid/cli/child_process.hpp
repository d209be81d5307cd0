// Child service processes: started with their output in a log file, stopped with SIGINT then
// SIGKILL.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace passid::cli {

/// The executable `name` next to the running binary (`self_dir`), else on PATH; "" when absent.
std::string findExecutable(const std::string& name, const std::string& self_dir);
/// The folder of the running executable (/proc/self/exe).
std::string selfDirectory();
/// The last `lines` lines of a text file ("" when unreadable).
std::string fileTail(const std::string& path, int lines);

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with stdout and stderr appended to `log_path`. The child gets
  /// SIGTERM if passid dies (PR_SET_PDEATHSIG) and runs in its own process group, so a Ctrl-C
  /// reaches passid alone and passid stops the children in order. Throws on failure.
  ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();  ///< stop() when still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  const std::string& logPath() const { return log_path_; }
  pid_t pid() const { return pid_; }
  bool running() const { return !status_.has_value(); }
  /// Non-blocking: true when the child has exited (its status is then kept).
  bool poll();
  /// Exit code, or 128 + signal; only once exited.
  int exitCode() const;
  /// "exit code N" or "killed by signal S".
  std::string describeExit() const;

  void sendSignal(int sig) const;
  /// Waits up to `timeout` for the exit; true when it exited.
  bool waitFor(std::chrono::milliseconds timeout);
  /// SIGINT, waits up to `grace`, then SIGKILL and waits. Returns true when it exited on SIGINT.
  bool stop(std::chrono::milliseconds grace = std::chrono::seconds(5));

 private:
  std::string name_, log_path_;
  pid_t pid_ = -1;
  std::optional<int> status_;  ///< waitpid status once reaped
};

/// Stops every child: SIGINT to all first, then each waited for up to `grace`, then SIGKILL.
/// Returns the names of those that had to be killed.
std::vector<std::string> stopAll(std::vector<ChildProcess*> children,
                                 std::chrono::milliseconds grace = std::chrono::seconds(5));

}  // namespace passid::cli
