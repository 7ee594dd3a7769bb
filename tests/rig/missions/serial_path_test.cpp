// `--target serial` without hardware: the mission's serial code path (ports named, opened
// through the serial opener, each behind a ReopeningLink, the wall clock) with the opener
// handing out ptys instead of libserialport ports, and icam-host started on them. Mid-flight
// the telemetry "adapter" is pulled (its reads fail with EIO and its device node goes, as a
// USB serial adapter's does) and plugged back: the run goes on, records and counts the loss,
// reopens the port, and the board's telemetry flows again.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "rig/sim/mission.h"
#include "rig/transport/pty_link.h"
#include "rig/transport/transport_error.h"
#include "tests/rig/missions/external_flight.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using rig::transport::ErrorKind;
using rig::transport::TransportError;

const fs::path kRuns = fs::path(ICAM_BINARY_DIR) / "mission_runs";

// A pty that fails like a pulled USB adapter once told so.
class PullablePty : public rig::transport::PtyLink {
 public:
  PullablePty(const fs::path& path, uint32_t rate, const std::atomic<bool>& pulled) : PtyLink(path, rate), pulled_(pulled) {}
  std::size_t read_available(std::span<uint8_t> out) override {
    if (pulled_) {
      close();  // the device node goes; the firmware's tty hangs up
      throw TransportError(ErrorKind::kIo, name() + ": read: Input/output error");
    }
    return PtyLink::read_available(out);
  }

 private:
  const std::atomic<bool>& pulled_;
};

TEST(SerialTarget, FliesOverTheSerialPathAndSurvivesAVanishedPort) {
  const fs::path out = kRuns / "serial_path";
  const fs::path dev = kRuns / "serial_path_dev";
  fs::remove_all(out);
  fs::remove_all(dev);
  fs::create_directories(dev);
  const fs::path scenario = kRuns / "serial_path.yaml";
  {
    std::ofstream s(scenario);
    s << "name: room_serial_path\n"
         "world: " ICAM_SOURCE_DIR "/fixtures/worlds/room.yaml\n"
         "laser: {model: utm-30lx}\n"
         "bit_rates: {laser: 115200, vehicle: 57600, telemetry: 57600}\n"
         "seed: 5\n"
         "time_limit_s: 40\n"
         "mission: {wall_distance_m: 1.5, speed_mps: 0.3, altitude_m: 1.2, end: {kind: time, after_s: 14}}\n"
         "pass_criteria:\n"
         "  - {metric: collisions, op: \"==\", limit: 0}\n"
         "  - {metric: mission_complete, op: \"==\", limit: 1}\n";
  }
  std::atomic<bool> telemetry_pulled{false};
  std::atomic<int> opens{0};
  rig::sim::RunOptions o;
  o.scenario_file = scenario;
  o.target = rig::sim::Target::kSerial;
  o.out_dir = out;
  o.quiet = true;
  o.firmware_wait_s = 30;
  o.ports.laser = (dev / "ttyUSB0").string();
  o.ports.vehicle = (dev / "ttyUSB1").string();
  o.ports.telemetry = (dev / "ttyUSB2").string();
  o.serial_opener = [&](const rig::sim::PortSpec& spec) -> std::unique_ptr<rig::transport::ByteLink> {
    ++opens;
    const bool is_telemetry = spec.wire == "telemetry";
    if (is_telemetry && telemetry_pulled)
      throw TransportError(ErrorKind::kNotFound, "serial port " + spec.path + ": does not exist");
    static const std::atomic<bool> never{false};
    return std::make_unique<PullablePty>(spec.path, spec.bit_rate, is_telemetry ? telemetry_pulled : never);
  };
  int rc = -1;
  std::thread rig([&] { rc = rig::sim::run_mission(o); });

  // The firmware, started on the ports the rig opened, from the arguments it wrote down.
  pid_t firmware = -1;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!fs::exists(out / "ports.json") && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(20ms);
  if (fs::exists(out / "ports.json")) {
    std::vector<std::string> argv = {ICAM_HOST_PATH};
    const auto ports = icam_test::read_json(out / "ports.json");
    for (const auto& a : ports["firmware_args"]) argv.push_back(a.get<std::string>());
    firmware = icam_test::spawn(argv, -1, out.string() + ".firmware.log");
  }
  // Pull the telemetry adapter a few seconds into the flight, plug it back 1.5 s later.
  std::this_thread::sleep_for(5s);
  telemetry_pulled = true;
  std::this_thread::sleep_for(1500ms);
  telemetry_pulled = false;
  rig.join();
  if (firmware > 0) {
    kill(firmware, SIGTERM);
    icam_test::wait_for(firmware, 10s);
  }
  ASSERT_GT(firmware, 0) << "the rig wrote ports.json";
  // Three ports at the start, at least one refused attempt while the adapter was out, and
  // the one that found it back.
  EXPECT_GE(opens.load(), 5);
  EXPECT_EQ(rc, 0) << icam_test::slurp(out.string() + ".firmware.log");

  const auto report = icam_test::read_json(out / "report.json");
  EXPECT_EQ(report.value("clock", ""), "wall");
  const auto& tp = report["ports"]["telemetry"];
  EXPECT_EQ(tp.value("vanished", 0), 1) << tp.dump();
  EXPECT_EQ(tp.value("reopened", 0), 1) << tp.dump();
  EXPECT_TRUE(tp.value("up_at_end", false)) << tp.dump();
  EXPECT_EQ(report["ports"]["laser"].value("vanished", -1), 0);

  double vanished_s = -1, back_s = -1;
  for (const auto& e : icam_test::read_events(out)) {
    if (e.value("kind", "") == "port_vanished") {
      EXPECT_EQ(e.value("wire", ""), "telemetry") << e.dump();
      EXPECT_NE(e.value("reason", "").find("Input/output error"), std::string::npos) << e.dump();
      vanished_s = e.value("t_s", -1.0);
    }
    if (e.value("kind", "") == "port_back") back_s = e.value("t_s", -1.0);
  }
  ASSERT_GT(vanished_s, 0.0);
  ASSERT_GT(back_s, vanished_s);
  // Away for the 1.5 s the adapter was out, back at the first retry (every 0.5 s) after it.
  EXPECT_GE(back_s - vanished_s, 1.45);
  EXPECT_LT(back_s - vanished_s, 3.0);
  // The board's telemetry came back through the reopened port: poses received after it.
  std::ifstream poses(out / "board_pose.csv");
  int after = 0;
  for (std::string line; std::getline(poses, line);)
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0])) && std::stod(line) > back_s + 1.0) ++after;
  // About 5 poses a second for the ~10 s of flight left (63 in the run this was written on).
  EXPECT_GT(after, 25) << "poses after the port came back";
}

}  // namespace
