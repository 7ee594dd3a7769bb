// Which port each of the three wires (laser, vehicle, telemetry) uses in a run, decided from
// the target, the command line and the scenario's `ports:` before anything is opened, so a
// wrong port is a usage error (exit 2) that names it rather than a half-started run.
//
//   host      ptys in the run folder; no port may be named (icam-host is spawned on them)
//   external  ptys, each at the path named (a symlink) or in the run folder; the telemetry
//             may be udp:[HOST:]PORT instead (a WLAN module)
//   serial    serial ports, all three named; the telemetry may be udp:[HOST:]PORT
#pragma once
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "rig/scenario/scenario.h"

namespace rig::sim {

enum class Target { kHost, kExternal, kSerial };

enum class PortKind {
  kRunFolderPty,  // a pty whose symlink is <run folder>/ports/<wire>
  kPty,           // a pty whose symlink is at path
  kSerial,        // the serial device at path (libserialport)
  kUdp,           // a UDP socket bound to udp_host:udp_port
};

// Where the telemetry's UDP socket is bound. Loopback unless told otherwise: telemetry must
// not reach a lab network by accident.
struct UdpAddress {
  std::string host = "127.0.0.1";
  uint16_t port = 0;  // 0: the OS picks one (printed, and in ports.json)
};

struct PortSpec {
  std::string wire;  // "laser", "vehicle", "telemetry"
  PortKind kind = PortKind::kRunFolderPty;
  std::string path;  // kPty: the symlink; kSerial: the device
  UdpAddress udp;    // kUdp
  uint32_t bit_rate = 0;  // bits/s (8N1): the line's rate
  std::string origin;     // where it was named, for messages: "--laser-port" or "x.yaml:12: ports.laser"
};

struct PortPlan {
  PortSpec laser, vehicle, telemetry;
};

// What the command line asked for; empty / unset: not given.
struct PortRequest {
  std::string laser, vehicle, telemetry;
  std::optional<uint32_t> laser_baud, vehicle_baud, telemetry_baud;  // bits/s, override the scenario's
};

// A port the user named that cannot be used as asked: benchrig exits 2 with this text.
class PortError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses udp:PORT, udp:HOST:PORT or udp:[V6]:PORT. Throws PortError naming origin.
UdpAddress parse_udp_address(const std::string& text, const std::string& origin);

// Decides the plan; throws PortError.
PortPlan plan_ports(Target target, const PortRequest& request, const scenario::WirePorts& scenario_ports,
                    const scenario::WireRates& scenario_rates);

}  // namespace rig::sim
