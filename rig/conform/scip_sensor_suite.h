// `benchrig conform scip-sensor`: the rig is the client and checks a sensor against
// ../shared/docs/scip2.md (commands, error statuses, framing, timing, MD counts and interval,
// cluster semantics, GD/GS/GE consistency). Replies are read with scip_wire.h, the checker's
// own reading of the specification, never with protocol/scip.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "rig/conform/report.h"
#include "rig/conform/tty_client.h"

namespace rig::conform {

// What scip2.md says a model reports ("Real sensors' values").
struct SpecModel {
  std::string name;  // "utm-30lx", "urg-04lx"
  std::string modl, prod, stat;
  uint32_t dmin_mm, dmax_mm;
  uint32_t ares, amin, amax, afrt, scan_rpm;
  bool usb;
  uint32_t default_bit_rate;  // RS-232 models
  bool has_intensity;         // GE/ME (UTM-30LX)
};
// nullptr for an unknown name.
const SpecModel* spec_model(const std::string& name);

struct ScipSensorOptions {
  std::string model = "utm-30lx";
  uint32_t bit_rate = 0;             // the line's rate (0: the model's default, 115200 for USB)
  double reply_deadline_ms = 140.0;  // scip2.md: first byte of a reply within 140 ms
  double wrap_window_s = 20.0;       // the 24-bit wrap is checked when it is this close
  double range_tolerance_mm = 60.0;  // between two scans of a still scene (noise)
  double consistent_fraction = 0.9;  // of steps valid in both that must agree within it
  // When the rig serves the device itself (DeviceServer::reply_ms_after, given the time just
  // before a command was written): the reply's time at the device's side of the line. The
  // timing check is then made on it, and named so; without it (a sensor on a port, a twin in
  // another process) the check times the reply at the rig's end, which includes the kernel's
  // delivery of the bytes both ways (device_server.h: under load, a pty's flush worker can
  // wait hundreds of ms for a CPU).
  std::function<std::optional<double>(Clock::time_point)> device_reply_ms;
};

// Runs every check on an open line; never throws for a non-conforming sensor (that is a
// failed check). Throws transport::TransportError when the line itself breaks.
Report run_scip_sensor_suite(TtyClient& tty, const ScipSensorOptions& options);

}  // namespace rig::conform
