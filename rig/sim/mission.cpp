#include "rig/sim/mission.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <algorithm>
#include <array>
#include <map>

#include "rig/cli/exit_codes.h"
#include "rig/devices/ar100b/ar100b_device.h"
#include "rig/devices/ground_station/ground_station.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "rig/devices/hokuyo/world_range_source.h"
#include "rig/faults/fault_plan.h"
#include "rig/physics/ar100b_sim.h"
#include "rig/report/errors.h"
#include "rig/report/report_json.h"
#include "rig/report/run_outputs.h"
#include "rig/report/run_record.h"
#include "rig/scenario/scenario_error.h"
#include "rig/scenario/scenario_loader.h"
#include "rig/sim/child_process.h"
#include "rig/sim/laser_model.h"
#include "rig/sim/lockstep_master.h"
#include "rig/sim/pose_history.h"
#include "rig/sim/run_record.h"
#include "rig/sim/vehicle_overrides.h"
#include "rig/sim/wire.h"
#include "rig/transport/capture.h"
#include "rig/sim/latency_summary.h"
#include "rig/transport/pty_link.h"
#include "rig/transport/reopening_link.h"
#include "rig/transport/serial_port_link.h"
#include "rig/transport/transport_error.h"
#include "rig/transport/udp_link.h"
#include "rig/world/ray_caster.h"

namespace rig::sim {

namespace {

std::atomic<int> g_signal{0};
void on_signal(int sig) { g_signal = sig; }

constexpr double kTruthPeriodS = 0.02;      // s: ground truth at 50 Hz (the issue asks >= 50 Hz)
constexpr double kMissionGraceS = 2.0;      // s: after "mission complete", let the last map arrive
// s: the grace is extended, up to this, while the ground station's copy of the map is out of
// sync (a snapshot being resent over a damaged telemetry wire): a ground station waits for
// the resend rather than score half a map (faults_exp1_byte_errors once ended 2 s after the
// mission with the south wall's line still missing).
constexpr double kMissionGraceMaxS = 10.0;
constexpr double kProgressPeriodS = 1.0;    // s of wall time between progress lines
constexpr double kPartialReportPeriodS = 5.0;  // s of simulated time between interim reports
constexpr double kPoseGapS = 0.5;  // s: 2.5 periods of the 5 Hz pose: a gap in the stream, not jitter
constexpr int kMaintainPeriods = 10;           // wall clock: check the ports every this many periods

report::FloorPlan floor_plan(const world::World& w) {
  report::FloorPlan plan;
  for (const auto& wall : w.walls)
    plan.walls.push_back({{{wall.a_m.x(), wall.a_m.y()}, {wall.b_m.x(), wall.b_m.y()}}, wall.height_m, wall.id});
  return plan;
}

std::string fmt(double v, int decimals = 3) {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// One end of a wire on the rig's side: the link the Wire talks to, and what kind it is (a
// cable pull closes a pty; a serial port that vanishes is reopened; UDP has no cable).
struct WireEnd {
  PortSpec spec;
  std::unique_ptr<transport::ByteLink> link;
  transport::PtyLink* pty = nullptr;
  transport::ReopeningLink* reopening = nullptr;
  // What the firmware is given: the pty's symlink, the serial device, udp:HOST:PORT.
  std::string name() const { return pty ? pty->link_path().string() : link->name(); }
};

// A port that vanished or came back, noted by its link's listener and handled between
// periods (the listener runs inside a Wire's read or write).
struct PendingPortEvent {
  std::string wire;
  transport::PortEvent event;
  std::string why;
};

// Opens a serial port through libserialport, 8N1 at the spec's rate, no flow control.
std::unique_ptr<transport::ByteLink> open_serial_port(const PortSpec& spec) {
  transport::SerialOptions o;
  o.bit_rate = spec.bit_rate;
  return std::make_unique<transport::SerialPortLink>(spec.path, o);
}

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789/._-:=,+@") == std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class Mission {
 public:
  Mission(const RunOptions& options, scenario::Scenario scenario, PortPlan plan)
      : options_(options), scenario_(std::move(scenario)), plan_(std::move(plan)) {
    if (options_.seed) scenario_.seed = *options_.seed;
    // The plan's rates (the scenario's, or the command line's) are the lines' rates.
    scenario_.bit_rates = {plan_.laser.bit_rate, plan_.vehicle.bit_rate, plan_.telemetry.bit_rate};
  }

  // Opens the serial ports and the UDP socket the plan names, before the run folder exists:
  // a port that is wrong is the user's error. Throws TransportError.
  void open_bench_links();
  void open_bench_link(WireEnd& end);

  int run();

 private:
  void setup();
  void start_firmware();
  // The firmware's arguments for these ports and this scenario (no program name, no --lockstep).
  std::vector<std::string> firmware_args() const;
  void open_pty(WireEnd& end, const std::filesystem::path& run_ports_dir);
  // Wall clock: hang-ups on serial ports, reopening them, and the events they make.
  void maintain_ports(double t_s, double now_s);
  void step_physics_ms(double t_s);
  // A cable pull (fault plan): the rig closes its side of the pty, counts nothing to it,
  // and reopens a new pair behind the same path when the cable is plugged back.
  void set_cable(const std::string& wire, bool connected, double t_s);
  void tick(double t0_s, double t1_s);
  // The run is over after the mission: the grace has passed and the ground station's map is
  // in sync, or the longest grace has passed.
  bool grace_over(double t_s) const {
    if (!mission_complete_s_) return false;
    const double since_s = t_s - *mission_complete_s_;
    return since_s >= kMissionGraceS && (ground_->map_in_sync() || since_s >= kMissionGraceMaxS);
  }
  void advance_to(double t1_s);
  // Wall clock: the rig runs in real time against a firmware it did not start.
  double run_wall_clock();
  void record_board_progress(double t_s);
  // The report with what every report.json of this run states: the clock and the criteria.
  report::Report new_report() const;
  void write_partial_report(double t_s);
  int finish();
  void progress(double t_s, bool final_line);

  RunOptions options_;
  scenario::Scenario scenario_;
  PortPlan plan_;
  std::unique_ptr<RunRecord> record_;
  std::unique_ptr<world::RayCaster> caster_;
  std::unique_ptr<physics::Ar100bSim> physics_;
  PoseHistory history_{2.0};
  std::unique_ptr<devices::hokuyo::HokuyoDevice> hokuyo_;
  std::unique_ptr<devices::ar100b::Ar100bDevice> vehicle_;
  std::unique_ptr<devices::ground_station::GroundStation> ground_;
  std::unique_ptr<transport::Capture> capture_;
  WireEnd laser_end_, vehicle_end_, telemetry_end_;
  std::vector<PendingPortEvent> port_events_;
  std::unique_ptr<Wire> laser_wire_, vehicle_wire_, telemetry_wire_;
  ChildProcess firmware_;
  int clock_fd_ = -1;
  std::unique_ptr<LockstepMaster> lockstep_;
  std::unique_ptr<faults::FaultPlan> fault_plan_;  // the scenario's faults (rig/faults)

  std::vector<report::PathSample> truth_;
  std::vector<report::ScanPosition> scans_used_;
  double next_truth_s_ = 0.0;
  double physics_t_s_ = 0.0;
  std::size_t pilot_index_ = 0;
  bool pilot_active_ = false;
  std::size_t pilot_stick_index_ = 0;
  uint32_t last_slam_step_ = 0;
  double slam_step_us_max_ = 0.0;
  int64_t slam_steps_ = 0;
  std::size_t poses_recorded_ = 0;
  std::size_t crashes_seen_ = 0;
  std::optional<double> mission_complete_s_;
  std::array<int, 3> last_firmware_status_{-1, -1, -1};  // mission, phase, slam
  std::map<uint8_t, std::array<uint16_t, icam::telemetry::kFaultCount>> firmware_counters_seen_;
  bool aborted_ = false;
  std::string abort_reason_;
  std::string hokuyo_noise_note_;
  nlohmann::json loop_jitter_;
  double sim_end_s_ = 0.0;
  std::chrono::steady_clock::time_point wall_start_;
  std::chrono::steady_clock::time_point last_progress_;
  double next_partial_report_s_ = kPartialReportPeriodS;
  // Wall clock: what the per-port latency figures are made of (simulated = wall time there).
  bool wall_clock_ = false;
  uint64_t stream_blocks_seen_ = 0;
  uint64_t vehicle_frames_seen_ = 0;
  std::vector<double> scan_end_s_;           // the last byte of each MD block reaches the board
  std::vector<double> vehicle_command_s_;    // a command frame from the nav board decoded
};

void Mission::open_bench_links() {
  for (WireEnd* end : {&laser_end_, &vehicle_end_, &telemetry_end_}) {
    const PortSpec& spec = end == &laser_end_ ? plan_.laser : end == &vehicle_end_ ? plan_.vehicle : plan_.telemetry;
    end->spec = spec;
    try {
      open_bench_link(*end);
    } catch (const transport::TransportError& e) {
      // Say which wire and where it was named, before the transport's own words.
      throw transport::TransportError(e.kind(), spec.wire + " (" + spec.origin + "): " + e.what());
    }
  }
}

void Mission::open_bench_link(WireEnd& end) {
  const PortSpec& spec = end.spec;
  if (spec.kind == PortKind::kSerial) {
    const SerialOpener opener = options_.serial_opener ? options_.serial_opener : SerialOpener(open_serial_port);
    auto link = std::make_unique<transport::ReopeningLink>(spec.path, [opener, spec] { return opener(spec); });
    link->set_listener([this, wire = spec.wire](transport::PortEvent e, const std::string&, const std::string& why) {
      port_events_.push_back({wire, e, why});
    });
    end.reopening = link.get();
    end.link = std::move(link);
  } else if (spec.kind == PortKind::kUdp) {
    transport::UdpOptions o;
    o.bind_address = spec.udp.host;
    o.bind_port = spec.udp.port;
    o.bit_rate = spec.bit_rate;
    end.link = std::make_unique<transport::UdpLink>(o);
  }
}

void Mission::open_pty(WireEnd& end, const std::filesystem::path& run_ports_dir) {
  if (end.link) return;  // a serial port or UDP, already open
  const auto path = end.spec.kind == PortKind::kPty ? std::filesystem::path(end.spec.path) : run_ports_dir / end.spec.wire;
  auto pty = std::make_unique<transport::PtyLink>(path, end.spec.bit_rate);
  // The firmware must not inherit the masters: a master it holds open is never closed, so a
  // cable pull (PtyLink::close) would not hang its tty up.
  ::fcntl(pty->fd(), F_SETFD, ::fcntl(pty->fd(), F_GETFD) | FD_CLOEXEC);
  end.pty = pty.get();
  end.link = std::move(pty);
}

void Mission::setup() {
  const auto dir = options_.out_dir.empty() ? default_run_dir(scenario_.name) : options_.out_dir;
  record_ = std::make_unique<RunRecord>(dir);
  std::filesystem::copy_file(scenario_.source_file, record_->path("scenario.yaml"),
                             std::filesystem::copy_options::overwrite_existing);
  nlohmann::json run = {{"scenario", scenario_.name},
                        {"scenario_file", scenario_.source_file},
                        {"seed", scenario_.seed},
                        {"clock", options_.target == Target::kHost ? "lockstep" : "wall"},
                        {"target", options_.target == Target::kHost ? "host" : options_.target == Target::kExternal ? "external" : "serial"},
                        {"tick_s", options_.tick_s},
                        {"laser", scenario::to_string(scenario_.laser)},
                        {"versions", {{"benchrig", "0.1.0"}, {"quadlink", 1}, {"telemetry", 1}, {"lockstep", 1}}}};
  record_->write_atomically("run.json", run.dump(2) + "\n");

  physics::Ar100bParams params;
  apply_vehicle_overrides(scenario_.vehicle_overrides, params);
  physics::DisturbanceParams disturbances = physics::DisturbanceParams::none();
  if (scenario_.disturbances.wall_airflow.enabled)
    disturbances.wall_flow_accel_mps2 = 0.8 * scenario_.disturbances.wall_airflow.strength;
  for (const auto& g : scenario_.disturbances.gusts) {
    // The scenario gives the wind; the body feels the drag of that relative wind.
    const double accel = params.drag_coefficient_kg_per_m * g.wind_mps.squaredNorm() / params.mass_kg();
    const Eigen::Vector2d wind_dir = g.wind_mps.norm() > 0 ? g.wind_mps.normalized() : Eigen::Vector2d::Zero();
    disturbances.scheduled_gusts.push_back({g.t_s, g.duration_s, Eigen::Vector3d(wind_dir.x() * accel, wind_dir.y() * accel, 0.0)});
  }
  physics_ = std::make_unique<physics::Ar100bSim>(params, scenario_.world, disturbances, scenario_.seed);
  caster_ = std::make_unique<world::RayCaster>(scenario_.world);

  devices::hokuyo::HokuyoOptions hokuyo;
  hokuyo.model = scenario::to_string(scenario_.laser);
  hokuyo.seed = scenario_.seed * 7919u + 1u;
  hokuyo_ = std::make_unique<devices::hokuyo::HokuyoDevice>(
      hokuyo, devices::hokuyo::world_range_source(
                  *caster_,
                  [this](double t_s) {
                    const TruePose p = history_.at(t_s);
                    return devices::hokuyo::SensorPose{p.x_m, p.y_m, p.z_m, p.yaw_rad};
                  },
                  laser_reach_m(scenario_.laser)));
  devices::ar100b::Ar100bOptions vehicle;
  vehicle.seed = scenario_.seed * 104729u + 3u;
  vehicle.bit_rate = scenario_.bit_rates.vehicle;
  vehicle.hover_u_z = params.hover_stick();
  const auto& noise = scenario_.disturbances.sensor_noise;
  if (noise.barometer_sigma_m) vehicle.barometer.noise_sd_m = *noise.barometer_sigma_m;
  if (noise.barometer_drift_mps) vehicle.barometer.drift_rate_mps = *noise.barometer_drift_mps;
  if (noise.yaw_drift_dps) vehicle.yaw.drift_walk_rad_per_sqrt_s = *noise.yaw_drift_dps * M_PI / 180.0;
  if (noise.laser_range_sigma_m) {
    // The emulator's noise is the model's accuracy (scip2.md); a scenario can only turn it off.
    hokuyo_noise_note_ = "laser_range_sigma_m is not applied: the emulator uses the model's accuracy";
  }
  vehicle_ = std::make_unique<devices::ar100b::Ar100bDevice>(vehicle);
  devices::ground_station::GroundStationOptions ground;
  ground.bit_rate = scenario_.bit_rates.telemetry;
  ground_ = std::make_unique<devices::ground_station::GroundStation>(ground);

  const auto ports = record_->path("ports");
  std::filesystem::create_directories(ports);
  for (WireEnd* end : {&laser_end_, &vehicle_end_, &telemetry_end_}) open_pty(*end, ports);
  transport::CaptureOptions capture;
  capture.comment = "scenario " + scenario_.name + ", seed " + std::to_string(scenario_.seed);
  capture_ = std::make_unique<transport::Capture>(record_->path("wires.pcapng"), capture);
  const uint32_t laser_id = capture_->add_wire("laser", "SCIP 2.0, Hokuyo twin <-> SLAM board", 0, scenario_.bit_rates.laser);
  const uint32_t vehicle_id = capture_->add_wire("vehicle", "quad link, AR100B twin <-> nav board", 1, scenario_.bit_rates.vehicle);
  const uint32_t telemetry_id = capture_->add_wire("telemetry", "telemetry, SLAM board -> ground station", 2, scenario_.bit_rates.telemetry);
  laser_wire_ = std::make_unique<Wire>("laser", *laser_end_.link, *hokuyo_, capture_.get(), laser_id);
  vehicle_wire_ = std::make_unique<Wire>("vehicle", *vehicle_end_.link, *vehicle_, capture_.get(), vehicle_id);
  telemetry_wire_ = std::make_unique<Wire>("telemetry", *telemetry_end_.link, *ground_, capture_.get(), telemetry_id);

  {
    // The scenario's faults (rig/faults): hooks on the three wires, device faults, cables.
    faults::FaultTargets targets;
    targets.hokuyo = hokuyo_.get();
    targets.vehicle = vehicle_.get();
    targets.world = &scenario_.world;  // a door moves a wall here, then syncs the caster and the physics
    targets.caster = caster_.get();
    targets.physics = physics_.get();
    targets.cable = [this](const std::string& wire, bool connected, double t_s) { set_cable(wire, connected, t_s); };
    targets.event = [this](double t_s, const std::string& name, const nlohmann::json& d) { record_->event(t_s, name, d); };
    fault_plan_ = std::make_unique<faults::FaultPlan>(scenario_.faults, scenario_.seed, scenario_.bit_rates, targets);
    laser_wire_->set_fault_hook(fault_plan_->hook("laser"));
    vehicle_wire_->set_fault_hook(fault_plan_->hook("vehicle"));
    telemetry_wire_->set_fault_hook(fault_plan_->hook("telemetry"));
  }
  if (!hokuyo_noise_note_.empty()) std::cerr << "benchrig run: warning: " << hokuyo_noise_note_ << "\n";
  record_->event(0.0, "run_start", {{"scenario", scenario_.name}, {"seed", scenario_.seed},
                                    {"laser_port", laser_end_.name()},
                                    {"vehicle_port", vehicle_end_.name()},
                                    {"telemetry_port", telemetry_end_.name()}});
}

void Mission::start_firmware() {
  const auto exe = options_.icam_host.empty() ? default_icam_host() : options_.icam_host;
  const auto started = start_lockstep_firmware(firmware_, exe, firmware_args(), "build it, or pass --icam-host");
  clock_fd_ = started.clock_fd;  // LockstepMaster makes it blocking, with a receive time-out
  record_->event(0.0, "firmware_start", {{"pid", firmware_.pid()}, {"argv", started.argv}});
  lockstep_ = std::make_unique<LockstepMaster>(
      clock_fd_, std::vector<Wire*>{laser_wire_.get(), vehicle_wire_.get(), telemetry_wire_.get()},
      std::vector<icam::lockstep::PortKind>{icam::lockstep::PortKind::kLaser, icam::lockstep::PortKind::kVehicle,
                                            icam::lockstep::PortKind::kTelemetry});
  lockstep_->handshake(0);
}

std::vector<std::string> Mission::firmware_args() const {
  std::vector<std::string> argv = {"--laser", laser_end_.name(),
                                   "--vehicle", vehicle_end_.name(),
                                   "--telemetry", telemetry_end_.name(),
                                   "--laser-baud", std::to_string(scenario_.bit_rates.laser),
                                   "--vehicle-baud", std::to_string(scenario_.bit_rates.vehicle),
                                   "--telemetry-baud", std::to_string(scenario_.bit_rates.telemetry),
                                   "--model", scenario::to_string(scenario_.laser),
                                   "--altitude-m", fmt(scenario_.mission.altitude_m),
                                   "--wall-distance-m", fmt(scenario_.mission.wall_distance_m),
                                   "--speed-mps", fmt(scenario_.mission.speed_mps)};
  if (scenario_.mission.end.kind == scenario::EndKind::kTime) {
    argv.push_back("--mission-time-s");
    argv.push_back(fmt(scenario_.mission.end.after_s));
  }
  return argv;
}

void Mission::maintain_ports(double t_s, double now_s) {
  for (WireEnd* end : {&laser_end_, &vehicle_end_, &telemetry_end_})
    if (end->reopening) end->reopening->maintain(now_s);
  for (const auto& e : port_events_) {
    Wire* w = e.wire == "laser" ? laser_wire_.get() : e.wire == "vehicle" ? vehicle_wire_.get() : telemetry_wire_.get();
    const WireEnd& end = e.wire == "laser" ? laser_end_ : e.wire == "vehicle" ? vehicle_end_ : telemetry_end_;
    // While the port is away nothing reaches the board and nothing is read from it; the
    // devices run on (a real Hokuyo keeps scanning with its cable out).
    w->set_connected(e.event == transport::PortEvent::kBack);
    if (e.event == transport::PortEvent::kVanished) {
      record_->event(t_s, "port_vanished", {{"wire", e.wire}, {"port", end.name()}, {"reason", e.why},
                                            {"count", end.reopening->vanished_count()}});
      std::fprintf(stderr, "\nbenchrig run: the %s port %s vanished (%s); reopening it when it is back\n", e.wire.c_str(),
                   end.name().c_str(), e.why.c_str());
    } else {
      record_->event(t_s, "port_back", {{"wire", e.wire}, {"port", end.name()}, {"attempts", end.reopening->reopen_attempts()}});
      std::fprintf(stderr, "\nbenchrig run: the %s port %s is back\n", e.wire.c_str(), end.name().c_str());
    }
  }
  port_events_.clear();
}

void Mission::set_cable(const std::string& wire, bool connected, double t_s) {
  Wire* w = wire == "laser" ? laser_wire_.get() : wire == "vehicle" ? vehicle_wire_.get() : telemetry_wire_.get();
  const WireEnd& end = wire == "laser" ? laser_end_ : wire == "vehicle" ? vehicle_end_ : telemetry_end_;
  // A pty is closed (the firmware's tty hangs up) and a new one plugged in behind the same
  // path; a serial port or UDP socket cannot be unplugged from here, so the rig only stops
  // using it (nothing sent, nothing read) for the fault's duration.
  if (!connected) {
    w->set_connected(false);
    if (end.pty) end.pty->close();
  } else {
    if (end.pty) end.pty->reopen();
    w->set_connected(true);
  }
  record_->event(t_s, connected ? "cable_plugged" : "cable_pulled",
                 {{"wire", wire}, {"port", end.name()}, {"simulated", end.pty == nullptr}});
}

void Mission::step_physics_ms(double t_s) {
  if (fault_plan_) fault_plan_->step(t_s);
  // The pilot: take over, scripted sticks, give back.
  if (pilot_index_ < scenario_.pilot.size()) {
    const auto& ep = scenario_.pilot[pilot_index_];
    if (!pilot_active_ && t_s >= ep.take_over_s) {
      pilot_active_ = true;
      pilot_stick_index_ = 0;
      vehicle_->pilot_take_over({});
      record_->event(t_s, "pilot_take_over");
    }
    if (pilot_active_) {
      while (pilot_stick_index_ < ep.sticks.size() && ep.sticks[pilot_stick_index_].t_s <= t_s) {
        const auto& s = ep.sticks[pilot_stick_index_++];
        vehicle_->pilot_take_over({s.u_x, s.u_y, s.u_z, s.u_yaw});
      }
      if (t_s >= ep.give_back_s) {
        vehicle_->pilot_give_back();
        pilot_active_ = false;
        ++pilot_index_;
        record_->event(t_s, "pilot_give_back");
      }
    }
  }
  const auto sticks = vehicle_->effective_sticks();
  physics_->set_sticks({sticks.u_x, sticks.u_y, sticks.u_z, sticks.u_psi});
  physics_->step();
  const auto& s = physics_->state();
  physics_t_s_ = physics_->time_s();
  history_.add({physics_t_s_, s.position_m.x(), s.position_m.y(), s.position_m.z(), s.yaw_rad, s.roll_rad, s.pitch_rad});
  devices::ar100b::VehicleSensors sensors;
  sensors.altitude_m = s.position_m.z() - scenario_.world.start_altitude_m;
  sensors.climb_rate_mps = s.climb_rate_mps;
  sensors.yaw_rad = s.yaw_rad;
  sensors.roll_rad = s.roll_rad;
  sensors.pitch_rad = s.pitch_rad;
  if (fault_plan_) fault_plan_->adjust_vehicle_sensors(sensors, physics_t_s_);
  vehicle_->set_sensors(sensors);
  if (physics_t_s_ + 1e-9 >= next_truth_s_) {
    next_truth_s_ += kTruthPeriodS;
    truth_.push_back({physics_t_s_, s.position_m.x(), s.position_m.y(), s.yaw_rad});
    char line[256];
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%.4f,%.4f", physics_t_s_, s.position_m.x(),
                  s.position_m.y(), s.position_m.z(), s.yaw_rad, s.roll_rad, s.pitch_rad, s.velocity_mps.x(),
                  s.velocity_mps.y());
    record_->ground_truth().line(line);
  }
  while (crashes_seen_ < physics_->crashes().size()) {
    const auto& c = physics_->crashes()[crashes_seen_++];
    record_->event(c.time_s, "crash", {{"wall", c.wall_id}, {"x_m", c.position_m.x()}, {"y_m", c.position_m.y()},
                                       {"speed_mps", c.speed_mps}});
  }
}

void Mission::advance_to(double t1_s) {
  const double step_s = physics_->params().step_s;
  while (physics_t_s_ + step_s * 0.5 < t1_s) {
    step_physics_ms(physics_t_s_ + step_s);
    laser_wire_->advance_device(physics_t_s_);
    vehicle_wire_->advance_device(physics_t_s_);
    telemetry_wire_->advance_device(physics_t_s_);
    if (wall_clock_) {
      // A new MD block has just been queued towards the board: its last byte arrives when
      // the line to the board next goes idle.
      if (hokuyo_->stream_blocks_sent() != stream_blocks_seen_) {
        stream_blocks_seen_ = hokuyo_->stream_blocks_sent();
        scan_end_s_.push_back(laser_wire_->to_board_idle_at_s());
      }
      if (vehicle_->link_stats().frames_good != vehicle_frames_seen_) {
        vehicle_frames_seen_ = vehicle_->link_stats().frames_good;
        vehicle_command_s_.push_back(physics_t_s_);
      }
    }
  }
  laser_wire_->deliver_to_board(t1_s);
  vehicle_wire_->deliver_to_board(t1_s);
  telemetry_wire_->deliver_to_board(t1_s);
}

void Mission::tick(double /*t0_s*/, double t1_s) {
  advance_to(t1_s);
  // What the firmware sends while running up to t1 is on the line from t1 on: the rig sees the
  // board's bytes one tick late, so a device (which has already been advanced to t1) gets
  // them in order and at the line's pace instead of in bursts (lockstep's quantisation: one
  // tick each way, stated in the README).
  lockstep_->run_until(static_cast<uint64_t>(std::llround(t1_s * 1e6)), t1_s);
  record_board_progress(t1_s);
}

void Mission::record_board_progress(double t_s) {
  const auto& poses = ground_->pose_track();
  for (; poses_recorded_ < poses.size(); ++poses_recorded_) {
    const auto& p = poses[poses_recorded_];
    // A gap in the firmware's pose stream (it sends none while its laser is in a fault): the
    // fault table's time to recover (scripts/fault_table.py) is measured from these.
    if (poses_recorded_ > 0 && p.received_s - poses[poses_recorded_ - 1].received_s > kPoseGapS) {
      const double from_s = poses[poses_recorded_ - 1].received_s;
      record_->event(p.received_s, "firmware_pose_gap", {{"from_s", from_s}, {"gap_s", p.received_s - from_s}});
    }
    char line[160];
    std::snprintf(line, sizeof line, "%.3f,%u,%.4f,%.4f,%.5f", p.received_s, p.stamp_ms, p.x_m, p.y_m, p.yaw_rad);
    record_->board_pose().line(line);
  }
  if (const auto& st = ground_->slam_stats(); st && st->step != last_slam_step_) {
    last_slam_step_ = st->step;
    ++slam_steps_;
    slam_step_us_max_ = std::max(slam_step_us_max_, static_cast<double>(st->cycle_time_us));
    const TruePose p = history_.at(st->stamp_ms / 1000.0);
    scans_used_.push_back({st->stamp_ms / 1000.0, p.x_m, p.y_m});
  }
  // The firmware's own view, for the fault table: each change of its MissionStatus and each
  // rise of one of its FaultCounters (both 1 Hz on the telemetry).
  if (const auto& ms = ground_->mission_status(); ms) {
    const std::array<int, 3> status{static_cast<int>(ms->mission), static_cast<int>(ms->phase),
                                    static_cast<int>(ms->slam)};
    if (status != last_firmware_status_) {
      last_firmware_status_ = status;
      record_->event(t_s, "firmware_status", {{"mission", status[0]}, {"phase", status[1]}, {"slam", status[2]}});
    }
  }
  for (const auto& [source, fc] : ground_->fault_counters()) {
    auto& seen = firmware_counters_seen_[source];
    for (std::size_t i = 0; i < icam::telemetry::kFaultCount; ++i) {
      if (fc.counters[i] <= seen[i]) continue;
      record_->event(t_s, "firmware_fault", {{"source", source},
                                             {"counter", icam::telemetry::fault_name(static_cast<icam::telemetry::Fault>(i))},
                                             {"value", fc.counters[i]}, {"was", seen[i]}});
      seen[i] = fc.counters[i];
    }
  }
  if (!mission_complete_s_) {
    if (const auto& ms = ground_->mission_status(); ms && ms->mission == icam::telemetry::MissionState::kComplete) {
      mission_complete_s_ = t_s;
      record_->event(t_s, "mission_complete");
    }
  }
}

void Mission::progress(double t_s, bool final_line) {
  if (options_.quiet) return;
  const auto now = std::chrono::steady_clock::now();
  if (!final_line && now - last_progress_ < std::chrono::duration<double>(kProgressPeriodS)) return;
  last_progress_ = now;
  const double wall_s = std::chrono::duration<double>(now - wall_start_).count();
  const auto& ms = ground_->mission_status();
  const char* phase = "starting";
  if (ms) {
    switch (ms->phase) {
      case icam::telemetry::FlightPhase::kOnGround: phase = "on ground"; break;
      case icam::telemetry::FlightPhase::kTakeOff: phase = "take-off"; break;
      case icam::telemetry::FlightPhase::kHover: phase = "hover"; break;
      case icam::telemetry::FlightPhase::kWallFollow: phase = "wall follow"; break;
      case icam::telemetry::FlightPhase::kTurnOnSpot: phase = "turn on spot"; break;
      case icam::telemetry::FlightPhase::kLanding: phase = "landing"; break;
      case icam::telemetry::FlightPhase::kManual: phase = "manual"; break;
      case icam::telemetry::FlightPhase::kFailsafe: phase = "failsafe"; break;
    }
  }
  auto rate = [t_s](uint64_t bytes) { return t_s > 0 ? static_cast<double>(bytes) / t_s / 1000.0 : 0.0; };
  std::fprintf(stderr, "\rt %7.1f s  x%-6.0f %-13s laser %.1f/%.1f kB/s  vehicle %.2f/%.2f  telemetry %.2f kB/s  map %zu lines%s",
               t_s, wall_s > 0 ? t_s / wall_s : 0.0, phase, rate(laser_wire_->stats().bytes_to_board),
               rate(laser_wire_->stats().bytes_from_board), rate(vehicle_wire_->stats().bytes_to_board),
               rate(vehicle_wire_->stats().bytes_from_board), rate(telemetry_wire_->stats().bytes_from_board),
               ground_->map().size(), final_line ? "\n" : "");
  std::fflush(stderr);
}

report::Report Mission::new_report() const {
  report::Report r;
  r.clock = options_.target == Target::kHost ? report::ClockMode::lockstep : report::ClockMode::wall;
  for (const auto& c : scenario_.pass_criteria)
    r.criteria.push_back({c.metric, report::parse_compare_op(scenario::to_string(c.op)), c.limit});
  return r;
}

void Mission::write_partial_report(double t_s) {
  report::Report r = new_report();
  r.aborted = true;
  r.abort_reason = "run in progress: this report was written at t = " + fmt(t_s, 1) + " s";
  r.metrics.sim_time_s = t_s;
  r.metrics.slam_steps = slam_steps_;
  r.metrics.collisions = static_cast<int64_t>(physics_->crashes().size());
  report::write_report_json(record_->path("report.json"), r);
}

int Mission::run() {
  try {
    open_bench_links();
  } catch (const transport::TransportError& e) {
    // A port that does not exist, is not a serial port, is busy or refuses the rate: the
    // user named it. Only the OS failing while opening is the rig's fault.
    std::cerr << "benchrig run: " << e.what() << "\n";
    return e.kind() == transport::ErrorKind::kIo ? cli::kRigFault : cli::kBadInput;
  }
  try {
    setup();
  } catch (const std::exception& e) {
    std::cerr << "benchrig run: cannot set up the run: " << e.what() << "\n";
    return cli::kRigFault;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
  wall_start_ = std::chrono::steady_clock::now();
  last_progress_ = wall_start_;
  double t_s = 0.0;
  if (options_.target != Target::kHost) {
    t_s = run_wall_clock();
    sim_end_s_ = t_s;
    progress(t_s, true);
    return finish();
  }
  try {
    start_firmware();
    const double tick_s = options_.tick_s;
    for (;;) {
      if (g_signal != 0) {
        aborted_ = true;
        abort_reason_ = g_signal == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)";
        break;
      }
      const double t1 = t_s + tick_s;
      tick(t_s, t1);
      t_s = t1;
      if (!physics_->crashes().empty()) break;  // a crash ends the run: it has failed
      if (grace_over(t_s)) break;
      if (t_s >= scenario_.time_limit_s) {
        record_->event(t_s, "time_limit");
        break;
      }
      if (t_s >= next_partial_report_s_) {
        next_partial_report_s_ += kPartialReportPeriodS;
        write_partial_report(t_s);
      }
      progress(t_s, false);
    }
    lockstep_->quit(icam::lockstep::QuitReason::kEndOfRun);
  } catch (const std::exception& e) {
    aborted_ = true;
    std::string why = e.what();
    firmware_.stop(300);
    if (auto ex = firmware_.poll_exit()) why = "icam-host ended (" + *ex + "): " + why;
    abort_reason_ = why;
    record_->event(t_s, "rig_fault", {{"reason", why}});
    std::cerr << "\nbenchrig run: " << why << "\n";
  }
  sim_end_s_ = t_s;
  firmware_.stop(1000);
  progress(t_s, true);
  return finish();
}

int Mission::finish() {
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  // What the run leaves to score, in rig/report's terms: the board's map and poses (board
  // frame, placed by the start pose), the true path and the scans the SLAM used.
  report::RunRecord rec;
  rec.plan = floor_plan(scenario_.world);
  rec.start = {scenario_.world.start.x_m, scenario_.world.start.y_m, scenario_.world.start.yaw_rad};
  for (const auto& [id, l] : ground_->map())
    rec.board_lines.push_back({id, l.axis == icam::telemetry::Axis::kX ? report::Axis::x : report::Axis::y,
                               l.offset_mm / 1000.0, l.from_mm / 1000.0, l.to_mm / 1000.0});
  for (const auto& p : ground_->pose_track()) rec.board_estimate.push_back({p.stamp_ms / 1000.0, p.x_m, p.y_m, p.yaw_rad});
  rec.true_path = truth_;
  rec.scans = scans_used_;
  report::ScoringOptions scoring;
  scoring.map.altitude_m = scenario_.mission.altitude_m;
  scoring.map.visibility.laser_range_m = laser_reach_m(scenario_.laser);
  const report::ScoredRun scored = report::score_run(rec, scoring);
  for (const std::string* error : {&scored.map_error, &scored.path_error})
    if (!error->empty()) record_->event(sim_end_s_, "report_error", {{"reason", *error}});

  report::Report r = new_report();
  r.aborted = aborted_;
  r.abort_reason = abort_reason_;
  report::set_scored_metrics(r.metrics, scored);
  r.metrics.collisions = static_cast<int64_t>(physics_->crashes().size());
  r.metrics.mission_complete = mission_complete_s_.has_value();
  report::set_times(r.metrics, sim_end_s_, wall_s);
  r.metrics.slam_steps = slam_steps_;
  r.metrics.slam_step_us_max = slam_steps_ > 0 ? slam_step_us_max_ : report::kNoValue;
  {
    const auto& fcs = ground_->fault_counters();
    const auto slam_board = fcs.find(icam::telemetry::kSourceSlamBoard);
    if (slam_board != fcs.end()) {
      r.metrics.stop_timeouts = slam_board->second[icam::telemetry::Fault::kStopTimeouts];
      r.metrics.map_lines_seen_through = slam_board->second[icam::telemetry::Fault::kMapSeenThrough];
    }
  }
  {
    report::WireStats w{"laser", laser_wire_->stats().bytes_to_board, laser_wire_->stats().bytes_from_board};
    const auto& cc = hokuyo_->command_counters();
    w.frames_good = cc.commands;
    w.checksum_errors = 0;
    uint64_t command_errors = 0;
    for (uint32_t e : cc.errors) command_errors += e;
    w.resyncs = command_errors;
    r.wires.push_back(w);
    const auto& vs = vehicle_->link_stats();
    r.wires.push_back({"vehicle", vehicle_wire_->stats().bytes_to_board, vehicle_wire_->stats().bytes_from_board,
                       vs.frames_good, vs.crc_errors, vs.errors()});
    const auto& ts = ground_->link_stats();
    r.wires.push_back({"telemetry", telemetry_wire_->stats().bytes_to_board, telemetry_wire_->stats().bytes_from_board,
                       ts.frames_good, ts.crc_errors, ts.errors()});
  }
  // map.svg, map.pgm + map.yaml, map_lines.csv, then report.json; the sections below add to
  // report.json. A figure or map that cannot be written costs neither the verdict nor them.
  report::RunOutputOptions outputs;
  outputs.svg.altitude_m = scenario_.mission.altitude_m;
  outputs.svg.title = scenario_.name + " (seed " + std::to_string(scenario_.seed) + ")";
  outputs.caption_metrics = false;  // benchrig's figure has its title only; the numbers are in report.json
  bool outputs_written = true;
  try {
    report::write_run_outputs(record_->dir(), rec, scored, r, outputs);
  } catch (const report::ReportWriteError& e) {
    outputs_written = false;
    record_->event(sim_end_s_, "report_error", {{"reason", e.what()}});
    std::cerr << "benchrig run: " << e.what() << "\n";
  }
  if (fault_plan_) {
    // Every injected fault, counted, next to the metrics it may have cost.
    nlohmann::json faults = {{"injected_total", fault_plan_->total_injected()}, {"entries", fault_plan_->summary()}};
    faults["laser_bytes_lost_unplugged"] = laser_wire_->bytes_lost_unplugged();
    // What the firmware detected: its FaultCounters telemetry (last received, per board).
    nlohmann::json fw = nlohmann::json::object();
    for (const auto& [source, fc] : ground_->fault_counters()) {
      nlohmann::json c = nlohmann::json::object();
      for (std::size_t i = 0; i < icam::telemetry::kFaultCount; ++i)
        if (fc.counters[i] != 0) c[icam::telemetry::fault_name(static_cast<icam::telemetry::Fault>(i))] = fc.counters[i];
      fw[std::to_string(source)] = c;
    }
    faults["firmware_fault_counters"] = fw;
    const auto& hc = hokuyo_->faults();
    faults["hokuyo"] = {{"forced_statuses_sent", hc.forced_statuses_sent}, {"streams_stopped", hc.streams_stopped},
                        {"stuck_scans_sent", hc.stuck_scans_sent}, {"repeated_stamps_sent", hc.repeated_stamps_sent},
                        {"stamp_jumps_sent", hc.stamp_jumps_sent}, {"scip11_replies_sent", hc.scip11_replies_sent},
                        {"stream_blocks_sent", hokuyo_->stream_blocks_sent()}};
    try {
      std::ifstream in(record_->path("report.json"));
      nlohmann::json j = nlohmann::json::parse(in);
      j["faults"] = faults;
      record_->write_atomically("report.json", j.dump(2) + "\n");
    } catch (const std::exception& e) {
      record_->event(sim_end_s_, "report_error", {{"reason", std::string("faults: ") + e.what()}});
    }
    record_->event(sim_end_s_, "faults", faults);
  }

  if (options_.target == Target::kHost) {
    // The CPU the run cost, per process (getrusage: the rig itself, and icam-host, reaped by
    // now). On a shared machine the wall time measures the load; these do not (much).
    rusage self{}, children{};
    ::getrusage(RUSAGE_SELF, &self);
    ::getrusage(RUSAGE_CHILDREN, &children);
    auto seconds = [](const timeval& tv) { return static_cast<double>(tv.tv_sec) + static_cast<double>(tv.tv_usec) * 1e-6; };
    const double rig_s = seconds(self.ru_utime) + seconds(self.ru_stime);
    const double fw_s = seconds(children.ru_utime) + seconds(children.ru_stime);
    nlohmann::json cpu = {{"what", "CPU time (user + system) of benchrig and of icam-host over the whole run, and per "
                                   "simulated second; cpu_real_time_factor = simulated time / both CPU times"},
                          {"rig_user_s", seconds(self.ru_utime)}, {"rig_sys_s", seconds(self.ru_stime)},
                          {"firmware_user_s", seconds(children.ru_utime)}, {"firmware_sys_s", seconds(children.ru_stime)},
                          {"rig_context_switches", self.ru_nvcsw + self.ru_nivcsw},
                          {"lockstep_ticks", lockstep_ ? lockstep_->ticks() : 0}};
    if (sim_end_s_ > 0) {
      cpu["rig_ms_per_sim_s"] = rig_s / sim_end_s_ * 1e3;
      cpu["firmware_ms_per_sim_s"] = fw_s / sim_end_s_ * 1e3;
      if (rig_s + fw_s > 0) cpu["cpu_real_time_factor"] = sim_end_s_ / (rig_s + fw_s);
    }
    try {
      std::ifstream in(record_->path("report.json"));
      nlohmann::json j = nlohmann::json::parse(in);
      j["cpu"] = cpu;
      record_->write_atomically("report.json", j.dump(2) + "\n");
    } catch (const std::exception& e) {
      record_->event(sim_end_s_, "report_error", {{"reason", std::string("cpu: ") + e.what()}});
    }
  }

  if (wall_clock_) {
    // Per-port figures of a wall-clock run. Simulated time is wall time here (the physics
    // steps in real time from the firmware's first byte), so these are real latencies.
    std::vector<double> pose_s, telemetry_gap_s;
    for (const auto& p : ground_->pose_track()) pose_s.push_back(p.received_s);
    nlohmann::json latency = {
        {"what", "laser.scan_to_pose: from the last byte of the newest MD block the rig wrote to the laser "
                 "port to each pose the board sent on the telemetry port; vehicle.command_interval and "
                 "telemetry.pose_interval: between consecutive frames the board sent (their spread is the "
                 "jitter); loop_late: how late the rig's 1 ms period ran"},
        {"laser", {{"scan_to_pose", summarize_durations_ms(ages_since_latest(scan_end_s_, pose_s))},
                   {"scans_written", scan_end_s_.size()}}},
        {"vehicle", {{"command_interval", summarize_durations_ms(intervals(vehicle_command_s_))}}},
        {"telemetry", {{"pose_interval", summarize_durations_ms(intervals(pose_s))}}},
        {"loop_late", loop_jitter_}};
    nlohmann::json ports = nlohmann::json::object();
    for (const WireEnd* end : {&laser_end_, &vehicle_end_, &telemetry_end_}) {
      nlohmann::json p = {{"port", end->name()}, {"bit_rate", end->spec.bit_rate}};
      if (end->reopening)
        p.update({{"vanished", end->reopening->vanished_count()}, {"reopened", end->reopening->reopened_count()},
                  {"bytes_lost_while_away", end->reopening->bytes_lost_while_down()}, {"up_at_end", end->reopening->is_up()}});
      ports[end->spec.wire] = p;
    }
    try {
      std::ifstream in(record_->path("report.json"));
      nlohmann::json j = nlohmann::json::parse(in);
      j["latency"] = latency;
      j["ports"] = ports;
      record_->write_atomically("report.json", j.dump(2) + "\n");
    } catch (const std::exception& e) {
      record_->event(sim_end_s_, "report_error", {{"reason", std::string("latency: ") + e.what()}});
    }
    record_->event(sim_end_s_, "latency", latency);
  }

  {
    const auto& gc = ground_->counters();
    record_->event(sim_end_s_, "ground_station",
                   {{"map_adds", gc.map_adds}, {"map_updates", gc.map_updates}, {"map_removes", gc.map_removes},
                    {"snapshot_lines", gc.snapshot_lines}, {"revision_gaps", gc.revision_gaps},
                    {"checksum_matches", gc.checksum_matches}, {"checksum_mismatches", gc.checksum_mismatches},
                    {"snapshots_started", gc.snapshots_started}, {"snapshots_completed", gc.snapshots_completed},
                    {"resend_requests_sent", gc.resend_requests_sent}, {"map_in_sync", ground_->map_in_sync()},
                    {"frames_good", ground_->link_stats().frames_good}, {"frame_errors", ground_->link_stats().errors()},
                    {"bytes_dropped", ground_->link_stats().bytes_dropped}});
  }
  record_->event(sim_end_s_, "run_end", {{"passed", report::report_passed(r)}, {"aborted", aborted_}});

  const bool passed = report::report_passed(r);
  std::printf("%s: %s%s\n", scenario_.name.c_str(), passed ? "PASSED" : "FAILED",
              aborted_ ? (" (aborted: " + abort_reason_ + ")").c_str() : "");
  std::printf("  map: %lld lines, mean error %s m, max %s m, precision %s, recall %s, double lines %lld\n",
              static_cast<long long>(r.metrics.map_lines), fmt(r.metrics.map_mean_error_m).c_str(),
              fmt(r.metrics.map_max_error_m).c_str(), fmt(r.metrics.map_precision).c_str(),
              fmt(r.metrics.wall_recall).c_str(), static_cast<long long>(r.metrics.double_lines));
  std::printf("  heading rms %s deg (max %s), final position error %s m, collisions %lld, mission %s\n",
              fmt(r.metrics.heading_rms_deg, 2).c_str(), fmt(r.metrics.heading_max_deg, 2).c_str(),
              fmt(r.metrics.final_position_error_m).c_str(), static_cast<long long>(r.metrics.collisions),
              r.metrics.mission_complete ? "complete" : "not complete");
  std::printf("  %s s simulated in %s s (x%s), %lld SLAM steps\n", fmt(sim_end_s_, 1).c_str(), fmt(wall_s, 1).c_str(),
              fmt(r.metrics.real_time_factor, 0).c_str(), static_cast<long long>(slam_steps_));
  for (const auto& c : report::evaluate_criteria(r.criteria, r.metrics))
    if (!c.passed) std::printf("  failed: %s = %s (limit %s %s)\n", c.name.c_str(), fmt(c.value).c_str(),
                               report::compare_op_text(c.op), fmt(c.limit).c_str());
  std::printf("  run folder: %s\n  map: %s\n", record_->dir().c_str(), record_->path("map.svg").c_str());
  if (aborted_ || !outputs_written) return cli::kRigFault;
  return passed ? cli::kPassed : cli::kCriteriaNotMet;
}

double Mission::run_wall_clock() {
  // Real time: the boards (or a host build started separately) keep their own clocks. The
  // simulation starts when the firmware first speaks (its SCIP client's empty line or QT, or
  // the nav board's first command), so a firmware started a little later misses nothing.
  wall_clock_ = true;
  std::string command = "icam-host";
  for (const auto& a : firmware_args()) command += " " + shell_quote(a);
  const bool serial = options_.target == Target::kSerial;
  std::printf("%s\n  laser     %s\n  vehicle   %s\n  telemetry %s\n",
              serial ? "the boards' ports:" : "ports (open these from the firmware):", laser_end_.name().c_str(),
              vehicle_end_.name().c_str(), telemetry_end_.name().c_str());
  std::printf("start the firmware: %s\n", command.c_str());
  std::printf("waiting up to %s s for the boards to speak...\n", fmt(options_.firmware_wait_s, 0).c_str());
  std::fflush(stdout);
  nlohmann::json ports = {{"laser", laser_end_.name()},
                          {"vehicle", vehicle_end_.name()},
                          {"telemetry", telemetry_end_.name()},
                          {"firmware_args", firmware_args()}};
  record_->write_atomically("ports.json", ports.dump(2) + "\n");
  using clock = std::chrono::steady_clock;
  const auto wait_start = clock::now();
  const auto wait_limit = std::chrono::duration<double>(options_.firmware_wait_s);
  auto elapsed_s = [&] { return std::chrono::duration<double>(clock::now() - wait_start).count(); };
  int waited_periods = 0;
  while (laser_wire_->collect_from_board(0.0) == 0 && vehicle_wire_->collect_from_board(0.0) == 0) {
    if (g_signal != 0 || clock::now() - wait_start > wait_limit) {
      aborted_ = true;
      abort_reason_ = g_signal != 0 ? "interrupted while waiting for the firmware"
                                    : "no firmware spoke on the ports within " + fmt(options_.firmware_wait_s, 0) +
                                          " s (--wait-s)";
      return 0.0;
    }
    if (++waited_periods % kMaintainPeriods == 0) maintain_ports(0.0, elapsed_s());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  record_->event(0.0, "firmware_detected");
  const auto t0 = clock::now();
  wall_start_ = t0;
  const double period_s = physics_->params().step_s;
  std::vector<double> lateness_s;
  double t_s = 0.0;
  try {
    for (;;) {
      if (g_signal != 0) {
        aborted_ = true;
        abort_reason_ = g_signal == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)";
        break;
      }
      const double next = t_s + period_s;
      const auto due = t0 + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(next));
      std::this_thread::sleep_until(due);
      const double late = std::chrono::duration<double>(clock::now() - due).count();
      lateness_s.push_back(late);
      // Bytes the firmware wrote since the last period are on the line from now on.
      laser_wire_->collect_from_board(t_s);
      vehicle_wire_->collect_from_board(t_s);
      telemetry_wire_->collect_from_board(t_s);
      advance_to(next);
      t_s = next;
      const int64_t period_index = static_cast<int64_t>(std::llround(t_s / period_s));
      if (period_index % kMaintainPeriods == 0) maintain_ports(t_s, elapsed_s());
      if (period_index % 100 == 0) {
        laser_wire_->refresh_board_bit_rate();
        vehicle_wire_->refresh_board_bit_rate();
        telemetry_wire_->refresh_board_bit_rate();
        record_board_progress(t_s);
      }
      if (!physics_->crashes().empty()) break;
      if (grace_over(t_s)) break;
      if (t_s >= scenario_.time_limit_s) {
        record_->event(t_s, "time_limit");
        break;
      }
      progress(t_s, false);
    }
  } catch (const std::exception& e) {
    aborted_ = true;
    abort_reason_ = e.what();
  }
  record_board_progress(t_s);
  if (!lateness_s.empty()) {
    std::sort(lateness_s.begin(), lateness_s.end());
    auto q = [&](double f) { return lateness_s[static_cast<std::size_t>(f * static_cast<double>(lateness_s.size() - 1))]; };
    loop_jitter_ = {{"period_ms", period_s * 1e3}, {"late_p50_ms", q(0.5) * 1e3}, {"late_p99_ms", q(0.99) * 1e3},
                    {"late_max_ms", lateness_s.back() * 1e3}, {"periods", lateness_s.size()}};
    record_->event(t_s, "wall_clock_jitter", loop_jitter_);
  }
  maintain_ports(t_s, elapsed_s());
  return t_s;
}

}  // namespace

int run_mission(const RunOptions& options) {
  scenario::Scenario scenario;
  try {
    scenario = scenario::load_scenario(options.scenario_file);
    faults::validate_faults(scenario.faults, &scenario.world);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << "benchrig run: " << e.what() << "\n";
    return cli::kBadInput;
  }
  PortPlan plan;
  try {
    plan = plan_ports(options.target, options.ports, scenario.ports, scenario.bit_rates);
  } catch (const PortError& e) {
    std::cerr << "benchrig run: " << e.what() << "\n";
    return cli::kBadInput;
  }
  Mission mission(options, std::move(scenario), std::move(plan));
  return mission.run();
}

}  // namespace rig::sim
