// `conform scip-sensor` against the Hokuyo twin served on a pty in wall-clock time: both
// models pass; each quirk mode is caught by the check it should trip.
#include "rig/conform/scip_sensor_suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "rig/conform/device_server.h"
#include "rig/devices/hokuyo/analytic_room.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "tests/rig/conform/junit_check.h"

namespace {
namespace hk = rig::devices::hokuyo;
using rig::conform::Report;
using rig::conform::Verdict;

std::filesystem::path link_path(const std::string& tag) {
  return std::filesystem::temp_directory_path() /
         ("conform_" + tag + "_" + std::to_string(::getpid()));
}

// The timing check is made on the server's reply times: the rig serves the twin.
Report run_against(hk::HokuyoOptions o, const std::string& tag) {
  hk::HokuyoDevice dev(o, hk::rectangular_room({}, [](double) {
                         return hk::RoomPose{2.0, 1.5, 0.3};
                       }));
  const uint32_t rate = dev.model().usb ? 115200 : dev.model().default_bit_rate;
  rig::transport::PtyLink link(link_path(tag), rate);
  rig::conform::DeviceServer server(dev, link);
  server.start();
  rig::conform::TtyClient tty(link.link_path().string(), rate);
  rig::conform::ScipSensorOptions so;
  so.model = o.model;
  so.bit_rate = rate;
  so.device_reply_ms = [&server](auto sent) { return server.reply_ms_after(sent); };
  Report r = rig::conform::run_scip_sensor_suite(tty, so);
  server.stop();
  EXPECT_FALSE(server.failed());
  r.print_table(std::cout);
  return r;
}

void expect_all_pass(const Report& r) {
  for (const auto& c : r.checks())
    EXPECT_NE(c.verdict, Verdict::kFail) << c.group << " / " << c.name << ": " << c.message
                                         << " bytes: " << rig::conform::escape_bytes(c.bytes);
  EXPECT_GT(r.count(Verdict::kPass), 60u);
  EXPECT_EQ(conform_test::junit_problems(r.junit_xml()), "");
}

Verdict verdict(const Report& r, const std::string& group, const std::string& name) {
  const auto* c = r.find(group, name);
  EXPECT_NE(c, nullptr) << group << " / " << name;
  return c ? c->verdict : Verdict::kSkipped;
}

TEST(ConformScipSensor, Utm30lxPasses) {
  hk::HokuyoOptions o;
  o.model = "utm-30lx";
  const Report r = run_against(o, "utm");
  expect_all_pass(r);
  EXPECT_EQ(verdict(r, "GE", "GE: 00"), Verdict::kPass);
  EXPECT_EQ(verdict(r, "SS", "invalid rate: 02"), Verdict::kSkipped);  // USB
}

TEST(ConformScipSensor, Urg04lxPassesFromScip11) {
  hk::HokuyoOptions o;
  o.model = "urg-04lx";  // powers up in SCIP 1.1
  const Report r = run_against(o, "urg");
  expect_all_pass(r);
  EXPECT_EQ(verdict(r, "connect", "SCIP 1.1 at power-up: SCIP2.0 answered with a 1-character 0"),
            Verdict::kPass);
  EXPECT_EQ(verdict(r, "SS", "invalid rate: 02"), Verdict::kPass);
  EXPECT_EQ(verdict(r, "GE", "GE: 00"), Verdict::kSkipped);  // no intensity: optional
}

TEST(ConformScipSensor, TimerWrapIsCheckedWhenNear) {
  hk::HokuyoOptions o;
  o.model = "utm-30lx";
  o.timer_start_ms = (1u << 24) - 2500;
  const Report r = run_against(o, "wrap");
  expect_all_pass(r);
  EXPECT_EQ(verdict(r, "timing", "time stamps wrap at 2^24 ms"), Verdict::kPass);
}

TEST(ConformScipSensor, QuirkVvExtraLineTripsVvLines) {
  hk::HokuyoOptions o;
  o.model = "urg-04lx";
  o.quirks.vv_extra_line = "STAT:Sensor works well.";
  const Report r = run_against(o, "q_vv");
  EXPECT_EQ(verdict(r, "VV", "exactly the lines VEND,PROD,FIRM,PROT,SERI"), Verdict::kFail);
  EXPECT_EQ(r.count(Verdict::kFail), 1u);
}

TEST(ConformScipSensor, QuirkOtherModelsStatTripsStat) {
  hk::HokuyoOptions o;
  o.model = "utm-30lx";
  o.quirks.ii_stat = "Sensor works well.";
  const Report r = run_against(o, "q_stat");
  EXPECT_EQ(verdict(r, "II", "STAT is the model's healthy text"), Verdict::kFail);
  EXPECT_EQ(r.count(Verdict::kFail), 1u);
}

TEST(ConformScipSensor, QuirkSlowReplyTripsTiming) {
  hk::HokuyoOptions o;
  o.model = "utm-30lx";
  o.quirks.slow_reply_s = 0.2;
  const Report r = run_against(o, "q_slow");
  EXPECT_EQ(verdict(r, "timing", "first byte of a reply within 140 ms (at the device's side of the line)"),
            Verdict::kFail);
}

TEST(ConformScipSensor, CrLfLineEndsTripLfOnly) {
  hk::HokuyoOptions o;
  o.model = "utm-30lx";
  // The twin's CR LF fault (scip2.md "Framing": what breaks real clients).
  hk::HokuyoDevice dev(o, hk::rectangular_room({}, [](double) {
                         return hk::RoomPose{2.0, 1.5, 0.0};
                       }));
  dev.faults().crlf_line_ends = true;
  rig::transport::PtyLink link(link_path("crlf"), 115200);
  rig::conform::DeviceServer server(dev, link);
  server.start();
  rig::conform::TtyClient tty(link.link_path().string(), 115200);
  const Report r = rig::conform::run_scip_sensor_suite(tty, {});
  server.stop();
  EXPECT_TRUE(r.failed());
  // Without the server's reply times the timing check is made where the rig reads, and says so.
  EXPECT_NE(r.find("timing", "first byte of a reply within 140 ms (at the rig's end of the line)"), nullptr);
  EXPECT_EQ(verdict(r, "connect", "QT answered 00"), Verdict::kFail);
  EXPECT_EQ(verdict(r, "framing", "LF only (no CR)"), Verdict::kFail);
}

}  // namespace
