// `benchrig hokuyo`: the Hokuyo twin alone, parked at a pose in a world (a world file, or a
// rectangular room), serving a pty link or a real serial port until SIGINT/SIGTERM, for any
// SCIP client to connect to, disconnect from and reconnect (issue 3). Quirk modes mimic
// known deviations of real firmware (rig/devices/hokuyo/hokuyo_device.h, HokuyoQuirks).
//
// On a pty the client's termios rate is the line's (the twin garbles a mismatch); on a
// serial port the port is the twin's UART and follows its rate after SS and RS
// (rig/conform/device_server.h). A serial port that vanishes (a USB adapter pulled) is
// opened again when it is back.
#include <cmath>
#include <csignal>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

#include "rig/cli/command.h"
#include "rig/cli/exit_codes.h"
#include "rig/conform/device_server.h"
#include "rig/devices/hokuyo/analytic_room.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "rig/devices/hokuyo/world_range_source.h"
#include "rig/scenario/scenario_error.h"
#include "rig/scenario/scenario_loader.h"
#include "rig/transport/pty_link.h"
#include "rig/transport/reopening_link.h"
#include "rig/transport/serial_port_link.h"
#include "rig/transport/transport_error.h"
#include "rig/world/ray_caster.h"

namespace rig::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

constexpr auto kWaitPeriod = std::chrono::milliseconds(50);  // checks for a signal
constexpr uint32_t kUsbPortDefaultBitRate = 115200; // a USB model on a pty or a port: any rate
constexpr double kMaxCoordinate_m = 1000.0;        // as the world reader's limit

struct HokuyoArgs {
  std::string model = "utm-30lx", link, port, world, pose, room;
  std::optional<double> altitude_m;
  std::vector<std::string> quirks;
  uint32_t baud = 0;
  uint32_t timer_start_ms = 0;
  uint64_t seed = 1;
  bool scip20 = false;
};

// "x,y,z" with exactly n finite numbers; nullopt otherwise.
std::optional<std::vector<double>> parse_numbers(const std::string& s, size_t n) {
  std::stringstream ss(s);
  std::string item;
  std::vector<double> out;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    try {
      out.push_back(std::stod(item, &used));
    } catch (...) {
      return std::nullopt;
    }
    if (used != item.size() || !std::isfinite(out.back())) return std::nullopt;
  }
  if (!s.empty() && s.back() == ',') return std::nullopt;
  if (out.size() != n) return std::nullopt;
  return out;
}

int bad(const std::string& what) {
  std::cerr << "benchrig hokuyo: " << what << "\n";
  return kBadInput;
}

int run_hokuyo(const HokuyoArgs& a) {
  namespace hk = rig::devices::hokuyo;
  if (a.link.empty() == a.port.empty())
    return bad("give exactly one of --link PATH (a pty) and --port DEV (a serial port)");
  if (!a.world.empty() && !a.room.empty())
    return bad("--room and --world both name the world: give one");
  const hk::HokuyoModel* model = hk::find_model(a.model);
  if (!model) return bad("unknown model '" + a.model + "'");
  if (!a.port.empty() && !model->usb && a.baud != 0)
    return bad("--baud: on --port the " + model->modl +
               "'s port follows the sensor's own rate (" +
               std::to_string(model->default_bit_rate) + " at power-on, then SS and RS)");

  // The world: a file (the sensor at --pose or the world's start) or the analytic room.
  std::optional<scenario::WorldFile> world;
  if (!a.world.empty()) {
    try {
      world = scenario::load_world_file(a.world);
    } catch (const scenario::ScenarioError& e) {
      return bad("--world: " + std::string(e.what()));
    }
  }
  hk::SensorPose pose;
  if (world) {
    pose = {world->world.start.x_m, world->world.start.y_m, world->world.start_altitude_m,
            world->world.start.yaw_rad};
  } else {
    pose = {2.0, 1.5, 0.0, 0.0};  // the middle of the default 6 m x 4 m room's west half
  }
  if (!a.pose.empty()) {
    const auto p = parse_numbers(a.pose, 3);
    if (!p) return bad("--pose: expected X,Y,YAW_DEG (three numbers, metres and degrees), got '" + a.pose + "'");
    if (std::abs((*p)[0]) > kMaxCoordinate_m || std::abs((*p)[1]) > kMaxCoordinate_m)
      return bad("--pose: coordinates must be within +-1000 m, got '" + a.pose + "'");
    pose.x_m = (*p)[0];
    pose.y_m = (*p)[1];
    pose.yaw_rad = (*p)[2] * std::numbers::pi / 180.0;
  }
  if (a.altitude_m) {
    if (!std::isfinite(*a.altitude_m) || *a.altitude_m < 0)
      return bad("--altitude-m: must be a height >= 0 m");
    pose.z_m = *a.altitude_m;
  }
  hk::RoomOptions room;
  if (!a.room.empty()) {
    const auto r = parse_numbers(a.room, 2);
    if (!r || (*r)[0] <= 0 || (*r)[1] <= 0)
      return bad("--room: expected W,D (two positive numbers, metres), got '" + a.room + "'");
    room.width_m = (*r)[0];
    room.depth_m = (*r)[1];
  }

  hk::HokuyoOptions o;
  o.model = a.model;
  o.seed = a.seed;
  o.timer_start_ms = a.timer_start_ms;
  if (a.scip20) o.start_in_scip11 = false;
  for (const auto& q : a.quirks) {
    if (q == "vv-extra-line")
      o.quirks.vv_extra_line = "STAT:Sensor works well.";
    else if (q == "ii-stat-other")
      o.quirks.ii_stat = a.model == "urg-04lx" ? "Stable 000 no error." : "Sensor works well.";
    else if (q == "slow-reply")
      o.quirks.slow_reply_s = 0.2;
  }
  std::unique_ptr<world::RayCaster> caster;
  hk::RangeSource source;
  if (world) {
    try {
      caster = std::make_unique<world::RayCaster>(world->world);
    } catch (const std::exception& e) {
      return bad("--world " + a.world + ": " + e.what());
    }
    source = hk::world_range_source(*caster, [pose](double) { return pose; }, model->detect_limit_m);
  } else {
    const hk::RoomPose p{pose.x_m, pose.y_m, pose.yaw_rad};
    source = hk::rectangular_room(room, [p](double) { return p; });
  }
  std::unique_ptr<hk::HokuyoDevice> dev;
  try {
    dev = std::make_unique<hk::HokuyoDevice>(o, std::move(source));
  } catch (const std::invalid_argument& e) {
    return bad(e.what());
  }

  // The wire: a pty (the client sets its rate) or a serial port (the twin sets it).
  const uint32_t pty_rate = a.baud ? a.baud : (model->usb ? kUsbPortDefaultBitRate : model->default_bit_rate);
  std::unique_ptr<transport::PtyLink> pty;
  std::unique_ptr<transport::ReopeningLink> serial;
  std::string where;
  try {
    if (!a.link.empty()) {
      pty = std::make_unique<transport::PtyLink>(a.link, pty_rate);
      where = a.link + " (" + pty->slave_path() + ")";
    } else {
      transport::SerialOptions so;
      so.bit_rate = model->usb ? pty_rate : model->default_bit_rate;
      const std::string name = a.port;
      serial = std::make_unique<transport::ReopeningLink>(
          name, [name, so] { return std::make_unique<transport::SerialPortLink>(name, so); });
      serial->set_listener([](transport::PortEvent e, const std::string& port, const std::string& why) {
        std::cerr << "benchrig hokuyo: " << port
                  << (e == transport::PortEvent::kVanished ? " vanished: " + why : " is back") << std::endl;
      });
      where = a.port + " at " + std::to_string(so.bit_rate) + " bit/s";
    }
  } catch (const transport::TransportError& e) {
    std::cerr << "benchrig hokuyo: " << e.what() << "\n";
    // A name that does not exist, is busy or is not a port is the user's; the OS failing is ours.
    return e.kind() == transport::ErrorKind::kIo ? kRigFault : kBadInput;
  }
  std::unique_ptr<conform::DeviceServer> server;
  if (pty) {
    server = std::make_unique<conform::DeviceServer>(*dev, *pty);
  } else {
    transport::ReopeningLink* link = serial.get();
    server = std::make_unique<conform::DeviceServer>(*dev, *link, [link](double t_s) { link->maintain(t_s); });
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  server->start();
  std::ostringstream at;
  at << pose.x_m << "," << pose.y_m << "," << pose.yaw_rad * 180.0 / std::numbers::pi << " deg, "
     << pose.z_m << " m up";
  std::cout << "benchrig hokuyo: " << a.model << " on " << where << ", in "
            << (world ? a.world : "a " + std::to_string(room.width_m) + " x " + std::to_string(room.depth_m) + " m room")
            << " at " << at.str() << "; Ctrl-C to stop" << std::endl;
  while (!g_stop && !server->failed()) std::this_thread::sleep_for(kWaitPeriod);
  server->stop();
  if (server->failed()) {
    std::cerr << "benchrig hokuyo: the line failed: " << server->failure() << "\n";
    return kRigFault;
  }
  return kPassed;
}

}  // namespace

Command add_hokuyo_command(CLI::App& app) {
  auto a = std::make_shared<HokuyoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "hokuyo", "serve the Hokuyo twin, parked in a world, on a pty or a serial port until interrupted");
  cmd->add_option("--model", a->model, "utm-30lx (default) or urg-04lx")
      ->check(CLI::IsMember({"utm-30lx", "urg-04lx"}));
  cmd->add_option("--link", a->link, "path of the pty symlink to create (give this or --port)");
  cmd->add_option("--port", a->port,
                  "a real serial port (e.g. /dev/ttyUSB0) to serve on; its rate follows the "
                  "twin's (URG-04LX: 19200 at power-on, then SS)");
  cmd->add_option("--world", a->world, "a world file (fixtures/worlds/*.yaml); default: a rectangular room");
  cmd->add_option("--pose", a->pose,
                  "sensor pose X,Y,YAW_DEG (metres, degrees; default: the world's start, or "
                  "2,1.5,0 in the room)");
  cmd->add_option("--altitude-m", a->altitude_m,
                  "height of the beam plane (default: the world's start altitude, 0 in the room)");
  cmd->add_option("--room", a->room, "without --world: the room's size W,D in metres (default 6,4)");
  cmd->add_option("--baud", a->baud,
                  "the pty's initial bit rate (default: the model's); with --port, the port's "
                  "rate for a USB model (default 115200)");
  cmd->add_option("--seed", a->seed, "seed of the range noise and dropouts (default 1)");
  cmd->add_option("--timer-start-ms", a->timer_start_ms,
                  "the sensor's timer at power-on (reach the 24-bit wrap)");
  cmd->add_flag("--scip20", a->scip20,
                "start in SCIP 2.0 even where the model may start in SCIP 1.1");
  cmd->add_option("--quirk", a->quirks,
                  "known firmware deviations: vv-extra-line, ii-stat-other, slow-reply")
      ->check(CLI::IsMember({"vv-extra-line", "ii-stat-other", "slow-reply"}));
  return {cmd, [a] { return run_hokuyo(*a); }};
}

}  // namespace rig::cli
