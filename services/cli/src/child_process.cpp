// fork/exec of the service processes; only async-signal-safe calls between fork and exec.
#include "passid/cli/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace passid::cli {
namespace fs = std::filesystem;

std::string selfDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::string findExecutable(const std::string& name, const std::string& self_dir) {
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (!self_dir.empty() && executable(fs::path(self_dir) / name))
    return (fs::path(self_dir) / name).string();
  const char* path = std::getenv("PATH");
  std::string rest = path ? path : "";
  std::size_t start = 0;
  while (start <= rest.size()) {
    const std::size_t end = rest.find(':', start);
    const std::string dir = rest.substr(start, end == std::string::npos ? end : end - start);
    if (!dir.empty() && executable(fs::path(dir) / name)) return (fs::path(dir) / name).string();
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

std::string fileTail(const std::string& path, int lines) {
  std::ifstream f(path);
  std::deque<std::string> last;
  for (std::string line; std::getline(f, line);) {
    last.push_back(line);
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) out += "    " + l + "\n";
  return out;
}

ChildProcess::ChildProcess(std::string name, const std::vector<std::string>& argv,
                           const std::string& log_path)
    : name_(std::move(name)), log_path_(log_path) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open " + log_path + ": " + std::strerror(errno));
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(log);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(errno));
  }
  if (pid_ == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    // nothing else of this process goes with the service: the recorder's DDS sockets (without
    // this, every service held them open, ss showed the recorder's ports in all five processes)
    if (::close_range(3, ~0U, 0) != 0)
      for (int fd = 3; fd < 65536; ++fd) ::close(fd);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::execv(args[0], args.data());
    const char msg[] = "passid: exec failed\n";
    [[maybe_unused]] auto n = ::write(STDERR_FILENO, msg, sizeof(msg) - 1);
    ::_exit(127);
  }
  ::close(log);
}

ChildProcess::~ChildProcess() {
  if (running()) stop();
}

bool ChildProcess::poll() {
  if (status_) return true;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) status_ = status;
  if (r < 0 && errno == ECHILD) status_ = 0;
  return status_.has_value();
}

int ChildProcess::exitCode() const {
  if (!status_) return -1;
  if (WIFEXITED(*status_)) return WEXITSTATUS(*status_);
  if (WIFSIGNALED(*status_)) return 128 + WTERMSIG(*status_);
  return -1;
}

std::string ChildProcess::describeExit() const {
  if (!status_) return "running";
  if (WIFSIGNALED(*status_)) return "killed by signal " + std::to_string(WTERMSIG(*status_));
  return "exit code " + std::to_string(exitCode());
}

void ChildProcess::sendSignal(int sig) const {
  if (!status_ && pid_ > 0) ::kill(pid_, sig);
}

bool ChildProcess::waitFor(std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!poll()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

bool ChildProcess::stop(std::chrono::milliseconds grace) {
  if (poll()) return true;
  sendSignal(SIGINT);
  if (waitFor(grace)) return true;
  sendSignal(SIGKILL);
  waitFor(std::chrono::seconds(5));
  return false;
}

std::vector<std::string> stopAll(std::vector<ChildProcess*> children,
                                 std::chrono::milliseconds grace) {
  for (ChildProcess* c : children)
    if (!c->poll()) c->sendSignal(SIGINT);
  std::vector<std::string> killed;
  for (ChildProcess* c : children) {
    if (c->waitFor(grace)) continue;
    c->sendSignal(SIGKILL);
    c->waitFor(std::chrono::seconds(5));
    killed.push_back(c->name());
  }
  return killed;
}

}  // namespace passid::cli
