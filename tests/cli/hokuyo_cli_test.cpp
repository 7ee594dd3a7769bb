// `benchrig hokuyo --world` from the outside: the process serves the twin parked in
// fixtures/worlds/room.yaml on a pty; a SCIP client (the conformance checker's own reading of
// scip2.md, not protocol/scip) gets GD ranges that match the analytic distances to the
// room's walls within the model's accuracy, disconnects and reconnects (also mid-stream);
// SIGTERM ends it with exit 0. Bad arguments are exit 2 with a message naming the problem.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>

#include "rig/conform/scip_wire.h"
#include "rig/conform/tty_client.h"
#include "rig/devices/hokuyo/hokuyo_model.h"
#include "rig/devices/hokuyo/measurement.h"
#include "rig/sim/child_process.h"

namespace {

namespace hk = rig::devices::hokuyo;
namespace sw = rig::conform::scipwire;
using rig::conform::Clock;
using rig::conform::TtyClient;

const std::string kBenchrig = BENCHRIG_PATH;
const std::string kRoom = std::string(ICAM_SOURCE_DIR) + "/fixtures/worlds/room.yaml";
// room.yaml: the walls are the rectangle x in [-1.5, 6.5], y in [-4.5, 1.5].
constexpr double kRoomMinX_m = -1.5, kRoomMaxX_m = 6.5, kRoomMinY_m = -4.5, kRoomMaxY_m = 1.5;

std::string tmp(const std::string& tag) {
  return (std::filesystem::temp_directory_path() /
          ("hokuyo_cli_" + tag + "_" + std::to_string(::getpid())))
      .string();
}

// Distance from (x, y) inside the rectangle along world angle a to its boundary.
double room_distance_m(double x, double y, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = std::numeric_limits<double>::infinity();
  if (dx > 1e-12) t = std::min(t, (kRoomMaxX_m - x) / dx);
  if (dx < -1e-12) t = std::min(t, (kRoomMinX_m - x) / dx);
  if (dy > 1e-12) t = std::min(t, (kRoomMaxY_m - y) / dy);
  if (dy < -1e-12) t = std::min(t, (kRoomMinY_m - y) / dy);
  return t;
}

// Sends one command and returns its whole reply (echo .. empty line), skipping anything
// before the echo.
sw::Reply transact(TtyClient& c, const std::string& cmd) {
  c.write_all(cmd + "\n");
  std::string buf;
  const std::string echo = cmd + "\n";
  auto done = [&](const std::string& b) {
    const size_t at = b.find(echo);
    return at != std::string::npos && b.find("\n\n", at + echo.size() - 1) != std::string::npos;
  };
  c.read_until(buf, Clock::now() + std::chrono::seconds(3), done);
  const size_t at = buf.find(echo);
  if (at == std::string::npos) return sw::split_reply(buf, false);
  const size_t end = buf.find("\n\n", at + echo.size() - 1);
  if (end == std::string::npos) return sw::split_reply(buf.substr(at), false);
  return sw::split_reply(buf.substr(at, end + 2 - at), true);
}

// Connects as real clients do (empty line, QT), drains.
void connect(TtyClient& c) {
  c.write_all("\nQT\n");
  c.drain(100);
}

std::map<std::string, std::string> key_lines(const sw::Reply& r) {
  std::map<std::string, std::string> out;
  for (size_t i = 2; i < r.lines.size(); ++i)
    if (auto k = sw::key_line(r.lines[i])) out[k->key] = k->value;
  return out;
}

struct Expectation {
  std::string model;
  double x_m, y_m, yaw_deg;
  int chars;  // GD's 3-character encoding
};

// One GD over the whole valid range, checked beam by beam against the analytic room.
void expect_gd_matches_room(TtyClient& c, const Expectation& e) {
  const sw::Reply pp = transact(c, "PP");
  ASSERT_EQ(pp.status(), "00") << pp.raw;
  auto k = key_lines(pp);
  const int ares = std::stoi(k["ARES"]), afrt = std::stoi(k["AFRT"]);
  const int amin = std::stoi(k["AMIN"]), amax = std::stoi(k["AMAX"]);
  ASSERT_EQ(transact(c, "BM").status(), "00");
  char cmd[32];
  std::snprintf(cmd, sizeof cmd, "GD%04d%04d00", amin, amax);
  const sw::Reply gd = transact(c, cmd);
  ASSERT_TRUE(gd.complete) << gd.raw;
  ASSERT_EQ(gd.status(), "00");
  const sw::Scan scan = sw::decode_scan(gd, e.chars, false);
  ASSERT_EQ(scan.error, "");
  ASSERT_EQ(scan.values.size(), static_cast<size_t>(amax - amin + 1));

  const hk::HokuyoModel& model = *hk::find_model(e.model);
  const hk::MeasurementModel accuracy(model, {}, 0);
  const double yaw = e.yaw_deg * std::numbers::pi / 180.0;
  size_t within_tol = 0;
  for (size_t i = 0; i < scan.values.size(); ++i) {
    const int step = amin + static_cast<int>(i);
    const double a = yaw + (step - afrt) * 2.0 * std::numbers::pi / ares;
    const double expected_m = room_distance_m(e.x_m, e.y_m, a);
    ASSERT_GE(scan.values[i], model.dmin_mm) << "step " << step << ": error code, expected "
                                             << expected_m << " m";
    // The model's accuracy is its data-sheet tolerance, read as 2 sigma: almost all beams
    // fall within it, none beyond three times it.
    const double tol_m = 2.0 * accuracy.sigma_m(expected_m);
    const double err_m = std::abs(scan.values[i] / 1000.0 - expected_m);
    EXPECT_LE(err_m, 3.0 * tol_m) << "step " << step << ": " << scan.values[i] << " mm, expected "
                                  << expected_m << " m";
    if (err_m <= tol_m) ++within_tol;
  }
  EXPECT_GE(within_tol, scan.values.size() * 9 / 10);
}

class HokuyoCli : public ::testing::Test {
 protected:
  void serve(const std::vector<std::string>& extra) {
    std::vector<std::string> argv{kBenchrig, "hokuyo", "--world", kRoom, "--link", link};
    argv.insert(argv.end(), extra.begin(), extra.end());
    proc.start(argv, {});
    for (int i = 0; i < 200 && !std::filesystem::exists(link); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(std::filesystem::exists(link)) << "benchrig hokuyo made no link";
  }
  void TearDown() override {
    proc.stop();
    std::filesystem::remove(link);
  }
  std::string link = tmp("laser");
  rig::sim::ChildProcess proc;
};

TEST_F(HokuyoCli, Utm30lxInTheRoomGivesTheWallsDistancesAndSurvivesReconnects) {
  serve({"--pose", "1,-1,30"});
  const Expectation e{"utm-30lx", 1.0, -1.0, 30.0, 3};
  {
    TtyClient c(link, 115200);
    connect(c);
    expect_gd_matches_room(c, e);
    // Leave mid-stream, without QT.
    c.write_all("MD0000108000000\n");
    std::string buf;
    c.read_until(buf, Clock::now() + std::chrono::seconds(2),
                 [](const std::string& b) { return b.find("99b") != std::string::npos; });
    ASSERT_NE(buf.find("99b"), std::string::npos);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  {
    TtyClient c(link, 115200);
    connect(c);  // QT stops the stream the last client left running
    expect_gd_matches_room(c, e);
  }
  {
    TtyClient c(link, 115200);
    connect(c);
    EXPECT_EQ(transact(c, "VV").status(), "00");
  }
  proc.stop();
  EXPECT_EQ(proc.poll_exit().value_or("running"), "exit 0");
}

TEST_F(HokuyoCli, Urg04lxInTheMiddleOfTheRoomAfterScip20) {
  // The URG reaches 5.6 m: from the middle of the room every corner is 5 m away.
  serve({"--model", "urg-04lx", "--pose", "2.5,-1.5,-90"});
  TtyClient c(link, 19200);
  c.write_all("\n");
  c.drain(100);
  // It powers up in SCIP 1.1 (scip2.md): SCIP2.0 is answered by a bare "0".
  const sw::Reply r = transact(c, "SCIP2.0");
  ASSERT_EQ(r.lines.size(), 2u) << r.raw;
  EXPECT_EQ(r.lines[1], "0");
  expect_gd_matches_room(c, {"urg-04lx", 2.5, -1.5, -90.0, 3});
}

TEST_F(HokuyoCli, WithoutPoseTheSensorStandsAtTheWorldsStart) {
  // room.yaml's start: (0, 0), heading +x: the north wall 1.5 m to the left, the west wall
  // 1.5 m behind, the east wall 6.5 m ahead.
  serve({});
  TtyClient c(link, 115200);
  connect(c);
  expect_gd_matches_room(c, {"utm-30lx", 0.0, 0.0, 0.0, 3});
}

// Runs benchrig with args; returns the exit code and stderr.
std::pair<int, std::string> run(const std::string& args) {
  const std::string err = tmp("stderr");
  const int st = std::system((kBenchrig + " " + args + " > /dev/null 2> " + err).c_str());
  std::ifstream f(err);
  std::stringstream ss;
  ss << f.rdbuf();
  std::filesystem::remove(err);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}

void expect_bad(const std::string& args, const std::string& named) {
  const auto [code, err] = run(args);
  EXPECT_EQ(code, 2) << args << "\n" << err;
  EXPECT_NE(err.find(named), std::string::npos) << args << "\nstderr: " << err;
}

TEST(HokuyoCliArgs, BadArgumentsAreExitTwoNamingTheProblem) {
  const std::string link = tmp("bad");
  expect_bad("hokuyo --world /no/such/world.yaml --link " + link, "/no/such/world.yaml: cannot read");
  const std::string bad_world = tmp("world") + ".yaml";
  std::ofstream(bad_world) << "name: w\nwalls:\n  - {id: a, points_m: [[0, 0], [4, 0]], height_m: tall}\n"
                              "start: {position_m: [1, 1], yaw_deg: 0}\n";
  expect_bad("hokuyo --world " + bad_world + " --link " + link, bad_world + ":3: key 'walls[0].height_m'");
  std::filesystem::remove(bad_world);
  expect_bad("hokuyo --world " + kRoom + " --pose 1,2 --link " + link, "--pose: expected X,Y,YAW_DEG");
  expect_bad("hokuyo --world " + kRoom + " --pose 1,2,north --link " + link, "--pose");
  expect_bad("hokuyo --link " + link + " --port /dev/ttyUSB9", "exactly one of --link");
  expect_bad("hokuyo", "exactly one of --link");
  expect_bad("hokuyo --world " + kRoom + " --room 6,4 --link " + link, "--room and --world");
  expect_bad("hokuyo --model urg-04lx --port /dev/ttyUSB9 --baud 115200", "--baud");
  expect_bad("hokuyo --port /dev/no-such-hokuyo-port", "/dev/no-such-hokuyo-port");
  EXPECT_FALSE(std::filesystem::exists(link));  // refused before any pty was made
}

}  // namespace
