// Flying `benchrig run --target external` from a test as a user does: start the rig, read
// the firmware command it prints, start icam-host from it as a separate process, and wait
// for the rig's verdict. Shared by the external-target mission tests.
#pragma once
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/run_folder.h"

namespace icam_test {

namespace fs = std::filesystem;

constexpr int kMaxInheritedFd = 1024;  // the child closes every fd above stderr up to this

struct Flight {
  int rig_exit = -1;          // benchrig's exit code (-1: it had to be killed)
  std::string rig_stdout;     // everything the rig printed
  std::vector<std::string> firmware_argv;  // what was started (icam-host first)
  fs::path out;
};

inline pid_t spawn(const std::vector<std::string>& argv, int stdout_fd, const fs::path& stderr_file) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (stdout_fd >= 0) dup2(stdout_fd, STDOUT_FILENO);
    const int err = ::open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err >= 0) dup2(err, STDERR_FILENO);
    if (stdout_fd < 0 && err >= 0) dup2(err, STDOUT_FILENO);
    // Nothing else of the parent's: a pty master the firmware inherited would never close,
    // so its tty would not hang up when the rig closes the port.
    for (int fd = STDERR_FILENO + 1; fd < kMaxInheritedFd; ++fd) close(fd);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

inline int wait_for(pid_t pid, std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    usleep(20000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

// Splits the rig's "start the firmware: icam-host ..." line (the rig quotes only words with
// shell characters; the tests' paths have none).
inline std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// Starts the rig with rig_args, then icam-host (icam_host) with the arguments the rig
// printed, and waits for the rig (limit) and then for the firmware to be stopped.
inline Flight fly_external(const std::string& benchrig, const std::string& icam_host, std::vector<std::string> rig_args,
                           const fs::path& out, std::chrono::seconds limit) {
  Flight f;
  f.out = out;
  fs::remove_all(out);
  fs::create_directories(out.parent_path());
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return f;
  std::vector<std::string> argv = {benchrig, "run"};
  argv.insert(argv.end(), rig_args.begin(), rig_args.end());
  for (const char* a : {"--target", "external", "--quiet", "--wait-s", "30", "--out"}) argv.push_back(a);
  argv.push_back(out.string());
  const pid_t rig = spawn(argv, pipe_fds[1], out.string() + ".rig.log");
  close(pipe_fds[1]);
  const std::string marker = "start the firmware: ";
  pid_t firmware = -1;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  std::string pending;
  for (;;) {
    pollfd p{pipe_fds[0], POLLIN, 0};
    poll(&p, 1, 100);
    char buf[4096];
    const ssize_t n = read(pipe_fds[0], buf, sizeof buf);
    if (n == 0) break;  // the rig closed stdout: it has ended
    if (n > 0) {
      f.rig_stdout.append(buf, static_cast<std::size_t>(n));
      pending.append(buf, static_cast<std::size_t>(n));
      for (std::size_t eol; firmware < 0 && (eol = pending.find('\n')) != std::string::npos; pending.erase(0, eol + 1)) {
        const std::string line = pending.substr(0, eol);
        if (line.rfind(marker, 0) != 0) continue;
        f.firmware_argv = split_words(line.substr(marker.size()));
        if (f.firmware_argv.empty() || f.firmware_argv[0] != "icam-host") continue;
        f.firmware_argv[0] = icam_host;
        firmware = spawn(f.firmware_argv, -1, out.string() + ".firmware.log");
      }
    }
    if (std::chrono::steady_clock::now() > deadline) break;
  }
  close(pipe_fds[0]);
  const auto left = std::chrono::duration_cast<std::chrono::seconds>(deadline - std::chrono::steady_clock::now());
  f.rig_exit = wait_for(rig, std::max(left, std::chrono::seconds(5)));
  if (firmware > 0) {
    // The rig does not own a firmware it did not start; the test stops it as a user would.
    kill(firmware, SIGTERM);
    wait_for(firmware, std::chrono::seconds(10));
  }
  return f;
}

}  // namespace icam_test
