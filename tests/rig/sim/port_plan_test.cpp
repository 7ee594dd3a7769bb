// Which port each wire gets, and the usage errors that name the bad one.
#include "rig/sim/port_plan.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace rig::sim {
namespace {

namespace fs = std::filesystem;

scenario::WireRates rates() { return {115200, 57600, 38400}; }

std::string error_of(Target t, const PortRequest& r, const scenario::WirePorts& sc = {}) {
  try {
    plan_ports(t, r, sc, rates());
  } catch (const PortError& e) {
    return e.what();
  }
  return "";
}

TEST(UdpAddress, PortAloneIsLoopback) {
  const auto a = parse_udp_address("udp:5600", "--telemetry-port");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 5600);
}

TEST(UdpAddress, HostAndPortAndV6) {
  auto a = parse_udp_address("udp:0.0.0.0:14550", "x");
  EXPECT_EQ(a.host, "0.0.0.0");
  EXPECT_EQ(a.port, 14550);
  a = parse_udp_address("udp:[::1]:0", "x");
  EXPECT_EQ(a.host, "::1");
  EXPECT_EQ(a.port, 0);
}

TEST(UdpAddress, BadTextNamesWhereAndWhat) {
  for (const char* bad : {"udp:", "udp:abc", "udp:1.2.3.4:70000", "udp::5600", "udp:::1:5", "udp:[::1]5", "udp:5600x"}) {
    try {
      parse_udp_address(bad, "--telemetry-port");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const PortError& e) {
      EXPECT_NE(std::string(e.what()).find("--telemetry-port"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(PortPlan, HostUsesTheRunFolderAndRefusesNamedPorts) {
  const auto plan = plan_ports(Target::kHost, {}, {}, rates());
  EXPECT_EQ(plan.laser.kind, PortKind::kRunFolderPty);
  EXPECT_EQ(plan.telemetry.bit_rate, 38400u);
  PortRequest r;
  r.vehicle = "/dev/ttyUSB1";
  EXPECT_NE(error_of(Target::kHost, r).find("--vehicle-port"), std::string::npos);
}

TEST(PortPlan, ExternalPlacesPtysWhereNamedAndTakesUdpTelemetry) {
  PortRequest r;
  r.laser = (fs::temp_directory_path() / "icam-laser-link").string();
  r.telemetry = "udp:5601";
  const auto plan = plan_ports(Target::kExternal, r, {}, rates());
  EXPECT_EQ(plan.laser.kind, PortKind::kPty);
  EXPECT_EQ(plan.laser.path, r.laser);
  EXPECT_EQ(plan.vehicle.kind, PortKind::kRunFolderPty);
  EXPECT_EQ(plan.telemetry.kind, PortKind::kUdp);
  EXPECT_EQ(plan.telemetry.udp.port, 5601);
  EXPECT_EQ(plan.telemetry.udp.host, "127.0.0.1");
}

TEST(PortPlan, ExternalRefusesAPtyInAMissingFolderOrOverARealFile) {
  PortRequest r;
  r.vehicle = "/no/such/folder/vehicle";
  const std::string e = error_of(Target::kExternal, r);
  EXPECT_NE(e.find("--vehicle-port"), std::string::npos) << e;
  EXPECT_NE(e.find("/no/such/folder"), std::string::npos) << e;
  const fs::path file = fs::temp_directory_path() / ("icam-plan-file-" + std::to_string(getpid()));
  std::ofstream(file) << "x";
  r.vehicle = file.string();
  EXPECT_NE(error_of(Target::kExternal, r).find("not a symlink"), std::string::npos);
  fs::remove(file);
}

TEST(PortPlan, SerialNeedsEveryPortAndNamesTheMissingOne) {
  PortRequest r;
  r.laser = "/dev/ttyUSB0";
  r.telemetry = "udp:5600";
  const std::string e = error_of(Target::kSerial, r);
  EXPECT_NE(e.find("vehicle"), std::string::npos) << e;
  EXPECT_NE(e.find("--vehicle-port"), std::string::npos) << e;
  r.vehicle = "/dev/ttyUSB1";
  const auto plan = plan_ports(Target::kSerial, r, {}, rates());
  EXPECT_EQ(plan.laser.kind, PortKind::kSerial);
  EXPECT_EQ(plan.vehicle.path, "/dev/ttyUSB1");
  EXPECT_EQ(plan.telemetry.kind, PortKind::kUdp);
}

TEST(PortPlan, TheCommandLineWinsOverTheScenarioWhichNamesItsLine) {
  scenario::WirePorts sc;
  sc.laser = scenario::PortName{"/dev/ttyACM0", {"bench.yaml", 7, "ports.laser"}};
  sc.vehicle = scenario::PortName{"/dev/ttyUSB1", {"bench.yaml", 8, "ports.vehicle"}};
  sc.telemetry = scenario::PortName{"/dev/ttyUSB2", {"bench.yaml", 9, "ports.telemetry"}};
  PortRequest r;
  r.laser = "/dev/ttyUSB0";
  const auto plan = plan_ports(Target::kSerial, r, sc, rates());
  EXPECT_EQ(plan.laser.path, "/dev/ttyUSB0");
  EXPECT_EQ(plan.laser.origin, "--laser-port");
  EXPECT_EQ(plan.vehicle.path, "/dev/ttyUSB1");
  EXPECT_EQ(plan.vehicle.origin, "bench.yaml:8: ports.vehicle");
  // The same device on two wires.
  r.laser = "/dev/ttyUSB2";
  const std::string e = error_of(Target::kSerial, r, sc);
  EXPECT_NE(e.find("/dev/ttyUSB2"), std::string::npos) << e;
  EXPECT_NE(e.find("bench.yaml:9"), std::string::npos) << e;
}

TEST(PortPlan, OnlyTheTelemetryMayBeUdp) {
  PortRequest r;
  r.laser = "udp:5600";
  r.vehicle = "/dev/ttyUSB1";
  r.telemetry = "/dev/ttyUSB2";
  const std::string e = error_of(Target::kSerial, r);
  EXPECT_NE(e.find("--laser-port"), std::string::npos) << e;
  EXPECT_NE(e.find("only the telemetry"), std::string::npos) << e;
}

TEST(PortPlan, BitRatesFromTheCommandLineAreChecked) {
  PortRequest r;
  r.vehicle_baud = 115200;
  EXPECT_EQ(plan_ports(Target::kExternal, r, {}, rates()).vehicle.bit_rate, 115200u);
  r.vehicle_baud = 12345;
  const std::string e = error_of(Target::kExternal, r);
  EXPECT_NE(e.find("--vehicle-baud"), std::string::npos) << e;
  EXPECT_NE(e.find("12345"), std::string::npos) << e;
  r = {};
  r.laser_baud = 230400;  // a UART rate, but not one SCIP's SS offers
  EXPECT_NE(error_of(Target::kExternal, r).find("--laser-baud"), std::string::npos);
}

}  // namespace
}  // namespace rig::sim
