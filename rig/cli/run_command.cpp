// `benchrig run SCENARIO`: fly a mission (rig/sim/mission.h).
#include <memory>

#include "rig/cli/command.h"
#include "rig/sim/mission.h"

namespace rig::cli {

namespace {
constexpr double kMinWaitS = 1.0, kMaxWaitS = 3600.0;  // s: --wait-s
}  // namespace

Command add_run_command(CLI::App& app) {
  auto run = std::make_shared<rig::sim::RunOptions>();
  auto target = std::make_shared<std::string>("host");
  auto seed = std::make_shared<std::optional<uint64_t>>();
  auto tick_ms = std::make_shared<double>(10.0);
  auto bauds = std::make_shared<std::array<std::optional<uint32_t>, 3>>();
  CLI::App* cmd = app.add_subcommand("run", "fly a mission scenario against the firmware and score its map");
  cmd->add_option("scenario", run->scenario_file, "scenario file (YAML), e.g. fixtures/scenarios/exp1.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--target", *target,
                  "host: spawn icam-host over ptys in lockstep (default); external (or pty): create ptys, print "
                  "them and how to start the firmware, and fly on the wall clock once it speaks; serial: real "
                  "boards on serial ports (wall clock)")
      ->check(CLI::IsMember({"host", "external", "pty", "serial"}));
  cmd->add_option("--laser-port", run->ports.laser,
                  "the laser wire: a serial device (--target serial) or where to put the pty's symlink (external)");
  cmd->add_option("--vehicle-port", run->ports.vehicle, "the quad link: a serial device or the pty's symlink, as above");
  cmd->add_option("--telemetry-port,--telemetry", run->ports.telemetry,
                  "the telemetry: a serial device, the pty's symlink, or udp:[HOST:]PORT (a WLAN module; "
                  "HOST 127.0.0.1 unless given, PORT 0 lets the system pick)");
  cmd->add_option("--laser-baud", (*bauds)[0], "bit rate of the laser wire (default: the scenario's bit_rates)");
  cmd->add_option("--vehicle-baud", (*bauds)[1], "bit rate of the quad link (default: the scenario's)");
  cmd->add_option("--telemetry-baud", (*bauds)[2], "bit rate of the telemetry line (default: the scenario's)");
  cmd->add_option("--wait-s", run->firmware_wait_s,
                  "external/serial: give up when the boards have not spoken within this many seconds (default 120)")
      ->check(CLI::Range(kMinWaitS, kMaxWaitS));
  cmd->add_option("--out", run->out_dir, "run folder (default runs/<date-time>-<scenario>/)");
  cmd->add_option("--seed", *seed, "seed for every random process (overrides the scenario's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--icam-host", run->icam_host, "the firmware host build (default: the one in this build tree)");
  cmd->add_option("--tick-ms", *tick_ms, "lockstep tick in ms (the firmware's loop period)")->check(CLI::Range(1.0, 100.0));
  cmd->add_flag("--quiet", run->quiet, "no progress line");
  return {cmd, [run, target, seed, tick_ms, bauds] {
            run->seed = *seed;
            run->tick_s = *tick_ms / 1000.0;
            run->ports.laser_baud = (*bauds)[0];
            run->ports.vehicle_baud = (*bauds)[1];
            run->ports.telemetry_baud = (*bauds)[2];
            run->target = (*target == "external" || *target == "pty") ? rig::sim::Target::kExternal
                          : *target == "serial"                       ? rig::sim::Target::kSerial
                                                                      : rig::sim::Target::kHost;
            return rig::sim::run_mission(*run);
          }};
}

}  // namespace rig::cli
