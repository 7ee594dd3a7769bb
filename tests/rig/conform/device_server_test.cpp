// DeviceServer's two ways of setting the line's rate and its clients coming and going:
// - a serial port (here FakeSerialPort: CI has none) is the twin's UART: after the URG's SS
//   reply has gone at the old rate, the port takes the new one; RS takes it back; a board at
//   the wrong rate is not understood; the USB model never changes the port's rate;
// - a pty whose client closed it: what the twin sends meanwhile is lost, so the next client
//   is not handed a backlog;
// - the reply time at the device's side of the line leaves out how late the client read.
#include "rig/conform/device_server.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "rig/conform/tty_client.h"
#include "rig/devices/hokuyo/analytic_room.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "tests/rig/transport/fake_serial_port.h"

namespace {
namespace hk = rig::devices::hokuyo;
using rig::transport::testing::FakeSerialPort;
using Clock = std::chrono::steady_clock;

hk::HokuyoDevice make_device(const std::string& model) {
  hk::HokuyoOptions o;
  o.model = model;
  o.start_in_scip11 = false;
  return hk::HokuyoDevice(o, hk::rectangular_room({}, [](double) { return hk::RoomPose{2.0, 1.5, 0.0}; }));
}

// Waits up to 2 s for pred().
template <typename P>
bool eventually(P pred) {
  const auto deadline = Clock::now() + std::chrono::seconds(2);
  while (Clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(DeviceServerSerial, ThePortFollowsTheUrgsSsAfterTheReplyAndRsBack) {
  hk::HokuyoDevice dev = make_device("urg-04lx");
  FakeSerialPort port(19200);
  rig::conform::DeviceServer server(dev, port);
  server.start();
  port.board_sends("SS115200\n", 19200);
  ASSERT_TRUE(eventually([&] { return port.bit_rate() == 115200; }));
  auto log = port.log();
  // scip2.md: SS's 00 reply (status "00", checksum 'P') goes at the old rate, then the switch.
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].bit_rate, 19200u);
  EXPECT_EQ(log[0].bytes, "SS115200\n00P\n\n");
  EXPECT_TRUE(log[1].rate_change);
  EXPECT_EQ(log[1].bit_rate, 115200u);

  // A board still at 19200 is garbage to the port now: no answer.
  port.board_sends("VV\n", 19200);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(port.written(), "SS115200\n00P\n\n");
  // At the new rate the twin hears it (it was told the port's rate: no garbling of its own).
  port.board_sends("\nVV\n", 115200);
  ASSERT_TRUE(eventually([&] { return ends_with(port.written(), "\n\n") && port.written().size() > 40; }));
  log = port.log();
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[2].bit_rate, 115200u);
  // The garbled line (ended by the LF that starts the next) gets the twin's answer to a
  // command it does not know; then VV, once.
  const size_t vv = log[2].bytes.find("VV\n00P\nVEND:");
  EXPECT_NE(vv, std::string::npos);
  EXPECT_EQ(log[2].bytes.find("VV\n00P"), vv);
  EXPECT_EQ(log[2].bytes.find("\xA9\xA9\xF5\n"), 0u);  // the echo of what the twin heard

  // RS: back to the power-on rate, again once its reply has gone.
  const size_t before = port.written().size();
  port.board_sends("RS\n", 115200);
  ASSERT_TRUE(eventually([&] { return port.bit_rate() == 19200; }));
  log = port.log();
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log[2].bytes.substr(before - log[0].bytes.size()), "RS\n00P\n\n");
  EXPECT_TRUE(log[3].rate_change);
  EXPECT_EQ(log[3].bit_rate, 19200u);
  server.stop();
  EXPECT_FALSE(server.failed());
  EXPECT_EQ(server.stats().rate_changes, 2u);
}

TEST(DeviceServerSerial, TheUsbModelNeverChangesThePortsRate) {
  hk::HokuyoDevice dev = make_device("utm-30lx");
  FakeSerialPort port(115200);
  rig::conform::DeviceServer server(dev, port);
  server.start();
  port.board_sends("SS500000\n", 115200);
  // scip2.md: 04 "not supported" on USB models (checksum of "04" is 'T').
  ASSERT_TRUE(eventually([&] { return port.written() == "SS500000\n04T\n\n"; })) << port.written();
  port.board_sends("BM\n", 115200);
  ASSERT_TRUE(eventually([&] { return ends_with(port.written(), "BM\n00P\n\n"); })) << port.written();
  server.stop();
  EXPECT_EQ(port.bit_rate(), 115200u);
  for (const auto& e : port.log()) EXPECT_FALSE(e.rate_change);
}

std::filesystem::path link_path(const std::string& tag) {
  return std::filesystem::temp_directory_path() / ("device_server_" + tag + "_" + std::to_string(::getpid()));
}

TEST(DeviceServerPty, WhatIsSentWithNobodyListeningIsLostNotQueued) {
  hk::HokuyoDevice dev = make_device("utm-30lx");
  rig::transport::PtyLink link(link_path("nobody"), 115200);
  rig::conform::DeviceServer server(dev, link);
  server.start();
  {
    rig::conform::TtyClient c(link.link_path().string(), 115200);
    c.write_all("MD0000108000000\n");
    std::string got;
    // 00P, then the first scan block (3.3 kB, 0.29 s at 115200).
    c.read_until(got, Clock::now() + std::chrono::seconds(2),
                 [](const std::string& b) { return b.find("99b") != std::string::npos; });
    ASSERT_NE(got.find("99b"), std::string::npos);
  }  // the client goes, the twin streams on
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  EXPECT_GT(server.stats().bytes_lost_no_client, 3000u);
  rig::conform::TtyClient again(link.link_path().string(), 115200);
  std::string first;
  again.read_until(first, Clock::now() + std::chrono::milliseconds(30), [](const std::string&) { return false; });
  // Queued, the pty would hand over 4 kB at once; paced, 30 ms at 115200 carry ~350 bytes.
  EXPECT_LT(first.size(), 1000u);
  again.write_all("QT\n");
  std::string rest;
  again.read_until(rest, Clock::now() + std::chrono::seconds(2),
                   [](const std::string& b) { return b.find("QT\n00P\n\n") != std::string::npos; });
  EXPECT_NE(rest.find("QT\n00P\n\n"), std::string::npos);
  server.stop();
  EXPECT_FALSE(server.failed());
  EXPECT_EQ(server.stats().client_opens, 2u);  // the first client and the one that came back
}

// A client that reads 300 ms late (what a pty's flush worker waiting for a CPU does to the
// bytes) sees a 300 ms reply; the server saw the twin answer within its 2 ms latency, its 1 ms
// loop and the line's pacing.
TEST(DeviceServerPty, ReplyTimeAtTheDeviceSideLeavesOutALateRead) {
  hk::HokuyoDevice dev = make_device("utm-30lx");
  rig::transport::PtyLink link(link_path("reply_time"), 115200);
  rig::conform::DeviceServer server(dev, link);
  server.start();
  rig::conform::TtyClient c(link.link_path().string(), 115200);
  const auto before = Clock::now();
  EXPECT_FALSE(server.reply_ms_after(before).has_value());  // nothing sent yet
  c.write_all("VV\n");
  const auto sent = Clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::string got;
  const auto first = c.read_until(got, Clock::now() + std::chrono::seconds(2),
                                  [](const std::string& b) { return b.find("\n\n") != std::string::npos; });
  ASSERT_NE(got.find("VV\n00P\n"), std::string::npos);
  const double client_ms = std::chrono::duration<double, std::milli>(first - sent).count();
  EXPECT_GE(client_ms, 300.0);
  const std::optional<double> device_ms = server.reply_ms_after(before);
  ASSERT_TRUE(device_ms.has_value());
  EXPECT_GE(*device_ms, 2.0);   // the twin's reply latency (HokuyoOptions::reply_latency_s)
  EXPECT_LT(*device_ms, 100.0);
  // Nothing read since the reply: no reply time after it either.
  EXPECT_FALSE(server.reply_ms_after(Clock::now()).has_value());
  server.stop();
  EXPECT_FALSE(server.failed());
}

}  // namespace
