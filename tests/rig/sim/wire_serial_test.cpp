// The mission's wire on a serial port (benchrig run --target serial): the port is the
// twin's UART, so after the URG's SS reply has reached the board at the old rate the port
// takes the new rate and the twin hears the board at it; RS takes it back. The port is a
// FakeSerialPort (CI has no serial ports), the clock simulated, 1 ms a step.
#include "rig/sim/wire.h"

#include <gtest/gtest.h>

#include <string>

#include "rig/devices/hokuyo/analytic_room.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "tests/rig/transport/fake_serial_port.h"

namespace {
namespace hk = rig::devices::hokuyo;
using rig::transport::testing::FakeSerialPort;

constexpr double kStep_s = 0.001;

struct Bench {
  Bench() : dev(options(), hk::rectangular_room({}, [](double) { return hk::RoomPose{2.0, 1.5, 0.0}; })),
            port(19200), wire("laser", port, dev, nullptr, 0) {}
  static hk::HokuyoOptions options() {
    hk::HokuyoOptions o;
    o.model = "urg-04lx";
    o.start_in_scip11 = false;
    return o;
  }
  // The mission's wall-clock period, for d_s of simulated time.
  void run(double d_s) {
    for (const double end = t + d_s; t < end; t += kStep_s) {
      wire.refresh_board_bit_rate();
      wire.collect_from_board(t);
      wire.advance_device(t);
      wire.deliver_to_board(t);
    }
  }
  hk::HokuyoDevice dev;
  FakeSerialPort port;
  rig::sim::Wire wire;
  double t = 0.0;
};

TEST(WireSerial, ThePortFollowsTheUrgsSsAfterTheReplyAndRsBack) {
  Bench b;
  b.run(0.01);
  b.port.board_sends("SS115200\n", 19200);
  b.run(0.1);
  auto log = b.port.log();
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].bit_rate, 19200u);
  EXPECT_EQ(log[0].bytes, "SS115200\n00P\n\n");  // scip2.md: the 00 reply at the old rate
  EXPECT_TRUE(log[1].rate_change);
  EXPECT_EQ(b.port.bit_rate(), 115200u);
  EXPECT_EQ(b.dev.bit_rate(), 115200u);

  b.port.board_sends("\nBM\n", 115200);  // heard cleanly: the twin was told the port's rate
  b.run(0.05);
  log = b.port.log();
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[2].bit_rate, 115200u);
  EXPECT_NE(log[2].bytes.find("BM\n00P\n\n"), std::string::npos) << log[2].bytes;

  b.port.board_sends("RS\n", 115200);
  b.run(0.05);
  log = b.port.log();
  ASSERT_EQ(log.size(), 4u);
  EXPECT_NE(log[2].bytes.find("RS\n00P\n\n"), std::string::npos);
  EXPECT_TRUE(log[3].rate_change);
  EXPECT_EQ(b.port.bit_rate(), 19200u);
  EXPECT_FALSE(b.wire.link_broken());
}

}  // namespace
