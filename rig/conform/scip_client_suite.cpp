#include "rig/conform/scip_client_suite.h"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

#include "rig/conform/device_server.h"
#include "rig/conform/scip_sensor_suite.h"
#include "rig/devices/hokuyo/analytic_room.h"
#include "rig/devices/hokuyo/hokuyo_device.h"
#include "rig/transport/pty_link.h"

namespace rig::conform {
namespace hk = rig::devices::hokuyo;

namespace {

bool digits(const std::string& s, size_t from, size_t n) {
  if (s.size() < from + n) return false;
  for (size_t i = from; i < from + n; ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}
unsigned num(const std::string& s, size_t from, size_t n) {
  return static_cast<unsigned>(std::stoul(s.substr(from, n)));
}

}  // namespace

// scip2.md "Framing" and "Commands": letters, fixed-width decimal parameters, an optional
// `;` + up to 16 characters of [A-Za-z0-9 ._+@].
std::string scip_command_problem(const std::string& line_in, unsigned amin, unsigned amax) {
  std::string line = line_in;
  if (const size_t semi = line.find(';'); semi != std::string::npos) {
    const std::string str = line.substr(semi + 1);
    if (str.size() > 16) return "string longer than 16 characters";
    for (unsigned char c : str)
      if (!(std::isalnum(c) || c == ' ' || c == '.' || c == '_' || c == '+' || c == '@'))
        return "bad character in the string";
    line = line.substr(0, semi);
  }
  if (line == "VV" || line == "PP" || line == "II" || line == "BM" || line == "QT" ||
      line == "RS" || line == "RB" || line == "SCIP2.0")
    return {};
  const std::string c = line.substr(0, 2);
  if (c == "TM")
    return line.size() == 3 && line[2] >= '0' && line[2] <= '2' ? "" : "TM needs one code 0-2";
  if (c == "HS")
    return line.size() == 3 && (line[2] == '0' || line[2] == '1') ? "" : "HS needs 0 or 1";
  if (c == "SS") return line.size() == 8 && digits(line, 2, 6) ? "" : "SS needs 6 digits";
  if (c == "CR" || c == "DB")
    return line.size() == 4 && digits(line, 2, 2) ? "" : c + " needs 2 digits";
  const bool get = c == "GD" || c == "GS" || c == "GE";
  const bool stream = c == "MD" || c == "MS" || c == "ME";
  if (get || stream) {
    const size_t want = get ? 12 : 15;
    if (line.size() != want || !digits(line, 2, want - 2))
      return c + " needs " + std::to_string(want - 2) + " digits";
    const unsigned start = num(line, 2, 4), end = num(line, 6, 4);
    if (end < start) return "end before start";
    if (start < amin || end > amax) return "steps outside AMIN..AMAX";
    return {};
  }
  return "not a SCIP 2.0 command";
}

namespace {

using SteadyClock = std::chrono::steady_clock;

// What the client sent, line by line (LF, CR or CR LF end a line).
struct ClientLog {
  std::mutex m;
  std::string partial;
  bool last_cr = false;
  struct Line {
    double t_s;
    std::string text;
  };
  std::vector<Line> lines;
  double first_byte_s = -1;

  void feed(std::span<const uint8_t> bytes, double t) {
    std::lock_guard<std::mutex> l(m);
    if (first_byte_s < 0) first_byte_s = t;
    for (uint8_t b : bytes) {
      if (b == '\n' && last_cr) {
        last_cr = false;
        continue;
      }
      last_cr = b == '\r';
      if (b == '\n' || b == '\r') {
        lines.push_back({t, partial});
        partial.clear();
      } else {
        partial.push_back(static_cast<char>(b));
      }
    }
  }
  std::vector<Line> snapshot() {
    std::lock_guard<std::mutex> l(m);
    return lines;
  }
  double first() {
    std::lock_guard<std::mutex> l(m);
    return first_byte_s;
  }
};

bool sent_after(ClientLog& log, double t, std::initializer_list<const char*> prefixes,
                double* when = nullptr) {
  for (const auto& l : log.snapshot()) {
    if (l.t_s < t) continue;
    for (const char* p : prefixes)
      if (l.text.rfind(p, 0) == 0) {
        if (when) *when = l.t_s;
        return true;
      }
  }
  return false;
}

}  // namespace

Report run_scip_client_suite(const std::string& link_path, const ScipClientOptions& o) {
  const SpecModel* sm = spec_model(o.model);
  if (!sm) throw std::invalid_argument("unknown model " + o.model);
  Report rep("scip-client");
  hk::HokuyoOptions ho;
  ho.model = o.model;
  ho.seed = o.seed;
  hk::HokuyoDevice dev(ho, hk::rectangular_room({}, [](double) {
                         return hk::RoomPose{2.0, 1.5, 0.0};
                       }));
  transport::PtyLink link(link_path, 115200);
  DeviceServer server(dev, link);
  ClientLog log;
  server.set_receive_tap([&log](std::span<const uint8_t> b, double t) { log.feed(b, t); });
  server.start();
  if (o.on_link_ready) o.on_link_ready();

  const auto sleep_s = [](double s) {
    std::this_thread::sleep_for(std::chrono::duration<double>(s));
  };
  const auto streaming = [&] {
    bool s = false;
    server.with_device([&](devices::SerialDevice&) { s = dev.streaming(); });
    return s;
  };
  // Streaming, and still streaming 0.3 s later (not a stream the client is about to stop).
  const auto wait_streaming = [&](double bound_s) {
    const double until = server.now_s() + bound_s;
    while (server.now_s() < until) {
      if (streaming()) {
        sleep_s(0.3);
        if (streaming()) return true;
      }
      sleep_s(0.05);
    }
    return false;
  };

  // The sensor streaming and the client quiet for settle_s: it is done reconnecting. A check
  // that injects bytes into the sensor (as another program on the line would) waits for
  // this, since the sensor's own stream runs on through a stall and "streaming" alone does
  // not say the client is back: a client still searching bit rates would have the twin
  // read the injection at its wrong rate, as garbage (the twin models the board's UART).
  const auto wait_client_settled = [&](double bound_s) {
    constexpr double settle_s = 0.5;
    const double until = server.now_s() + bound_s;
    while (server.now_s() < until) {
      const auto lines = log.snapshot();
      const double last = lines.empty() ? 0.0 : lines.back().t_s;
      if (streaming() && server.now_s() - last >= settle_s) return true;
      sleep_s(0.05);
    }
    return false;
  };

  // Every line the client sent, over the whole run (also when the run ends early).
  const auto check_commands = [&] {
    size_t bad = 0, total = 0;
    std::string first_bad;
    for (const auto& l : log.snapshot()) {
      if (l.text.empty()) continue;  // scip2.md: an empty line is allowed (and gets no reply)
      ++total;
      const std::string p = scip_command_problem(l.text, sm->amin, sm->amax);
      if (!p.empty() && bad++ == 0) first_bad = l.text + " (" + p + ")";
    }
    rep.expect(bad == 0 && total > 0, "commands", "every line sent is a valid SCIP 2.0 command",
               std::to_string(bad) + " of " + std::to_string(total) +
                   " lines malformed; first: " + first_bad,
               first_bad);
  };

  // 1. The client appears and connects to the sensor as it powered up.
  const double until_client = server.now_s() + o.wait_client_s;
  while (log.first() < 0 && server.now_s() < until_client) sleep_s(0.05);
  if (log.first() < 0) {
    rep.fail("connect", "the client sends something",
             "no byte within " + std::to_string(static_cast<int>(o.wait_client_s)) + " s");
    server.stop();
    return rep;
  }
  const bool scip11 = dev.scip11();
  const bool connected = wait_streaming(o.connect_bound_s);
  const std::string start_state =
      std::string(scip11 ? "SCIP 1.1" : "SCIP 2.0") +
      (sm->usb ? "" : ", " + std::to_string(sm->default_bit_rate) + " bit/s");
  rep.expect(connected, "connect", "connects at power-up (" + start_state + ") and streams",
             "no running stream within " + std::to_string(static_cast<int>(o.connect_bound_s)) +
                 " s of its first byte");
  if (scip11)
    rep.expect(sent_after(log, 0, {"SCIP2.0"}), "connect",
               "switches a SCIP 1.1 sensor with SCIP2.0", "never sent SCIP2.0");
  else
    rep.skip("connect", "switches a SCIP 1.1 sensor with SCIP2.0", "the model starts in SCIP 2.0");
  if (!connected) {
    check_commands();
    server.stop();
    return rep;
  }

  // 2. A scan whose checksum the rig corrupted: the client must keep going sanely.
  server.with_device(
      [&](devices::SerialDevice&) { dev.faults().data_checksum_error_probability = 1.0; });
  sleep_s(sm->usb ? 0.06 : 0.25);
  server.with_device(
      [&](devices::SerialDevice&) { dev.faults().data_checksum_error_probability = 0.0; });
  sleep_s(o.observe_s);
  rep.expect(wait_streaming(o.recover_bound_s), "robustness",
             "streams on after a scan with a corrupted checksum",
             "no running stream after the corrupted scan");

  // 3. A stall: the sensor says nothing (and hears nothing) while its stream runs on; when it
  // comes back it is still streaming, so the client meets scan blocks where it expects echoes.
  const double stall_from = server.now_s();
  server.with_device([&](devices::SerialDevice&) {
    dev.faults().silent_from_s = stall_from;
    dev.faults().silent_until_s = stall_from + o.stall_s;
  });
  sleep_s(o.stall_s);
  const double stall_end = server.now_s();
  const bool still = streaming();
  double t_cmd = 0;
  bool resent = false;
  const double until = stall_end + o.recover_bound_s;
  while (server.now_s() < until &&
         !(resent = sent_after(log, stall_end, {"QT", "MD", "MS", "ME", "GD", "GS", "GE"}, &t_cmd)))
    sleep_s(0.05);
  rep.expect(resent, "robustness",
             "re-sends QT/MD within " + std::to_string(static_cast<int>(o.recover_bound_s)) +
                 " s after a stall",
             "nothing sent after the stall ended");
  const bool back = wait_streaming(o.recover_bound_s);
  rep.expect(back, "robustness", "streams again after a stall",
             "no running stream after the stall");
  if (still)
    rep.expect(back && sent_after(log, stall_end, {"QT"}), "connect",
               "reconnects to a sensor still streaming (QT first)",
               "did not stop the old stream with QT");
  else
    rep.skip("connect", "reconnects to a sensor still streaming (QT first)",
             "the stream had ended during the stall");

  // 4. Time-adjust mode: the sensor is put into it behind the client's back; everything but
  // TM is refused (0E) until the client sends TM2.
  (void)wait_client_settled(o.recover_bound_s);
  const double adj_from = server.now_s();
  server.with_device([&](devices::SerialDevice&) {
    const std::string inject = "QT\nTM0\n";
    dev.receive({reinterpret_cast<const uint8_t*>(inject.data()), inject.size()}, adj_from);
  });
  sleep_s(0.2);
  const bool adj_ok = wait_streaming(o.recover_bound_s + o.stall_s);
  rep.expect(adj_ok && sent_after(log, adj_from, {"TM2"}), "connect",
             "leaves time-adjust mode (TM2) and streams",
             adj_ok ? "streams, but never sent TM2" : "no running stream after adjust mode");

  // 5. A power cycle: RS-232 models come back at their default bit rate (and the URG-04LX
  // in SCIP 1.1).
  if (!sm->usb) {
    server.with_device([&](devices::SerialDevice&) { dev.power_off(); });
    sleep_s(0.5);
    server.with_device([&](devices::SerialDevice&) { dev.power_on(server.now_s()); });
    rep.expect(wait_streaming(o.connect_bound_s), "connect", "streams again after a power cycle",
               "no running stream after the power cycle");
    // 6. A wrong bit rate: the sensor moves to another rate behind the client's back (as if
    // another program had sent SS); scip2.md: a client tries the rates and switches with SS.
    (void)wait_client_settled(o.recover_bound_s);
    uint32_t board = 0;
    try {
      board = link.bit_rate();
    } catch (const std::exception&) {
    }
    const uint32_t other = board == 115200 ? 19200 : 115200;
    char ss[16];
    std::snprintf(ss, sizeof ss, "QT\nSS%06u\n", other);
    server.with_device([&](devices::SerialDevice&) {
      dev.receive({reinterpret_cast<const uint8_t*>(ss), std::strlen(ss)}, server.now_s());
    });
    sleep_s(0.3);
    rep.expect(wait_streaming(o.connect_bound_s), "connect",
               "finds a wrong bit rate (the sensor moved to " + std::to_string(other) +
                   " bit/s) and streams",
               "no running stream within " + std::to_string(static_cast<int>(o.connect_bound_s)) +
                   " s (client at " + std::to_string(board) + " bit/s)");
  } else {
    rep.skip("connect", "streams again after a power cycle",
             "USB model: nothing to reset but the stream");
    rep.skip("connect", "finds a wrong bit rate", "USB model: no bit rate");
  }

  check_commands();
  server.stop();
  rep.expect(!server.failed(), "rig", "the link stayed up", "the pty failed");
  return rep;
}

}  // namespace rig::conform
