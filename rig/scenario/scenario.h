// A scenario: everything one mission run needs to know, as plain structs. The YAML reader
// (scenario_loader.h) fills them; nothing here knows about YAML, so the physics, devices and
// report code never see a parser type. fixtures/scenarios/README.md documents every key,
// unit, default and range.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rig/world/world.h"

namespace rig::scenario {

// Where a value came from, so checks done later (the physics table validating a vehicle
// override, a device refusing a fault kind) can point at the line in the file.
struct SourceRef {
  std::string file;
  int line = 0;  // 1-based
  std::string key_path;
};

// The world the vehicle flies in (walls, start pose) as rig/world defines it, plus where
// it came from. Boxes and polylines of the file are already expanded into walls.
struct WorldSource {
  std::string name;
  std::string description;
  std::string file;                     // the world file, or the scenario for an inline world
  std::vector<SourceRef> wall_sources;  // wall_sources[i]: where world.walls[i] was written
  SourceRef start_source;               // where the start pose in force was written
};

enum class LaserModel { kUtm30lx, kUrg04lx };

// Bit rates (bits/s, 8N1) of the three byte wires.
struct WireRates {
  uint32_t laser = 19200;     // the Hokuyo's power-on rate; SCIP SS changes it
  uint32_t vehicle = 57600;
  uint32_t telemetry = 57600;
};

// A port the scenario names for a wire (`ports:`): a serial device for --target serial, the
// pty's symlink path for --target external, or udp:[HOST:]PORT for the telemetry. The
// command line's --laser-port, --vehicle-port, --telemetry-port win over it.
struct PortName {
  std::string name;
  SourceRef source;
};

struct WirePorts {
  std::optional<PortName> laser, vehicle, telemetry;
};

// Stick deflections in [-1, 1], from t_s until the next entry (or the give-back).
struct StickCommand {
  double t_s = 0.0;
  double u_x = 0.0, u_y = 0.0, u_z = 0.0, u_yaw = 0.0;
};

// One time the pilot takes the transmitter's control and gives it back.
struct PilotEpisode {
  double take_over_s = 0.0;
  double give_back_s = 0.0;
  std::vector<StickCommand> sticks;  // ascending t_s, within [take_over_s, give_back_s)
};

struct Gust {
  double t_s = 0.0;
  double duration_s = 1.0;
  Eigen::Vector2d wind_mps{0, 0};  // world-frame air velocity while the gust blows
};

struct WallAirflow {
  bool enabled = true;
  double strength = 1.0;  // gain on the physics table's nominal wall effect; 0 = none
};

// Sensor noise; unset means "the device model's own value".
struct SensorNoise {
  std::optional<double> laser_range_sigma_m;
  std::optional<double> barometer_sigma_m;
  std::optional<double> barometer_drift_mps;
  std::optional<double> yaw_drift_dps;  // the quadrotor's own yaw estimate, deg/s
};

struct Disturbances {
  std::vector<Gust> gusts;
  WallAirflow wall_airflow;
  SensorNoise sensor_noise;
};

// A parameter of a fault: the fault's device decides what it means.
using FaultParam = std::variant<double, std::string>;

// A scheduled fault, kept generic: the device or wire named by target interprets it.
struct FaultEntry {
  double t_s = 0.0;
  std::string target;  // "laser", "vehicle", "telemetry", "clock", or a device name
  std::string kind;    // e.g. "cable_pull", "drop_bytes", "error_code"
  std::optional<double> duration_s;
  std::map<std::string, FaultParam> params;
  SourceRef source;
};

enum class EndKind { kBackAtStart, kTime, kCoverage };

struct EndCondition {
  EndKind kind = EndKind::kBackAtStart;
  double radius_m = 0.5;       // back_at_start: within this of the start position...
  double min_travel_m = 10.0;  // ...after at least this much path
  double after_s = 0.0;        // time: mission ends at this simulated time
  double fraction = 0.0;       // coverage: of the world's wall length seen
};

struct Mission {
  double wall_distance_m = 1.5;
  double speed_mps = 0.3;
  double altitude_m = 1.2;
  EndCondition end;
};

enum class CompareOp { kLessEqual, kGreaterEqual, kEqual };

struct PassCriterion {
  std::string metric;
  CompareOp op = CompareOp::kLessEqual;
  double limit = 0.0;
  SourceRef source;
};

// Whether a measured value passes the criterion.
bool passes(const PassCriterion& criterion, double value);
const char* to_string(CompareOp op);
const char* to_string(LaserModel model);
const char* to_string(EndKind kind);

struct VehicleOverride {
  double value = 0.0;
  SourceRef source;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;
  rig::world::World world;  // start pose and start altitude included
  WorldSource world_source;
  std::map<std::string, VehicleOverride> vehicle_overrides;
  LaserModel laser = LaserModel::kUtm30lx;
  WireRates bit_rates;
  WirePorts ports;
  std::vector<PilotEpisode> pilot;
  Disturbances disturbances;
  std::vector<FaultEntry> faults;  // ascending t_s
  uint64_t seed = 0;
  double time_limit_s = 600.0;
  Mission mission;
  std::vector<PassCriterion> pass_criteria;
};

}  // namespace rig::scenario
