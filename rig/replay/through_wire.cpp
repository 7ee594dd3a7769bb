#include "rig/replay/through_wire.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "rig/devices/ar100b/ar100b_device.h"
#include "rig/devices/ground_station/ground_station.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "rig/replay/log_scan_server.h"
#include "rig/replay/scip_step_map.h"
#include "rig/sim/child_process.h"
#include "rig/sim/lockstep_master.h"
#include "rig/sim/wire.h"
#include "rig/transport/pty_link.h"

namespace rig::replay {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kDeviceStepS = 0.001;        // s: the devices advance in 1 ms steps (as in benchrig run)
constexpr uint32_t kLaserBitRate = 115200;    // bit/s: icam-host's default laser tty rate
constexpr uint32_t kTelemetryBitRate = 115200;
constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kBoardScanPeriodS = 0.2;   // s: the board's scans (SlamBoardParams::scan_period_ms)
constexpr double kBoardFrozenScans = 2.0;   // ScanHealthParams::frozen_scans's default
constexpr double kMaxFrozenScans = 50.0;    // ... and its range's top
constexpr double kCopyEpsilon = 1e-9;       // a period of exactly k sweeps is k, not k + 1
constexpr double kProgressPeriodS = 1.0;      // s of wall time between progress lines
constexpr double kCopyShareWarning = 0.5;     // share of sweeps showing the previous scan worth a warning
constexpr int kStopGraceMs = 1000;         // ms: icam-host's SIGTERM-to-SIGKILL grace at the end
constexpr int kStopGraceOnFaultMs = 300;   // ms: the same after a rig fault (as benchrig run)
std::string fmt(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// The odometry heading at replay-clock time t [s]: linear between the scans' odom fields
// (the from-bag files' odometry is itself interpolated at the scan times).
double odometry_yaw_rad(const CarmenLog& log, const std::vector<double>& t_s, double t) {
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  if (it == t_s.begin()) return log.scans.front().odom.theta_rad;
  if (it == t_s.end()) return log.scans[t_s.size() - 1].odom.theta_rad;
  const auto k = static_cast<std::size_t>(it - t_s.begin());
  const double a = log.scans[k - 1].odom.theta_rad, b = log.scans[k].odom.theta_rad;
  const double span = t_s[k] - t_s[k - 1];
  const double f = span > 0.0 ? (t - t_s[k - 1]) / span : 0.0;
  return wrap_pi(a + f * wrap_pi(b - a));
}

void close_on_exec(int fd) { ::fcntl(fd, F_SETFD, ::fcntl(fd, F_GETFD) | FD_CLOEXEC); }

}  // namespace

ReplayResult replay_through_wire(const CarmenLog& log, const ReplayOptions& o, const WireOptions& w,
                                 Json* wire_report) {
  ReplayResult r;
  r.scans = log.scans.size();
  if (log.scans.empty()) return r;
  if (!(w.tick_s >= 0.001 && w.tick_s <= 0.05)) throw std::invalid_argument("--through-wire: tick must be 1..50 ms");
  const devices::hokuyo::HokuyoModel* model = devices::hokuyo::find_model(w.model);
  if (model == nullptr) throw std::invalid_argument("--through-wire: unknown laser model '" + w.model + "'");

  const ScanClock clock = scan_clock(log, o);
  r.nominal_clock = clock.nominal;
  r.scan_period_s = clock.period_s;
  const std::optional<ReplayStart> start = find_start(log, o);
  if (!start) return r;
  r.started = true;
  r.start_scan = start->scan;
  r.initial_yaw_rad = start->yaw_rad;
  const std::size_t end_scan =
      w.max_scans > 0 ? std::min(log.scans.size(), start->scan + w.max_scans) : log.scans.size();
  const std::vector<double> t_s(clock.t_s.begin(), clock.t_s.begin() + static_cast<std::ptrdiff_t>(end_scan));

  const std::size_t beams = log.scans[start->scan].ranges_m.size();
  const StepMap step_map = map_beams_to_steps(beams, beam_first_angle_rad(o), beam_step_rad(beams, o), *model);
  LogScanServer server(log, t_s, start->scan, step_map, *model, o.no_return_m);

  // The twins. Their own errors are off: the log's ranges and heading are the measurements.
  devices::hokuyo::HokuyoOptions ho;
  ho.model = w.model;
  ho.seed = w.seed;
  ho.measurement.noise = false;
  devices::hokuyo::HokuyoDevice hokuyo(ho, server.source());
  server.follow(&hokuyo);
  devices::ar100b::Ar100bOptions vo;
  vo.seed = w.seed;
  vo.yaw.noise_sd_rad = 0.0;
  vo.yaw.drift_walk_rad_per_sqrt_s = 0.0;
  vo.yaw.disturbance_sd_rad = 0.0;
  vo.barometer.noise_sd_m = 0.0;
  vo.barometer.bias_walk_m_per_sqrt_s = 0.0;
  vo.barometer.drift_rate_mps = 0.0;
  vo.barometer.climb_noise_sd_mps = 0.0;
  devices::ar100b::Ar100bDevice vehicle(vo);
  vehicle.pilot_take_over({});  // on the bench: the nav board must not start a mission
  devices::ground_station::GroundStation ground{devices::ground_station::GroundStationOptions{}};

  std::filesystem::create_directories(w.ports_dir);
  transport::PtyLink laser_pty(w.ports_dir / "laser", kLaserBitRate);
  transport::PtyLink vehicle_pty(w.ports_dir / "vehicle", vo.bit_rate);
  transport::PtyLink telemetry_pty(w.ports_dir / "telemetry", kTelemetryBitRate);
  // The firmware must not inherit the masters (rig/sim does the same).
  for (int fd : {laser_pty.fd(), vehicle_pty.fd(), telemetry_pty.fd()}) close_on_exec(fd);
  sim::Wire laser_wire("laser", laser_pty, hokuyo, nullptr, 0);
  sim::Wire vehicle_wire("vehicle", vehicle_pty, vehicle, nullptr, 1);
  sim::Wire telemetry_wire("telemetry", telemetry_pty, ground, nullptr, 2);

  std::vector<std::string> args = {"--laser", laser_pty.link_path().string(),
                                   "--vehicle", vehicle_pty.link_path().string(),
                                   "--telemetry", telemetry_pty.link_path().string(),
                                   "--laser-baud", std::to_string(kLaserBitRate),
                                   "--vehicle-baud", std::to_string(vo.bit_rate),
                                   "--telemetry-baud", std::to_string(kTelemetryBitRate),
                                   "--model", w.model};
  // The board gets the replay's SLAM and heading parameters and the start heading.
  for (const std::string& name : param_names()) {
    if (replay_only_param(name)) continue;
    args.push_back("--param");
    args.push_back(name + "=" + fmt(get_param(o, name)));
  }
  args.push_back("--param");
  args.push_back("initial_yaw_deg=" + fmt(start->yaw_rad * kDegPerRad));
  // A log on a nominal clock (keyframes, no usable stamps) slower than the board's 5 scans/s
  // shows each keyframe on several sweeps in a row: that is what such a log is, not a frozen
  // laser. The board still ignores every copy (scan health never uses one); it is told only
  // how many in a row to expect before it calls the laser frozen.
  const double copies_in_a_row = std::ceil(clock.period_s / kBoardScanPeriodS - kCopyEpsilon);
  double frozen_scans_told = 0.0;  // 0: the board's own
  if (clock.nominal && copies_in_a_row >= kBoardFrozenScans) {
    frozen_scans_told = std::min(copies_in_a_row + 1.0, kMaxFrozenScans);
    args.push_back("--param");
    args.push_back("scan_health.frozen_scans=" + fmt(frozen_scans_told));
  }
  if (w.beam_steps) {
    if (step_map.first_step < 0) throw std::invalid_argument("--beam-steps: no beam lands on a step of the " + w.model);
    for (const std::string& a : {"laser.start_step=" + std::to_string(step_map.first_step),
                                 "laser.end_step=" + std::to_string(step_map.last_step), std::string("laser.cluster=1")}) {
      args.push_back("--param");
      args.push_back(a);
    }
  }

  const auto exe = w.icam_host.empty() ? sim::default_icam_host() : w.icam_host;
  sim::ChildProcess firmware;
  const int clock_fd = sim::start_lockstep_firmware(firmware, exe, args, "build icam-host").clock_fd;

  const auto wall_start = std::chrono::steady_clock::now();
  auto last_progress = wall_start;
  double t = 0.0;
  double device_t = 0.0;
  uint64_t ticks = 0;
  try {
    sim::LockstepMaster lockstep(clock_fd, {&laser_wire, &vehicle_wire, &telemetry_wire},
                                 {icam::lockstep::PortKind::kLaser, icam::lockstep::PortKind::kVehicle,
                                  icam::lockstep::PortKind::kTelemetry});
    lockstep.handshake(0);
    for (;;) {
      const double t1 = t + w.tick_s;
      while (device_t + kDeviceStepS * 0.5 < t1) {
        device_t += kDeviceStepS;
        devices::ar100b::VehicleSensors sensors;  // on the ground, level
        // Until the log starts the IMU holds the first scan's heading: no jump at the start.
        if (o.use_odometry)
          sensors.yaw_rad = odometry_yaw_rad(log, t_s, server.started() ? server.log_time_s(device_t) : t_s[start->scan]);
        vehicle.set_sensors(sensors);
        laser_wire.advance_device(device_t);
        vehicle_wire.advance_device(device_t);
        telemetry_wire.advance_device(device_t);
      }
      laser_wire.deliver_to_board(t1);
      vehicle_wire.deliver_to_board(t1);
      telemetry_wire.deliver_to_board(t1);
      lockstep.run_until(static_cast<uint64_t>(std::llround(t1 * 1e6)), t1);
      ++ticks;
      t = t1;
      if (!server.started() && t > w.connect_timeout_s)
        throw std::runtime_error("the SLAM board did not start streaming from the laser within " +
                                 fmt(w.connect_timeout_s) + " s");
      if (server.started() && server.finished(t - w.lead_out_s)) break;
      if (w.progress && std::chrono::steady_clock::now() - last_progress > std::chrono::duration<double>(kProgressPeriodS)) {
        last_progress = std::chrono::steady_clock::now();
        const double wall = std::chrono::duration<double>(last_progress - wall_start).count();
        std::fprintf(stderr, "\rthrough the wire: log %7.1f of %7.1f s  x%-5.0f poses %zu  map %zu lines",
                     server.started() ? server.log_time_s(t) : 0.0, t_s.back(), wall > 0 ? t / wall : 0.0,
                     ground.pose_track().size(), ground.map().size());
        std::fflush(stderr);
      }
    }
    lockstep.quit(icam::lockstep::QuitReason::kEndOfRun);
  } catch (const std::exception& e) {
    std::string why = e.what();
    firmware.stop(kStopGraceOnFaultMs);
    if (auto ex = firmware.poll_exit()) why = "icam-host ended (" + *ex + "): " + why;
    ::close(clock_fd);
    throw std::runtime_error(why);
  }
  firmware.stop(kStopGraceMs);
  ::close(clock_fd);
  if (w.progress) std::fprintf(stderr, "\n");
  r.run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // Each telemetry pose back to the sweep it came from: its stamp is that sweep's step-0
  // time on the board's clock (the laser's time stamp, mapped by the SCIP client).
  const std::vector<ServedSweep>& served = server.served();
  const double stream_period_s = served.size() > 1 ? served[1].start_s - served[0].start_s : model->period_s();
  std::map<std::size_t, ScanEstimate> by_scan;
  std::size_t unmatched = 0, duplicates = 0, quality_zero = 0;
  double match_error_max_s = 0.0;
  std::map<long, std::size_t> stamp_offsets_ms;  // board stamp - sweep start, rounded to ms
  for (const auto& p : ground.pose_track()) {
    const double stamp_s = p.stamp_ms / 1000.0;
    const auto it = std::lower_bound(served.begin(), served.end(), stamp_s,
                                     [](const ServedSweep& s, double v) { return s.start_s < v; });
    const ServedSweep* best = nullptr;
    for (auto c : {it, it == served.begin() ? it : it - 1})
      if (c != served.end() && (best == nullptr || std::abs(c->start_s - stamp_s) < std::abs(best->start_s - stamp_s)))
        best = &*c;
    if (best == nullptr || std::abs(best->start_s - stamp_s) > stream_period_s / 2.0) {
      ++unmatched;
      continue;
    }
    match_error_max_s = std::max(match_error_max_s, std::abs(best->start_s - stamp_s));
    ++stamp_offsets_ms[std::lround((stamp_s - best->start_s) * 1e3)];
    if (by_scan.count(best->scan) != 0) {
      ++duplicates;
      continue;
    }
    ScanEstimate e;
    e.scan = best->scan;
    e.t_s = log.scans[best->scan].ipc_timestamp_s;
    e.stamp_ms = p.stamp_ms;
    e.pose = {p.x_m, p.y_m, p.yaw_rad};
    e.heading_valid = p.quality > 0;
    if (p.quality == 0) ++quality_zero;
    by_scan.emplace(best->scan, e);
  }
  for (auto& [scan, e] : by_scan) {
    r.estimates.push_back(e);
    r.heading_valid += e.heading_valid ? 1 : 0;
  }
  r.slam_steps = r.estimates.size();
  for (const auto& [id, l] : ground.map()) {
    icam::slam::MapLine m;
    m.id = id;
    m.axis = l.axis == icam::telemetry::Axis::kX ? icam::slam::Axis::kX : icam::slam::Axis::kY;
    m.offset_m = static_cast<float>(l.offset_mm / 1000.0);
    m.from_m = static_cast<float>(l.from_mm / 1000.0);
    m.to_m = static_cast<float>(l.to_mm / 1000.0);
    m.points = l.points;
    r.map.push_back(m);
  }
  if (const auto& st = ground.slam_stats()) r.map_updates = st->step;
  for (std::size_t i = start->scan; i < end_scan; ++i) r.beams += log.scans[i].ranges_m.size();

  if (wire_report != nullptr) {
    std::size_t copies = 0;
    std::vector<bool> shown(end_scan, false);
    for (std::size_t k = 0; k < served.size(); ++k) {
      if (k > 0 && served[k].scan == served[k - 1].scan) ++copies;
      shown[served[k].scan] = true;
    }
    const auto shown_count = static_cast<std::size_t>(std::count(shown.begin(), shown.end(), true));
    Json faults = Json::object();
    for (const auto& [source, fc] : ground.fault_counters()) {
      Json c = Json::object();
      for (std::size_t i = 0; i < icam::telemetry::kFaultCount; ++i)
        if (fc.counters[i] != 0) c[devices::ground_station::fault_name(i)] = fc.counters[i];
      faults[std::to_string(source)] = c;
    }
    Json& j = *wire_report;
    j["laser_model"] = w.model;
    j["board_laser_steps"] = w.beam_steps ? Json{{"first", step_map.first_step}, {"last", step_map.last_step}, {"cluster", 1}}
                                          : Json("the board's own (UTM-30LX: 0..1080, cluster 4)");
    j["step_map"] = Json{{"beams", beams},
                         {"first_step", step_map.first_step},
                         {"last_step", step_map.last_step},
                         {"beams_lost", step_map.beams_lost},
                         {"angle_error_max_deg", step_map.max_abs_error_rad * kDegPerRad},
                         {"angle_error_mean_deg", step_map.mean_abs_error_rad * kDegPerRad}};
    j["imu_yaw"] = o.use_odometry ? "the log's odometry heading" : "constant 0";
    // The step map is the start scan's: a scan with another beam count is served on it (its
    // extra beams dropped, its missing ones no return) and counted here.
    std::size_t other_beam_count = 0;
    for (std::size_t i = start->scan; i < end_scan; ++i) other_beam_count += log.scans[i].ranges_m.size() != beams ? 1 : 0;
    j["scans_with_other_beam_count"] = other_beam_count;
    j["scans_in_range"] = end_scan - start->scan;
    // A scan held on more than one sweep in a row is a frozen laser to the board (scan
    // health: two copies in a row are a fault) unless it was told to expect them (a log on
    // a nominal clock, above): otherwise a log slower than 2.5 board scans a scan faults the
    // laser for most of the run.
    if (frozen_scans_told > 0.0) j["board_frozen_scans"] = frozen_scans_told;  // copies in a row the board expects
    if (frozen_scans_told == 0.0 && copies > 0 && served.size() > 0 &&
        static_cast<double>(copies) / static_cast<double>(served.size()) > kCopyShareWarning)
      j["warning"] = "the board saw most sweeps as copies of the one before (log slower than its 5 scans/s): its laser "
                     "was frozen for much of the run; see rig/replay/README.md \"Missing\"";
    j["sweeps_served"] = served.size();
    j["sweep_period_s"] = stream_period_s;
    j["sweeps_showing_previous_scan"] = copies;
    j["logged_scans_shown"] = shown_count;
    j["logged_scans_never_shown"] = (end_scan - start->scan) - shown_count;
    j["poses_received"] = ground.pose_track().size();
    j["poses_matched"] = r.estimates.size();
    j["poses_unmatched"] = unmatched;
    j["poses_duplicate"] = duplicates;
    j["poses_quality_zero"] = quality_zero;
    j["pose_stamp_error_max_ms"] = match_error_max_s * 1e3;
    Json offsets = Json::object();
    for (const auto& [ms, n] : stamp_offsets_ms) offsets[std::to_string(ms)] = n;
    j["pose_stamp_offsets_ms"] = offsets;  // how many poses were stamped this far from their sweep's start
    j["stream_blocks_sent"] = hokuyo.stream_blocks_sent();
    j["scans_skipped_busy"] = hokuyo.scans_skipped_busy();
    j["board_map_updates"] = r.map_updates;
    j["map_in_sync"] = ground.map_in_sync();
    j["telemetry_frame_errors"] = ground.link_stats().errors();
    j["firmware_fault_counters"] = faults;
    j["bytes"] = Json{{"laser_to_board", laser_wire.stats().bytes_to_board},
                      {"laser_from_board", laser_wire.stats().bytes_from_board},
                      {"vehicle_to_board", vehicle_wire.stats().bytes_to_board},
                      {"telemetry_from_board", telemetry_wire.stats().bytes_from_board}};
    j["simulated_s"] = t;
    j["lockstep_ticks"] = ticks;
    j["tick_s"] = w.tick_s;
    j["firmware_args"] = args;
  }
  return r;
}

}  // namespace rig::replay
