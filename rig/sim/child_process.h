// A child process the rig starts (icam-host), with the file descriptors it must inherit.
// The rig watches it: a firmware that dies mid-run is a rig-visible event, not a hang.
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rig::sim {

// The host build beside this program in the build tree (build/rig/cli/benchrig and
// build/target/ports/host/icam-host); "icam-host" (the PATH) when /proc/self/exe is unreadable.
std::filesystem::path default_icam_host();

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  // Starts argv[0] (a path) with argv; the listed fds stay open in the child, all others
  // the rig opened with O_CLOEXEC close. Throws std::runtime_error when it cannot start.
  void start(const std::vector<std::string>& argv, const std::vector<int>& inherit_fds);

  bool running();
  // The exit description once it has ended ("exit 0", "killed by signal 9"), else nullopt.
  std::optional<std::string> poll_exit();
  // SIGTERM, then SIGKILL after grace_ms; waits for it.
  void stop(int grace_ms = 1000);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::optional<std::string> exit_;
};

// Starts the host build in lockstep: a clock channel (a socketpair), the child's end inherited
// and named on its command line (`exe args... --lockstep FD`). Returns the rig's end (for a
// LockstepMaster, which owns its flags) and the command line used. Throws std::runtime_error,
// leaking no descriptor, when exe is missing (`missing_hint` says what to do) or cannot start.
struct LockstepFirmware {
  int clock_fd = -1;
  std::vector<std::string> argv;
};
LockstepFirmware start_lockstep_firmware(ChildProcess& child, const std::filesystem::path& exe,
                                         const std::vector<std::string>& args, const std::string& missing_hint);

}  // namespace rig::sim
