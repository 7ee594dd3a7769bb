#include "rig/sim/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace rig::sim {

std::filesystem::path default_icam_host() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "icam-host";
  return self.parent_path().parent_path().parent_path() / "target" / "ports" / "host" / "icam-host";
}


namespace {
std::string describe(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "ended (status " + std::to_string(status) + ")";
}
}  // namespace

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !exit_) stop(200);
}

void ChildProcess::start(const std::vector<std::string>& argv, const std::vector<int>& inherit_fds) {
  if (argv.empty()) throw std::runtime_error("ChildProcess: empty command line");
  for (int fd : inherit_fds) {
    const int flags = fcntl(fd, F_GETFD);
    if (flags >= 0) fcntl(fd, F_SETFD, flags & ~FD_CLOEXEC);
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, args.data(), environ);
  for (int fd : inherit_fds) {
    const int flags = fcntl(fd, F_GETFD);
    if (flags >= 0) fcntl(fd, F_SETFD, flags | FD_CLOEXEC);
  }
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::string(strerror(rc)));
  pid_ = pid;
  exit_.reset();
}

std::optional<std::string> ChildProcess::poll_exit() {
  if (exit_ || pid_ <= 0) return exit_;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) exit_ = describe(status);
  return exit_;
}

bool ChildProcess::running() { return pid_ > 0 && !poll_exit(); }

void ChildProcess::stop(int grace_ms) {
  if (pid_ <= 0 || poll_exit()) return;
  kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(grace_ms);
  while (std::chrono::steady_clock::now() < deadline) {
    if (poll_exit()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid_, SIGKILL);
  int status = 0;
  if (waitpid(pid_, &status, 0) == pid_) exit_ = describe(status);
}

LockstepFirmware start_lockstep_firmware(ChildProcess& child, const std::filesystem::path& exe,
                                         const std::vector<std::string>& args, const std::string& missing_hint) {
  if (!std::filesystem::exists(exe))
    throw std::runtime_error("the firmware host build is not at " + exe.string() + " (" + missing_hint + ")");
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw std::runtime_error("cannot create the lockstep clock channel");
  LockstepFirmware f;
  f.clock_fd = sv[0];
  f.argv = {exe.string()};
  f.argv.insert(f.argv.end(), args.begin(), args.end());
  f.argv.push_back("--lockstep");
  f.argv.push_back(std::to_string(sv[1]));
  try {
    child.start(f.argv, {sv[1]});
  } catch (...) {
    close(sv[0]);
    close(sv[1]);
    throw;
  }
  close(sv[1]);  // the child holds its end
  return f;
}

}  // namespace rig::sim
