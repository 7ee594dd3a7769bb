// `benchrig replay LOG --through-wire`: the logged scans go over the real byte path. The
// Hokuyo twin (rig/devices/hokuyo, the missions' SCIP 2.0 twin) serves them (LogScanServer)
// to `icam-host` (the firmware host build, spawned over ptys in lockstep, as `benchrig run`
// does: rig/sim's ChildProcess, Wire and LockstepMaster); the SLAM board's telemetry poses,
// collected by the ground-station twin, are the estimates, one per logged scan the board used.
//
// The quad link: the AR100B twin is on the bench, its pilot's transmitter overriding (the nav
// board therefore never starts a mission: NavState says on the ground, never "turning", so
// the SLAM board never pauses its map). Its IMU yaw is the log's odometry heading with
// use_odometry, else constant 0, with every sensor error off: the SLAM board predicts each
// scan's heading from the previous one plus the IMU's yaw change (SlamBoardParams::
// predict_heading_from_vehicle); with a constant yaw that is the previous heading. The board
// has no position prior from the vehicle (the UAV has no odometry), so --odometry here is the
// offline --odometry --odometry-heading-only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "rig/replay/carmen_log.h"
#include "rig/replay/replay.h"

namespace rig::replay {

struct WireOptions {
  std::filesystem::path icam_host;    // empty: beside benchrig in the build tree
  std::filesystem::path ports_dir;    // the ptys' symlinks (the run folder's ports/)
  std::string model = "utm-30lx";     // the twin's model (README "Step mapping": why the UTM)
  double tick_s = 0.01;               // s, lockstep tick (the firmware's loop period), 0.001 .. 0.05
  double connect_timeout_s = 30.0;    // s of simulated time: the board must start its MD by then
  double lead_out_s = 1.0;            // s after the last logged scan's time: the last poses arrive
  // The board asks the laser for exactly the steps that carry beams, one value a step
  // (cluster 1), instead of its UAV configuration (steps 0..1080 at cluster 4: 1° values).
  bool beam_steps = false;
  std::size_t max_scans = 0;          // replay only the first this many scans from the start (0: all)
  uint64_t seed = 1;                  // the twins' (their noise is off; garbling needs none)
  bool progress = false;              // a progress line on stderr
};

// Replays the log through the wire. The result's estimates are the board's poses (one per
// logged scan it used), its map the ground station's copy of the board's map. wire_report
// receives the byte path's figures (step map, sweeps, copies, matching, counters). Throws
// std::runtime_error on a rig fault (icam-host missing or dead, the board never streaming).
ReplayResult replay_through_wire(const CarmenLog& log, const ReplayOptions& options, const WireOptions& wire,
                                 nlohmann::ordered_json* wire_report);

}  // namespace rig::replay
