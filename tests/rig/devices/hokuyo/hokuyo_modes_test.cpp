// The twin's modes: time adjust (TM0/1/2 and refusals), SCIP 1.1 at power-up on the URG,
// and SS bit-rate changes with a board on the wrong rate.
#include <gtest/gtest.h>

#include "tests/rig/devices/hokuyo/bench.h"

using namespace hokuyo_test;

TEST(HokuyoModes, TimeAdjustModeAndItsRefusals) {
  Bench b(quiet_options());
  EXPECT_EQ(b.ask("TM1\n"), "TM1\n04T\n\n");  // not in adjust mode
  EXPECT_EQ(b.ask("TM2\n"), "TM2\n03S\n\n");
  EXPECT_EQ(b.ask("BM\n"), "BM\n00P\n\n");
  EXPECT_EQ(b.ask("TM0\n"), "TM0\n00P\n\n");
  EXPECT_TRUE(b.dev.time_adjust());
  EXPECT_FALSE(b.dev.laser_on());            // adjust mode turns the laser off
  EXPECT_EQ(b.ask("TM0\n"), "TM0\n02R\n\n");  // already in it
  EXPECT_EQ(b.ask("BM\n"), "BM\n0Ee\n\n");    // everything else is refused
  EXPECT_EQ(b.ask("QT\n"), "QT\n0Ee\n\n");
  EXPECT_EQ(b.ask("GD0000108001\n"), "GD0000108001\n0Ee\n\n");
  EXPECT_EQ(b.ask("MD0000108001000\n"), "MD0000108001000\n0Ee\n\n");
  b.run_until(1.2345);
  const std::string tm1 = b.ask("TM1\n");
  const auto ls = lines(tm1);
  ASSERT_EQ(ls.size(), 4u);
  EXPECT_EQ(ls[0], "TM1");
  EXPECT_EQ(ls[1], "00P");
  ASSERT_EQ(ls[2].size(), 5u);
  EXPECT_EQ(definition_checksum(ls[2].substr(0, 4)), ls[2][4]);
  EXPECT_NEAR(static_cast<double>(decode_stamp(ls[2])), 1236.5, 1.6);  // 1.2345 s + latency
  EXPECT_EQ(tm1.substr(tm1.size() - 2), "\n\n");
  EXPECT_EQ(b.ask("TM2\n"), "TM2\n00P\n\n");
  EXPECT_FALSE(b.dev.time_adjust());
  EXPECT_EQ(b.ask("BM\n"), "BM\n00P\n\n");
}

TEST(HokuyoModes, Urg04lxStartsInScip11AndSwitches) {
  HokuyoOptions o = quiet_options("urg-04lx");
  o.start_in_scip11.reset();  // the model's default
  Bench b(o);
  EXPECT_TRUE(b.dev.scip11());
  EXPECT_EQ(b.ask("QT\n"), "QT\nE\n\n");
  EXPECT_EQ(b.ask("PP\n"), "PP\nE\n\n");
  EXPECT_EQ(b.ask("SCIP2.0\n"), "SCIP2.0\n0\n\n");
  EXPECT_FALSE(b.dev.scip11());
  EXPECT_EQ(b.dev.faults().scip11_replies_sent, 3u);  // QT, PP and the switch
  EXPECT_EQ(b.ask("QT\n"), "QT\n00P\n\n");
  EXPECT_EQ(b.ask("SCIP2.0\n"), "SCIP2.0\n0Ee\n\n");
  EXPECT_EQ(b.ask("PP\n"), fixture("pp_urg04lx.reply"));
}

TEST(HokuyoModes, Utm30lxStartsInScip20) {
  HokuyoOptions o = quiet_options("utm-30lx");
  o.start_in_scip11.reset();
  Bench b(o);
  EXPECT_FALSE(b.dev.scip11());
  EXPECT_EQ(b.ask("QT\n"), "QT\n00P\n\n");
}

TEST(HokuyoModes, SsOnUrgChangesTheRateAfterTheReply) {
  Bench b(quiet_options("urg-04lx"));
  EXPECT_EQ(b.dev.bit_rate(), 19200u);
  b.dev.board_bit_rate_changed(19200);
  EXPECT_EQ(b.ask("SS019200\n"), "SS019200\n03S\n\n");  // already at that rate
  EXPECT_EQ(b.ask("SS123456\n"), "SS123456\n02R\n\n");  // not a rate it knows
  EXPECT_EQ(b.ask("SS11520x\n"), "SS11520x\n01Q\n\n");
  EXPECT_EQ(b.ask("SS115200\n"), "SS115200\n00P\n\n");  // answered at the old rate
  EXPECT_EQ(b.dev.bit_rate(), 115200u);
  // The board is still at 19200: the sensor hears garbage and answers garbage, if at all.
  const std::string garbled = b.ask("QT\n", 0.05);
  EXPECT_EQ(garbled.find("QT\n00P\n\n"), std::string::npos);
  // Sync the board to the new rate. A robust client first sends an empty line to flush
  // whatever the garbage left in the sensor's line buffer, then its command.
  b.dev.board_bit_rate_changed(115200);
  b.ask("\n", 0.05);
  EXPECT_EQ(b.ask("QT\n"), "QT\n00P\n\n");
  // RS puts the rate back to the default after its reply.
  EXPECT_EQ(b.ask("RS\n"), "RS\n00P\n\n");
  EXPECT_EQ(b.dev.bit_rate(), 19200u);
  b.dev.board_bit_rate_changed(19200);
  b.ask("\n", 0.05);
  EXPECT_EQ(b.ask("QT\n"), "QT\n00P\n\n");
}

TEST(HokuyoModes, SsRateSwitchWaitsForTheReplyToLeave) {
  Bench b(quiet_options("urg-04lx"));
  b.dt = 0.0001;
  b.send("SS057600\n");
  b.run_for(0.0021);  // the reply is out (latency 2 ms), its 15 bytes take 7.8 ms at 19200
  EXPECT_EQ(b.take(), "SS057600\n00P\n\n");
  EXPECT_EQ(b.dev.bit_rate(), 19200u);
  b.run_for(0.008);
  EXPECT_EQ(b.dev.bit_rate(), 57600u);
}

TEST(HokuyoModes, WrongBoardRateGarblesIncomingBytes) {
  Bench b(quiet_options("urg-04lx"));
  b.dev.board_bit_rate_changed(115200);  // the device stays at 19200
  const std::string out = b.ask("QT\n", 0.05);
  EXPECT_EQ(out.find("QT\n00P"), std::string::npos);
  b.dev.board_bit_rate_changed(19200);
  b.ask("\n", 0.05);
  EXPECT_EQ(b.ask("QT\n"), "QT\n00P\n\n");
}

TEST(HokuyoModes, UsbModelIgnoresBoardBitRates) {
  Bench b(quiet_options("utm-30lx"));
  b.dev.board_bit_rate_changed(57600);
  EXPECT_EQ(b.dev.bit_rate(), 57600u);
  EXPECT_EQ(b.ask("QT\n"), "QT\n00P\n\n");
}

TEST(HokuyoModes, StartupDelayIgnoresEarlyBytes) {
  HokuyoOptions o = quiet_options();
  o.startup_s = 0.5;
  Bench b(o);
  EXPECT_EQ(b.ask("QT\n"), "");
  b.run_until(0.5);
  EXPECT_EQ(b.ask("QT\n"), "QT\n00P\n\n");
}

TEST(HokuyoModes, UnknownModelIsRefused) {
  HokuyoOptions o;
  o.model = "lms-200";
  EXPECT_THROW(HokuyoDevice(o, still_room()), std::invalid_argument);
  EXPECT_THROW(HokuyoDevice(quiet_options(), RangeSource{}), std::invalid_argument);
  HokuyoOptions slow = quiet_options();
  slow.reply_latency_s = 0.5;
  EXPECT_THROW(HokuyoDevice(slow, still_room()), std::invalid_argument);
}
