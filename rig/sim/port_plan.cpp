#include "rig/sim/port_plan.h"

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "rig/scenario/scenario_loader.h"

namespace rig::sim {
namespace {

constexpr const char* kUdpPrefix = "udp:";

bool is_udp(const std::string& s) { return s.rfind(kUdpPrefix, 0) == 0; }

std::string join(const std::vector<uint32_t>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out;
}

struct Named {
  std::string name;
  std::string origin;
};

// The command line wins over the scenario.
std::optional<Named> pick(const std::string& cli, const char* option, const std::optional<scenario::PortName>& sc,
                          const char* key) {
  if (!cli.empty()) return Named{cli, option};
  if (sc) return Named{sc->name, sc->source.file + ":" + std::to_string(sc->source.line) + ": " + key};
  return std::nullopt;
}

uint32_t rate(std::optional<uint32_t> cli, const char* option, uint32_t scenario_rate,
              const std::vector<uint32_t>& allowed) {
  if (!cli) return scenario_rate;
  if (std::find(allowed.begin(), allowed.end(), *cli) == allowed.end())
    throw PortError(std::string(option) + " must be one of " + join(allowed) + ", got " + std::to_string(*cli));
  return *cli;
}

}  // namespace

UdpAddress parse_udp_address(const std::string& text, const std::string& origin) {
  auto bad = [&](const std::string& why) {
    return PortError(origin + ": '" + text + "' is not udp:[HOST:]PORT (" + why + ")");
  };
  if (!is_udp(text)) throw bad("it does not start with udp:");
  const std::string rest = text.substr(std::char_traits<char>::length(kUdpPrefix));
  UdpAddress a;
  std::string port_text = rest;
  if (!rest.empty() && rest.front() == '[') {
    const auto close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':') throw bad("an IPv6 host is [ADDR]:PORT");
    a.host = rest.substr(1, close - 1);
    port_text = rest.substr(close + 2);
  } else if (const auto colon = rest.rfind(':'); colon != std::string::npos) {
    a.host = rest.substr(0, colon);
    port_text = rest.substr(colon + 1);
    if (a.host.empty()) throw bad("the host is empty");
    if (a.host.find(':') != std::string::npos) throw bad("write an IPv6 host as [ADDR]");
  }
  unsigned long port = 0;
  const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || ec != std::errc() || end != port_text.data() + port_text.size() || port > 65535)
    throw bad("the port must be 0..65535");
  a.port = static_cast<uint16_t>(port);
  return a;
}

PortPlan plan_ports(Target target, const PortRequest& request, const scenario::WirePorts& scenario_ports,
                    const scenario::WireRates& scenario_rates) {
  PortPlan plan;
  plan.laser.wire = "laser";
  plan.vehicle.wire = "vehicle";
  plan.telemetry.wire = "telemetry";
  plan.laser.bit_rate = rate(request.laser_baud, "--laser-baud", scenario_rates.laser, scenario::laser_bit_rates());
  plan.vehicle.bit_rate = rate(request.vehicle_baud, "--vehicle-baud", scenario_rates.vehicle, scenario::serial_bit_rates());
  plan.telemetry.bit_rate =
      rate(request.telemetry_baud, "--telemetry-baud", scenario_rates.telemetry, scenario::serial_bit_rates());

  struct Entry {
    PortSpec* spec;
    std::optional<Named> named;
  };
  Entry entries[] = {
      {&plan.laser, pick(request.laser, "--laser-port", scenario_ports.laser, "ports.laser")},
      {&plan.vehicle, pick(request.vehicle, "--vehicle-port", scenario_ports.vehicle, "ports.vehicle")},
      {&plan.telemetry, pick(request.telemetry, "--telemetry-port", scenario_ports.telemetry, "ports.telemetry")},
  };

  if (target == Target::kHost) {
    // The scenario's ports are for the bench; only a port named on this command line is a
    // mistake worth stopping for (icam-host is given the run folder's ptys).
    const std::pair<const char*, const std::string*> named[] = {
        {"--laser-port", &request.laser}, {"--vehicle-port", &request.vehicle}, {"--telemetry-port", &request.telemetry}};
    for (const auto& [option, value] : named)
      if (!value->empty())
        throw PortError(std::string(option) + " is for --target external or serial (host spawns icam-host on its own ptys)");
    return plan;
  }

  for (auto& e : entries) {
    PortSpec& s = *e.spec;
    if (!e.named) {
      if (target == Target::kSerial)
        throw PortError("--target serial needs the " + s.wire + " wire's port: --" + s.wire +
                        "-port DEV, or ports." + s.wire + " in the scenario");
      s.kind = PortKind::kRunFolderPty;
      continue;
    }
    s.origin = e.named->origin;
    const std::string& name = e.named->name;
    if (is_udp(name)) {
      if (s.wire != "telemetry")
        throw PortError(s.origin + ": only the telemetry may be a UDP address, got '" + name + "'");
      s.kind = PortKind::kUdp;
      s.udp = parse_udp_address(name, s.origin);
      continue;
    }
    s.path = name;
    if (target == Target::kSerial) {
      s.kind = PortKind::kSerial;
      continue;
    }
    s.kind = PortKind::kPty;
    // The rig places a symlink there: its folder must exist, and a real file is never replaced.
    const std::filesystem::path p(name);
    const auto parent = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    std::error_code ec;
    if (!std::filesystem::is_directory(parent, ec))
      throw PortError(s.origin + ": cannot place the " + s.wire + " pty at " + name + ": " + parent.string() +
                      " is not a directory");
    const auto st = std::filesystem::symlink_status(p, ec);
    if (!ec && std::filesystem::exists(st) && !std::filesystem::is_symlink(st))
      throw PortError(s.origin + ": cannot place the " + s.wire + " pty at " + name +
                      ": something that is not a symlink is there (the rig only replaces its own links)");
  }
  // Two wires on one port would cross their bytes.
  for (std::size_t i = 0; i < std::size(entries); ++i)
    for (std::size_t j = i + 1; j < std::size(entries); ++j) {
      const PortSpec& a = *entries[i].spec;
      const PortSpec& b = *entries[j].spec;
      const bool same_path = !a.path.empty() && a.path == b.path;
      if (same_path)
        throw PortError(b.origin + ": the " + b.wire + " wire names " + b.path + ", which the " + a.wire +
                        " wire already uses (" + a.origin + ")");
    }
  return plan;
}

}  // namespace rig::sim
