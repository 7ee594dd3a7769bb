// `conform scip-client` against our firmware (icam-host's SLAM board, one-board mode with
// dummy ptys for the telemetry and the board link), and the command grammar it checks with.
#include "rig/conform/scip_client_suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "rig/conform/device_server.h"
#include "rig/conform/tty_client.h"
#include "rig/sim/child_process.h"
#include "tests/rig/conform/junit_check.h"

namespace {
using rig::conform::Report;
using rig::conform::scip_command_problem;
using rig::conform::Verdict;

// A far end that reads and forgets (so the firmware's writes never block).
struct Sink final : rig::devices::SerialDevice {
  std::string_view name() const override { return "sink"; }
  void receive(std::span<const uint8_t>, double) override {}
  void advance(double, std::vector<uint8_t>&) override {}
  uint32_t bit_rate() const override { return 115200; }
};

std::string tmp(const std::string& tag) {
  return (std::filesystem::temp_directory_path() /
          ("conform_" + tag + "_" + std::to_string(::getpid())))
      .string();
}

TEST(ScipCommandGrammar, ValidAndMalformed) {
  for (const char* ok :
       {"VV", "PP", "II", "BM", "QT", "RS", "RB", "SCIP2.0", "TM0", "TM2", "SS115200", "HS1",
        "CR99", "GD0000108001", "MD0044072501000", "ME0000108001101", "VV;ab c.+_@"})
    EXPECT_EQ(scip_command_problem(ok, 0, 1080), "") << ok;
  for (const char* bad : {"GD000010800", "GD0000108101", "GD0100000001", "MD004407250100", "TM3",
                          "SS11520", "XX", "VV;12345678901234567", "VV;a#b", "gd0000108001", "QT "})
    EXPECT_NE(scip_command_problem(bad, 0, 1080), "") << bad;
  EXPECT_NE(scip_command_problem("GD0000072501", 44, 725), "");  // below AMIN
}

// A client that sends a malformed command and never gets a stream going: the suite must
// fail it on both counts.
TEST(ConformScipClient, MalformedClientIsCaught) {
  rig::conform::ScipClientOptions o;
  o.model = "utm-30lx";
  o.connect_bound_s = 1.5;
  const std::string laser = tmp("bad_client");
  std::thread client;
  o.on_link_ready = [&] {
    client = std::thread([laser] {
      rig::conform::TtyClient tty(laser, 115200);
      tty.write_all("QT\nGD00001080\nVV;a#b\n");
      std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    });
  };
  const Report r = rig::conform::run_scip_client_suite(laser, o);
  client.join();
  r.print_table(std::cout);
  const auto* conn = r.find("connect", "connects at power-up (SCIP 2.0) and streams");
  ASSERT_NE(conn, nullptr);
  EXPECT_EQ(conn->verdict, Verdict::kFail);
  const auto* cmds = r.find("commands", "every line sent is a valid SCIP 2.0 command");
  ASSERT_NE(cmds, nullptr);
  EXPECT_EQ(cmds->verdict, Verdict::kFail);
  EXPECT_NE(cmds->message.find("2 of 3"), std::string::npos) << cmds->message;
}

Report run_firmware(const std::string& model, const std::string& laser_baud = "115200") {
  Sink sink_t, sink_b;
  rig::transport::PtyLink tel(tmp("tel_" + model)), board(tmp("board_" + model));
  rig::conform::DeviceServer st(sink_t, tel), sb(sink_b, board);
  st.start();
  sb.start();
  rig::sim::ChildProcess fw;
  rig::conform::ScipClientOptions o;
  o.model = model;
  const std::string laser = tmp("laser_" + model);
  o.on_link_ready = [&] {
    fw.start({std::string(ICAM_BINARY_DIR) + "/target/ports/host/icam-host", "--board", "slam",
              "--laser", laser, "--telemetry", tel.link_path().string(), "--boardlink",
              board.link_path().string(), "--model", model, "--laser-baud", laser_baud},
             {});
  };
  Report r = rig::conform::run_scip_client_suite(laser, o);
  EXPECT_TRUE(fw.running()) << fw.poll_exit().value_or("");
  fw.stop();
  st.stop();
  sb.stop();
  r.print_table(std::cout);
  EXPECT_EQ(conform_test::junit_problems(r.junit_xml()), "");
  return r;
}

void expect_no_failures(const Report& r) {
  for (const auto& c : r.checks())
    EXPECT_NE(c.verdict, Verdict::kFail) << c.group << " / " << c.name << ": " << c.message;
}

TEST(ConformScipClient, FirmwarePassesAgainstUtm30lx) {
  const Report r = run_firmware("utm-30lx");
  expect_no_failures(r);
  EXPECT_GE(r.count(Verdict::kPass), 6u);
}

// The SLAM board's configuration: the client keeps the line at 115200. The URG-04LX powers
// up (and comes back from the power cycle) at 19200 in SCIP 1.1, so the client finds it by
// its bit-rate search and moves it with SS each time; in step 6 the sensor is moved to 19200
// behind its back and found again.
TEST(ConformScipClient, FirmwarePassesAgainstUrg04lxFindingItsRate) {
  const Report r = run_firmware("urg-04lx", "115200");
  expect_no_failures(r);
  for (const char* name : {"switches a SCIP 1.1 sensor with SCIP2.0", "streams again after a power cycle",
                           "finds a wrong bit rate (the sensor moved to 19200 bit/s) and streams"}) {
    const auto* c = r.find("connect", name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_EQ(c->verdict, Verdict::kPass) << name << ": " << c->message;
  }
}

// Configured at the sensor's own default: step 6 moves it to 115200, a faster rate the
// search must try, and SS019200 brings it back.
TEST(ConformScipClient, FirmwarePassesAgainstUrg04lxAtItsDefaultRate) {
  const Report r = run_firmware("urg-04lx", "19200");
  expect_no_failures(r);
  const auto* c = r.find("connect", "finds a wrong bit rate (the sensor moved to 115200 bit/s) and streams");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->verdict, Verdict::kPass) << c->message;
}

}  // namespace
