// The fault plan: the scenario's `faults:` list turned into injections, seeded (the
// scenario's seed) and scheduled in simulated time. Wire faults act through one
// WireFaultHook per wire (both directions, each direction its own random stream); cable
// pulls, Hokuyo and AR100B faults act through FaultTargets at the physics step the entry
// starts and ends. Every entry counts what it injected (bytes changed, dropped, added, or
// events), and the plan reports each start, end and total (events.jsonl, report.json).
//
// Keys (fixtures/scenarios/README.md "Faults", the table of kinds):
//   wires laser|vehicle|telemetry: byte_errors, drop_bytes, bit_flip, insert_bytes,
//     noise_burst, delay, stall, cable_pull, bit_rate_mismatch; direction: to_board,
//     from_board, both (default both).
//   laser: silent, stream_stop, error_code, malfunction, checksum_errors, repeat_stamps,
//     stamp_jump, stuck_ranges, cut_reply, reboot.
//   vehicle: link_loss, baro_stuck, baro_noise, yaw_jump, battery_sag, yaw_fail,
//     transmitter_loss, pilot_take_over.
//   world: gust (a wind and/or a push on the vehicle), door (a wall that swings about one
//     end or slides along itself, seen at once by the ray caster and the ODE walls).
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "rig/devices/ar100b/ar100b_device.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "rig/faults/wire_fault_hook.h"
#include "rig/physics/ar100b_sim.h"
#include "rig/scenario/scenario.h"
#include "rig/world/ray_caster.h"
#include "rig/world/world.h"

namespace rig::faults {

// What the plan acts on besides the bytes. Any of them may be missing (unit tests); an entry
// that needs a missing one is refused when the plan is built.
struct FaultTargets {
  devices::hokuyo::HokuyoDevice* hokuyo = nullptr;
  devices::ar100b::Ar100bDevice* vehicle = nullptr;
  // World faults. A door moves a wall of *world and then syncs the caster and the physics
  // (each keeps its own copy of the walls), so the laser and the collisions see the same door.
  world::World* world = nullptr;
  world::RayCaster* caster = nullptr;
  physics::Ar100bSim* physics = nullptr;  // gusts; and the door's ODE geom
  // Pulls (connected = false) or plugs back (true) the cable of a wire.
  std::function<void(const std::string& wire, bool connected, double t_s)> cable;
  // An event for the run record.
  std::function<void(double t_s, const std::string& name, const nlohmann::json& details)> event;
};

// One entry's life: what it is, when it ran, how much it injected.
struct FaultRecord {
  scenario::FaultEntry entry;
  double end_s = 0.0;       // +inf: to the end of the run
  bool started = false;
  bool ended = false;
  uint64_t injected = 0;    // bytes affected, scans affected, or 1 per device action (README)
  // Laser faults the Hokuyo twin counts itself (stuck_ranges, repeat_stamps, stamp_jump,
  // reboot with scip11): the twin's counter when the entry started. The entry's injected is
  // that counter's advance until the next entry of the same kind starts.
  uint64_t device_count_before = 0;
  bool counting = false;
  uint64_t scip11_before = 0;  // reboot: the twin's SCIP 1.1 replies when it started
  // Laser faults: the firmware's recovery as the Hokuyo sees it. From ref_s (the fault's end;
  // for stream_stop the moment the stream stopped; for error_code its start) to the first
  // block of a stream the firmware (re)started after ref_s.
  double ref_s = std::numeric_limits<double>::quiet_NaN();
  double recovered_s = std::numeric_limits<double>::quiet_NaN();  // that block's time
  uint64_t streams_stopped_before = 0;
  bool watch_recovery = false;
};

class WireFaults;

class FaultPlan {
 public:
  // Throws scenario::ScenarioError (the entry's file and line) for an unknown target, kind,
  // direction or parameter, or a parameter out of range.
  FaultPlan(const std::vector<scenario::FaultEntry>& entries, uint64_t seed,
            const scenario::WireRates& rates, FaultTargets targets);
  ~FaultPlan();
  FaultPlan(const FaultPlan&) = delete;
  FaultPlan& operator=(const FaultPlan&) = delete;

  // The hook of a wire ("laser", "vehicle", "telemetry"); never null for those.
  WireFaultHook* hook(const std::string& wire);
  // Starts and ends entries due by t_s (call once per physics step, t_s ascending).
  void step(double t_s);
  // Sensor faults on what the AR100B reads (after the physics filled the truth).
  void adjust_vehicle_sensors(devices::ar100b::VehicleSensors& sensors, double t_s);

  const std::vector<FaultRecord>& records() const { return records_; }
  uint64_t total_injected() const;
  // [{t_s, target, kind, duration_s, started, ended, injected, where}, ...]
  nlohmann::json summary() const;

 private:
  void start(FaultRecord& r, double t_s);
  void end(FaultRecord& r, double t_s);
  void watch(FaultRecord& r, double t_s);
  void emit(double t_s, const std::string& name, const FaultRecord& r, nlohmann::json extra = {});
  // A door in motion: where its wall was closed, and how far it is open (0..1).
  struct Door {
    std::size_t record = 0;
    std::size_t wall = 0;
    Eigen::Vector2d closed_a_m{0, 0}, closed_b_m{0, 0};
    bool swing = true;        // swing about a hinge end, else slide along the wall
    bool hinge_at_b = false;  // the hinge is the wall's to_m end
    double amount = 0.0;      // swing: rad, counter-clockwise; slide: m along a -> b
    double opening_s = 0.0;   // time the motion takes, each way
    double open_from_s = 0.0;
    double close_from_s = std::numeric_limits<double>::infinity();
    double fraction = 0.0;    // how open the wall in the world is now
    double next_update_s = 0.0;
  };
  void move_doors(double t_s);
  void place_door(Door& d, double fraction, double t_s);
  uint64_t device_count(const std::string& kind) const;
  std::vector<Door> doors_;

  std::vector<FaultRecord> records_;
  FaultTargets targets_;
  std::vector<std::unique_ptr<WireFaults>> wires_;
  uint64_t seed_;
  std::mt19937_64 rng_{seed_ ^ 0x5eedfa17ull};  // sensor noise faults
};

// Checks the entries without building anything (the scenario's faults at load time). With
// the world, a door's wall id is checked too.
void validate_faults(const std::vector<scenario::FaultEntry>& entries, const world::World* world = nullptr);

}  // namespace rig::faults
