// `benchrig run`: one mission. The rig simulates the AR100B, the Hokuyo and the ground
// station, talks to the firmware over ptys (the host build, in lockstep, or a firmware
// started separately, wall clock) or real serial ports (wall clock), and scores what the
// board mapped.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "rig/sim/port_plan.h"
#include "rig/transport/byte_link.h"

namespace rig::sim {

// Opens the serial port a spec names (kind kSerial). Throws transport::TransportError.
using SerialOpener = std::function<std::unique_ptr<transport::ByteLink>(const PortSpec&)>;

struct RunOptions {
  std::filesystem::path scenario_file;
  Target target = Target::kHost;
  std::filesystem::path out_dir;        // empty: runs/<date-time>-<scenario>/
  std::optional<uint64_t> seed;         // overrides the scenario's
  bool quiet = false;                   // no progress line
  std::filesystem::path icam_host;      // the host build; empty: next to benchrig in the build tree
  double tick_s = 0.01;                 // s: lockstep tick (the firmware's loop period)
  PortRequest ports;                    // --laser-port etc. (external, serial)
  double firmware_wait_s = 120.0;       // s, 1..3600: external/serial wait this long for the boards to speak
  // --target serial opens its ports through this; empty: libserialport (SerialPortLink).
  // Tests hand in ptys to fly the serial code path without hardware.
  SerialOpener serial_opener;
};

// Runs the mission and writes the run folder. Returns benchrig's exit code (cli/exit_codes.h);
// prints the summary on stdout and errors on stderr.
int run_mission(const RunOptions& options);

}  // namespace rig::sim
