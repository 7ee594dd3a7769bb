// `benchrig run --target external`: the rig creates the ptys (or the UDP socket), prints how
// to start the firmware, and flies on the wall clock once a separately started icam-host
// speaks. The test is that separate starter: it reads the printed command and runs it.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "tests/rig/missions/external_flight.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using icam_test::fly_external;
using icam_test::read_events;
using icam_test::read_json;

const std::string kBenchrig = BENCHRIG_PATH;
const std::string kIcamHost = ICAM_HOST_PATH;
const fs::path kRuns = fs::path(ICAM_BINARY_DIR) / "mission_runs";

std::string explain(const icam_test::Flight& f) {
  return "rig exit " + std::to_string(f.rig_exit) + "\n--- rig stdout\n" + f.rig_stdout + "--- rig stderr\n" +
         icam_test::slurp(f.out.string() + ".rig.log") + "--- firmware\n" + icam_test::slurp(f.out.string() + ".firmware.log");
}

std::size_t line_count(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) n += !l.empty();
  return n;
}

// The room on the wall clock with the ports where the user asked for them.
TEST(ExternalTarget, RoomWallClockFliesAgainstASeparateFirmware) {
  const fs::path out = kRuns / "external_room";
  const fs::path ports = kRuns / "external_room_ports";
  fs::remove_all(ports);
  fs::create_directories(ports);
  const auto f = fly_external(kBenchrig, kIcamHost,
                              {ICAM_SOURCE_DIR "/fixtures/scenarios/room_wall_clock.yaml", "--laser-port",
                               (ports / "laser").string(), "--vehicle-port", (ports / "vehicle").string(),
                               "--telemetry-port", (ports / "telemetry").string()},
                              out, 120s);
  ASSERT_FALSE(f.firmware_argv.empty()) << "the rig printed how to start the firmware\n" << explain(f);
  EXPECT_EQ(f.rig_exit, 0) << explain(f);
  const auto report = read_json(out / "report.json");
  EXPECT_EQ(report.value("clock", ""), "wall") << report.dump(2);
  EXPECT_FALSE(report.value("aborted", true)) << report.dump(2);
  EXPECT_EQ(read_json(out / "run.json").value("target", ""), "external");
  // The firmware was told the named paths, and they were the rig's ptys (symlinks).
  const auto ports_json = read_json(out / "ports.json");
  EXPECT_EQ(ports_json.value("laser", ""), (ports / "laser").string());
  EXPECT_EQ(ports_json.value("telemetry", ""), (ports / "telemetry").string());
  bool named_vehicle = false;
  for (std::size_t i = 0; i + 1 < f.firmware_argv.size(); ++i)
    named_vehicle |= f.firmware_argv[i] == "--vehicle" && f.firmware_argv[i + 1] == (ports / "vehicle").string();
  EXPECT_TRUE(named_vehicle) << "the firmware was started on the named vehicle pty";
  EXPECT_FALSE(fs::exists(fs::symlink_status(ports / "laser"))) << "the rig removes its symlinks at the end";
  // Per-port figures of a wall-clock run (the board scans and sends a pose about 5 times a
  // second in this room): poses came back after scans, within a scan period; commands came.
  ASSERT_TRUE(report.contains("latency")) << report.dump(2);
  const auto& latency = report["latency"];
  const auto& scan_to_pose = latency["laser"]["scan_to_pose"];
  EXPECT_GT(scan_to_pose.value("samples", 0), 150) << latency.dump(2);
  EXPECT_GT(scan_to_pose.value("p50_ms", 0.0), 0.0) << latency.dump(2);
  EXPECT_LT(scan_to_pose.value("p50_ms", 1e9), 200.0) << latency.dump(2);
  EXPECT_GT(latency["vehicle"]["command_interval"].value("samples", 0), 150) << latency.dump(2);
  bool detected = false;
  for (const auto& e : read_events(out)) detected |= e.value("kind", "") == "firmware_detected";
  EXPECT_TRUE(detected);
}

// The telemetry over a WLAN module: icam-host sends it as UDP datagrams to the rig's socket.
TEST(ExternalTarget, TelemetryOverUdp) {
  const fs::path out = kRuns / "external_udp";
  fs::create_directories(kRuns);
  const fs::path scenario = kRuns / "external_udp_short.yaml";
  {
    std::ofstream s(scenario);
    s << "name: room_udp_short\n"
         "world: " ICAM_SOURCE_DIR "/fixtures/worlds/room.yaml\n"
         "laser: {model: utm-30lx}\n"
         "bit_rates: {laser: 115200, vehicle: 57600, telemetry: 57600}\n"
         "seed: 5\n"
         "time_limit_s: 30\n"
         "mission: {wall_distance_m: 1.5, speed_mps: 0.3, altitude_m: 1.2, end: {kind: time, after_s: 12}}\n"
         "pass_criteria:\n"
         "  - {metric: collisions, op: \"==\", limit: 0}\n"
         "  - {metric: mission_complete, op: \"==\", limit: 1}\n";
  }
  // Port 0: the system picks one, and the rig prints it in the firmware's command.
  const auto f = fly_external(kBenchrig, kIcamHost, {scenario.string(), "--telemetry", "udp:127.0.0.1:0"}, out, 90s);
  ASSERT_FALSE(f.firmware_argv.empty()) << explain(f);
  EXPECT_EQ(f.rig_exit, 0) << explain(f);
  std::string telemetry_arg;
  for (std::size_t i = 0; i + 1 < f.firmware_argv.size(); ++i)
    if (f.firmware_argv[i] == "--telemetry") telemetry_arg = f.firmware_argv[i + 1];
  ASSERT_EQ(telemetry_arg.rfind("udp:127.0.0.1:", 0), 0u) << telemetry_arg;
  EXPECT_NE(telemetry_arg, "udp:127.0.0.1:0") << "the bound port, not the request";
  const auto report = read_json(out / "report.json");
  EXPECT_EQ(report.value("clock", ""), "wall");
  EXPECT_EQ(report["ports"]["telemetry"].value("port", ""), telemetry_arg);
  // The ground station got the board's frames through the socket, and rebuilt its track.
  ASSERT_TRUE(report["wires"].contains("telemetry")) << report.dump(2);
  const auto& w = report["wires"]["telemetry"];
  EXPECT_GT(w.value("bytes_board_to_rig", 0), 3000) << w.dump();
  EXPECT_GT(w.value("frames_good", 0), 100) << w.dump();
  EXPECT_EQ(w.value("checksum_errors", -1), 0) << w.dump();
  // About 5 poses a second for 12 s of mission.
  EXPECT_GT(line_count(out / "board_pose.csv"), 40u);
  EXPECT_GT(report["latency"]["telemetry"]["pose_interval"].value("samples", 0), 40);
}

}  // namespace
