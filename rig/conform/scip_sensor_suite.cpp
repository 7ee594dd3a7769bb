#include "rig/conform/scip_sensor_suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <thread>
#include <utility>

#include "rig/conform/scip_wire.h"

namespace rig::conform {
namespace {

using scipwire::Reply;
using Ms = std::chrono::duration<double, std::milli>;

constexpr uint32_t kTimerModulo = 1u << 24;  // scip2.md: 24-bit millisecond timer
// Where the timing check measured (ScipSensorOptions::device_reply_ms), in its name.
constexpr const char* kAtTheDevice = " (at the device's side of the line)";
constexpr const char* kAtTheRig = " (at the rig's end of the line)";

const SpecModel kUtm{"utm-30lx",
                     "UTM-30LX",
                     "SOKUIKI Sensor TOP-URG UTM-30LX",
                     "Stable 000 no error.",
                     23,
                     60000,
                     1440,
                     0,
                     1080,
                     540,
                     2400,
                     true,
                     0,
                     true};
const SpecModel kUrg{"urg-04lx",
                     "URG-04LX(Hokuyo Automatic Co.,Ltd.)",
                     "SOKUIKI Sensor URG-04LX",
                     "Sensor works well.",
                     20,
                     5600,
                     1024,
                     44,
                     725,
                     384,
                     600,
                     false,
                     19200,
                     false};

std::string fmt(const char* f, unsigned a, unsigned b, unsigned c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

enum class Body { kStatusOnly, kKeys, kScan, kTime, kAny };

// The per-property tallies of framing and timing over every reply of the run.
struct Tally {
  size_t checked = 0, failed = 0;
  std::string first_message, first_bytes;
};

class Session {
 public:
  Session(TtyClient& tty, Report& rep, const ScipSensorOptions& o) : tty_(tty), rep_(rep), o_(o) {}

  // Sends cmd + LF and reads one reply (up to its LF LF or timeout_s).
  Reply command(const std::string& cmd, Body body, double timeout_s = 1.0) {
    buf_.clear();
    const auto before_write = Clock::now();
    tty_.write_all(cmd + "\n");
    const auto sent = Clock::now();
    Reply r = read_reply(sent, timeout_s);
    std::optional<double> device_ms;
    if (o_.device_reply_ms && r.first_byte_ms >= 0) device_ms = o_.device_reply_ms(before_write);
    note_latency(cmd, r, device_ms);
    if (body != Body::kAny) framing(r, cmd, body);
    return r;
  }
  void send_raw(const std::string& bytes) { tty_.write_all(bytes); }
  // Seconds the line needs for `bytes` at the suite's bit rate (10 bits a byte, 8N1).
  double line_s(double bytes) const { return bytes * 10.0 / rate_; }
  void set_rate(uint32_t r) { rate_ = r; }

  // The next reply already on its way (an MD/MS/ME block), measured from now.
  Reply next(double timeout_s) { return read_reply(Clock::now(), timeout_s); }

  void framing(const Reply& r, const std::string& echo, Body body) {
    tally("LF only (no CR)", r.raw.find('\r') == std::string::npos, "a CR in the reply", r.raw);
    tally("reply ends in a blank line", r.complete, "the reply did not end in LF LF", r.raw);
    if (r.lines.empty()) return;
    tally("exact echo", r.lines[0] == echo, "echo \"" + r.lines[0] + "\" for \"" + echo + "\"",
          r.raw);
    if (r.lines.size() < 2) return;
    tally("status line checksum", r.lines[1].size() == 3 && scipwire::line_checksum_ok(r.lines[1]),
          "status line \"" + r.lines[1] + "\"", r.raw);
    if (r.status() != "00" && r.status() != "99") return;
    for (size_t i = 2; i < r.lines.size(); ++i) {
      const std::string& l = r.lines[i];
      bool ok;
      if (body == Body::kKeys) {
        const auto k = scipwire::key_line(l);
        ok = k && k->checksum_ok;
      } else {
        ok = scipwire::line_checksum_ok(l);
      }
      tally("checksum on every line", ok, "line \"" + l + "\"", r.raw);
    }
    if (body == Body::kStatusOnly)
      tally("no data lines after a status-only reply", r.lines.size() == 2, "unexpected data lines",
            r.raw);
    if (body == Body::kScan && r.lines.size() >= 4) {
      for (size_t i = 3; i < r.lines.size(); ++i) {
        const bool last = i + 1 == r.lines.size();
        const size_t n = r.lines[i].size();
        tally("64-character data lines", last ? (n >= 2 && n <= 65) : n == 65,
              "data line " + std::to_string(i - 2) + " carries " +
                  std::to_string(n > 0 ? n - 1 : 0) + " characters" +
                  (last ? " (last line)" : " (not the last line: 64 expected)"),
              r.lines[i]);
      }
    }
  }

  void tally(const std::string& name, bool ok, const std::string& msg, const std::string& bytes) {
    auto it =
        std::find_if(framing_.begin(), framing_.end(), [&](auto& p) { return p.first == name; });
    if (it == framing_.end()) {
      framing_.push_back({name, {}});
      it = framing_.end() - 1;
    }
    ++it->second.checked;
    if (!ok && it->second.failed++ == 0) {
      it->second.first_message = msg;
      it->second.first_bytes = bytes;
    }
  }

  // The reply's time: at the device's side when the rig serves it and saw this reply go out,
  // else at the rig's end (also kept: the slowest, for the message).
  void note_latency(const std::string& cmd, const Reply& r, std::optional<double> device_ms) {
    ++timed_;
    const double rig_ms = r.first_byte_ms;
    const double ms = device_ms ? *device_ms : rig_ms;
    if (ms < 0 || ms > o_.reply_deadline_ms) {
      if (late_++ == 0) {
        late_msg_ =
            cmd + (ms < 0 ? ": no reply"
                          : ": first byte after " + std::to_string(static_cast<int>(ms)) + " ms");
        late_bytes_ = r.raw;
      }
    }
    if (ms > max_ms_) max_ms_ = ms;
    if (rig_ms > max_rig_ms_) max_rig_ms_ = rig_ms;
  }

  void finish() {
    for (const auto& [name, t] : framing_) {
      if (t.failed == 0)
        rep_.pass("framing", name);
      else
        rep_.fail("framing", name,
                  std::to_string(t.failed) + " of " + std::to_string(t.checked) +
                      " failed; first: " + t.first_message,
                  t.first_bytes);
    }
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.0f", o_.reply_deadline_ms);
    const bool device_side = static_cast<bool>(o_.device_reply_ms);
    const std::string name = std::string("first byte of a reply within ") + limit + " ms" +
                             (device_side ? kAtTheDevice : kAtTheRig);
    if (late_ == 0)
      rep_.pass("timing", name);
    else
      rep_.fail("timing", name,
                std::to_string(late_) + " of " + std::to_string(timed_) +
                    " replies late (slowest " + std::to_string(static_cast<int>(max_ms_)) +
                    " ms" +
                    (device_side ? ", at the rig's end " + std::to_string(static_cast<int>(max_rig_ms_)) + " ms"
                                 : std::string()) +
                    "); first: " + late_msg_,
                late_bytes_);
  }

  std::string drain(int silence_ms) {
    std::string got = buf_ + tty_.drain(silence_ms);
    buf_.clear();
    return got;
  }

 private:
  Reply read_reply(Clock::time_point from, double timeout_s) {
    const auto deadline = from + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(timeout_s));
    const bool had = !buf_.empty();
    // A reply ends in LF LF; a sensor that (wrongly) sends CR LF ends it in CR LF CR LF: take
    // that as the end too, so the framing checks can name the CR instead of timing out.
    const auto end_of = [](const std::string& b) -> std::pair<size_t, size_t> {
      const size_t lf = b.find("\n\n"), crlf = b.find("\r\n\r\n");
      if (crlf != std::string::npos && (lf == std::string::npos || crlf < lf)) return {crlf, 4};
      if (lf != std::string::npos) return {lf, 2};
      return {std::string::npos, 0};
    };
    auto first = tty_.read_until(
        buf_, deadline, [&](const std::string& b) { return end_of(b).first != std::string::npos; });
    const auto [end, len] = end_of(buf_);
    std::string raw;
    bool complete = end != std::string::npos;
    if (complete) {
      raw = buf_.substr(0, end + len);
      buf_.erase(0, end + len);
    } else {
      raw = std::move(buf_);
      buf_.clear();
    }
    Reply r = scipwire::split_reply(std::move(raw), complete);
    if (had)
      r.first_byte_ms = 0;
    else if (first != Clock::time_point{})
      r.first_byte_ms = Ms(first - from).count();
    return r;
  }

  TtyClient& tty_;
  Report& rep_;
  const ScipSensorOptions& o_;
  std::string buf_;
  uint32_t rate_ = 115200;
  std::vector<std::pair<std::string, Tally>> framing_;
  size_t timed_ = 0, late_ = 0;
  double max_ms_ = 0, max_rig_ms_ = 0;
  std::string late_msg_, late_bytes_;
};

std::string status_of(const Reply& r) { return r.status().empty() ? "no status" : r.status(); }

// One error-status check: the reply's status is one of `want`.
void expect_status(Report& rep, const std::string& group, const std::string& name, const Reply& r,
                   std::initializer_list<const char*> want) {
  const std::string s = r.status();
  bool ok = false;
  std::string w;
  for (const char* x : want) {
    ok = ok || s == x;
    w += (w.empty() ? "" : " or ") + std::string(x);
  }
  rep.expect(ok, group, name, "status " + status_of(r) + ", expected " + w, r.raw);
}

// Keys and values of a VV/PP/II reply.
std::vector<scipwire::KeyLine> keys_of(const Reply& r) {
  std::vector<scipwire::KeyLine> k;
  for (size_t i = 2; i < r.lines.size(); ++i)
    if (auto kl = scipwire::key_line(r.lines[i])) k.push_back(*kl);
  return k;
}

void expect_keys(Report& rep, const std::string& group, const Reply& r,
                 const std::vector<std::string>& want) {
  const auto k = keys_of(r);
  std::string got;
  for (const auto& x : k) got += (got.empty() ? "" : ",") + x.key;
  std::string exp;
  for (const auto& x : want) exp += (exp.empty() ? "" : ",") + x;
  const bool ok = k.size() == want.size() && r.lines.size() == want.size() + 2 &&
                  std::equal(want.begin(), want.end(), k.begin(),
                             [](const std::string& a, const auto& b) { return a == b.key; });
  rep.expect(
      ok, group, "exactly the lines " + exp,
      "lines " + std::to_string(r.lines.size() >= 2 ? r.lines.size() - 2 : 0) + " (" + got + ")",
      r.raw);
}

std::string value_of(const Reply& r, const std::string& key) {
  for (const auto& k : keys_of(r))
    if (k.key == key) return k.value;
  return {};
}

struct Geometry {
  uint32_t amin, amax, afrt, dmin, period_ms;
};

bool scan_ok(Report& rep, const std::string& group, const std::string& name, const Reply& r,
             const scipwire::Scan& s, size_t count) {
  if (!s.error.empty()) {
    rep.fail(group, name, s.error, r.raw);
    return false;
  }
  rep.expect(s.values.size() == count, group, name,
             std::to_string(s.values.size()) + " values, expected " + std::to_string(count), r.raw);
  return s.values.size() == count;
}

// Fraction of steps valid in both scans (>= dmin, <= cap) that agree within tol.
std::pair<double, size_t> agreement(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b,
                                    uint32_t dmin, uint32_t cap, double tol) {
  size_t both = 0, agree = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] < dmin || b[i] < dmin || a[i] > cap || b[i] > cap) continue;
    ++both;
    agree += std::abs(static_cast<double>(a[i]) - b[i]) <= tol;
  }
  return {both ? static_cast<double>(agree) / both : 0.0, both};
}

std::string pct(double f) { return std::to_string(static_cast<int>(std::lround(f * 100))) + " %"; }

// ---- the checks -------------------------------------------------------------------------

bool connect(Session& s, Report& rep, const SpecModel& m) {
  // scip2.md "What real clients do": an empty line, discard until 140 ms of silence, QT.
  s.drain(140);
  s.send_raw("\n");
  s.drain(140);
  Reply r = s.command("QT", Body::kAny);
  if (r.lines.size() >= 2 && r.lines[1] == "E") {
    Reply sw = s.command("SCIP2.0", Body::kAny);
    const bool ok =
        sw.lines.size() == 2 && sw.lines[0] == "SCIP2.0" && sw.lines[1] == "0" && sw.complete;
    rep.expect(ok, "connect", "SCIP 1.1 at power-up: SCIP2.0 answered with a 1-character 0",
               "reply to SCIP2.0", sw.raw);
    if (!m.usb)
      rep.pass("connect", "SCIP 1.1 at power-up answers QT with E");
    else
      rep.fail("connect", "SCIP 1.1 at power-up answers QT with E",
               "scip2.md: the UTM-30LX starts in SCIP 2.0", r.raw);
    r = s.command("QT", Body::kAny);
  } else {
    rep.skip("connect", "SCIP 1.1 at power-up: SCIP2.0 answered with a 1-character 0",
             "the sensor started in SCIP 2.0");
  }
  if (r.status() == "0E") {  // time-adjust mode refuses: leave it
    s.command("TM2", Body::kAny);
    r = s.command("QT", Body::kAny);
  }
  if (r.echo() != "QT") {  // still streaming: QT once more after the stream stopped
    s.drain(300);
    r = s.command("QT", Body::kAny);
  }
  s.framing(r, "QT", Body::kStatusOnly);
  const bool ok = r.echo() == "QT" && r.status() == "00";
  rep.expect(ok, "connect", "QT answered 00",
             r.raw.empty() ? "no reply (wrong bit rate or port?)" : "status " + status_of(r),
             r.raw);
  return ok;
}

Geometry info_checks(Session& s, Report& rep, const SpecModel& m) {
  Reply vv = s.command("VV", Body::kKeys);
  expect_status(rep, "VV", "status 00", vv, {"00"});
  expect_keys(rep, "VV", vv, {"VEND", "PROD", "FIRM", "PROT", "SERI"});
  rep.expect(value_of(vv, "PROT") == "SCIP 2.0", "VV", "PROT is SCIP 2.0",
             "PROT \"" + value_of(vv, "PROT") + "\"", vv.raw);
  rep.expect(value_of(vv, "VEND") == "Hokuyo Automatic Co.,Ltd.", "VV", "VEND is Hokuyo's",
             "VEND \"" + value_of(vv, "VEND") + "\"", vv.raw);
  rep.expect(value_of(vv, "PROD") == m.prod, "VV", "PROD names the model",
             "PROD \"" + value_of(vv, "PROD") + "\", scip2.md: \"" + m.prod + "\"", vv.raw);

  Reply pp = s.command("PP", Body::kKeys);
  expect_status(rep, "PP", "status 00", pp, {"00"});
  expect_keys(rep, "PP", pp, {"MODL", "DMIN", "DMAX", "ARES", "AMIN", "AMAX", "AFRT", "SCAN"});
  rep.expect(value_of(pp, "MODL") == m.modl, "PP", "MODL is the model's",
             "MODL \"" + value_of(pp, "MODL") + "\"", pp.raw);
  const std::pair<const char*, uint32_t> nums[] = {
      {"DMIN", m.dmin_mm}, {"DMAX", m.dmax_mm}, {"ARES", m.ares},    {"AMIN", m.amin},
      {"AMAX", m.amax},    {"AFRT", m.afrt},    {"SCAN", m.scan_rpm}};
  Geometry g{m.amin, m.amax, m.afrt, m.dmin_mm, 60000 / m.scan_rpm};
  for (const auto& [k, want] : nums) {
    const std::string v = value_of(pp, k);
    rep.expect(v == std::to_string(want), "PP", std::string(k) + " is " + std::to_string(want),
               std::string(k) + " \"" + v + "\"", pp.raw);
  }
  Reply ii = s.command("II", Body::kKeys);
  expect_status(rep, "II", "status 00", ii, {"00"});
  expect_keys(rep, "II", ii, {"MODL", "LASR", "SCSP", "MESM", "SBPS", "TIME", "STAT"});
  rep.expect(
      value_of(ii, "STAT") == m.stat, "II", "STAT is the model's healthy text",
      "STAT \"" + value_of(ii, "STAT") + "\", scip2.md for " + m.name + ": \"" + m.stat + "\"",
      ii.raw);
  rep.expect(value_of(ii, "LASR") == "OFF", "II", "LASR OFF after QT",
             "LASR \"" + value_of(ii, "LASR") + "\"", ii.raw);
  return g;
}

std::optional<uint32_t> tm1_time(const Reply& r) {
  if (r.status() != "00" || r.lines.size() != 3 || r.lines[2].size() != 5 ||
      !scipwire::line_checksum_ok(r.lines[2]))
    return std::nullopt;
  return scipwire::decode(std::string_view(r.lines[2]).substr(0, 4));
}

std::optional<uint32_t> adjust_checks(Session& s, Report& rep, const Geometry& g) {
  expect_status(rep, "TM", "TM1 outside adjust mode: 04", s.command("TM1", Body::kStatusOnly),
                {"04"});
  expect_status(rep, "TM", "TM2 outside adjust mode: 03", s.command("TM2", Body::kStatusOnly),
                {"03"});
  expect_status(rep, "TM", "TM0 enters adjust mode: 00", s.command("TM0", Body::kStatusOnly),
                {"00"});
  expect_status(rep, "TM", "TM0 in adjust mode: 02", s.command("TM0", Body::kStatusOnly), {"02"});
  Reply t1 = s.command("TM1", Body::kTime);
  const auto a = tm1_time(t1);
  rep.expect(a.has_value(), "TM", "TM1: 00 and a 4-character time line", "reply", t1.raw);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  Reply t2 = s.command("TM1", Body::kTime);
  const auto b = tm1_time(t2);
  if (a && b) {
    const uint32_t d = (*b - *a) & (kTimerModulo - 1);
    rep.expect(d >= 40 && d <= 1000, "TM", "the timer advances (two TM1 50 ms apart)",
               std::to_string(*a) + " then " + std::to_string(*b) + " ms", t2.raw);
  } else {
    rep.fail("TM", "the timer advances (two TM1 50 ms apart)", "no time in TM1", t2.raw);
  }
  expect_status(rep, "TM", "TM with a bad code: 01", s.command("TM3", Body::kStatusOnly), {"01"});
  Reply bm = s.command("BM", Body::kAny);
  rep.expect(bm.echo() == "BM" && !bm.status().empty() && bm.status() != "00", "TM",
             "adjust mode refuses BM", "status " + status_of(bm), bm.raw);
  Reply gd = s.command(fmt("GD%04u%04u%02u", g.amin, g.amax, 1), Body::kAny);
  rep.expect(!gd.status().empty() && gd.status() != "00", "TM", "adjust mode refuses GD",
             "status " + status_of(gd), gd.raw);
  expect_status(rep, "TM", "TM2 leaves adjust mode: 00", s.command("TM2", Body::kStatusOnly),
                {"00"});
  return b;
}

// Scan blocks of an MD/MS/ME stream until `n` arrived or a time-out.
std::vector<Reply> blocks(Session& s, size_t n, double timeout_each_s) {
  std::vector<Reply> out;
  for (size_t i = 0; i < n; ++i) {
    Reply r = s.next(timeout_each_s);
    if (r.raw.empty()) break;
    out.push_back(std::move(r));
  }
  return out;
}

void wrap_check(Session& s, Report& rep, const Geometry& g, std::optional<uint32_t> timer_ms,
                double window_s) {
  const std::string name = "time stamps wrap at 2^24 ms";
  if (!timer_ms) return rep.skip("timing", name, "the timer could not be read (TM1)");
  const uint32_t left_ms = kTimerModulo - *timer_ms;
  if (left_ms > window_s * 1000.0)
    return rep.skip("timing", name,
                    "timer at " + std::to_string(*timer_ms) + " ms: the wrap is " +
                        std::to_string(left_ms / 1000) + " s away, not observable in this run");
  const std::string cmd = fmt("MD%04u%04u%02u", g.afrt - 4, g.afrt + 4, 1) + "000";
  s.command(cmd, Body::kStatusOnly);
  const auto until = Clock::now() + std::chrono::milliseconds(left_ms + 4 * g.period_ms + 500);
  std::optional<uint32_t> prev;
  bool wrapped = false, steady = true;
  std::string bad;
  while (Clock::now() < until && !wrapped) {
    Reply b = s.next(1.0);
    const auto sc = scipwire::decode_scan(b, 3, false);
    if (!sc.error.empty()) {
      steady = false;
      bad = b.raw;
      break;
    }
    if (prev && sc.stamp_ms < *prev) {
      wrapped = true;
      const uint32_t d = (sc.stamp_ms + kTimerModulo - *prev) & (kTimerModulo - 1);
      if (d + 2 < g.period_ms || d > g.period_ms + 2) {
        steady = false;
        bad = b.raw;
      }
    }
    prev = sc.stamp_ms;
  }
  s.command("QT", Body::kAny, 1.0);
  s.drain(200 + g.period_ms);
  rep.expect(
      wrapped && steady, "timing", name,
      wrapped ? "the step across the wrap is not one scan period" : "no wrap seen in the stream",
      bad);
}

void error_checks(Session& s, Report& rep, const SpecModel& m, const Geometry& g,
                  uint32_t line_rate) {
  const auto gd = [&](const char* st, const char* en, const char* cl) {
    return std::string("GD") + st + en + cl;
  };
  char amin[8], amax[8], over[8];
  std::snprintf(amin, sizeof amin, "%04u", g.amin);
  std::snprintf(amax, sizeof amax, "%04u", g.amax);
  std::snprintf(over, sizeof over, "%04u", g.amax + 1);
  expect_status(rep, "GD", "laser off: 10", s.command(gd(amin, amax, "01"), Body::kStatusOnly),
                {"10"});
  expect_status(rep, "BM", "BM: 00", s.command("BM", Body::kStatusOnly), {"00"});
  expect_status(rep, "BM", "BM with the laser on: 02", s.command("BM", Body::kStatusOnly), {"02"});
  expect_status(rep, "GD", "start not numeric: 01",
                s.command(gd("00A4", amax, "01"), Body::kStatusOnly), {"01"});
  expect_status(rep, "GD", "end not numeric: 02",
                s.command(gd(amin, "07B5", "01"), Body::kStatusOnly), {"02"});
  expect_status(rep, "GD", "cluster not numeric: 03",
                s.command(gd(amin, amax, "0X"), Body::kStatusOnly), {"03"});
  expect_status(rep, "GD", "end out of range: 04",
                s.command(gd(amin, over, "01"), Body::kStatusOnly), {"04"});
  expect_status(rep, "GD", "end before start: 05",
                s.command(gd(amax, amin, "01"), Body::kStatusOnly), {"05"});
  expect_status(rep, "GD", "missing parameters: 0C/0F",
                s.command(std::string("GD") + amin, Body::kStatusOnly), {"0C", "0F"});
  expect_status(rep, "MD", "interval not numeric: 06",
                s.command(gd(amin, amax, "01").replace(0, 2, "MD") + "X01", Body::kStatusOnly),
                {"06"});
  expect_status(rep, "MD", "scan count not numeric: 07",
                s.command(gd(amin, amax, "01").replace(0, 2, "MD") + "0X1", Body::kStatusOnly),
                {"07"});
  expect_status(rep, "strings", "16-character string: 00, echoed",
                s.command("VV;ABCDEFGH.+_@ 123", Body::kKeys), {"00"});
  expect_status(rep, "strings", "17-character string: 0G",
                s.command("VV;ABCDEFGH.+_@ 1234", Body::kStatusOnly), {"0G"});
  expect_status(rep, "strings", "bad string character: 0H", s.command("VV;ab#c", Body::kStatusOnly),
                {"0H"});
  expect_status(rep, "commands", "undefined command: 0D/0E", s.command("ZZ", Body::kStatusOnly),
                {"0D", "0E"});

  // SS (RS-232 models; USB models answer 04). An invalid rate first: it changes nothing.
  Reply ss = s.command("SS123456", Body::kStatusOnly);
  if (m.usb || ss.status() == "04") {
    expect_status(rep, "SS", "USB model: 04 not supported", ss, {"04"});
    rep.skip("SS", "not numeric: 01", "SS not supported (USB model)");
    rep.skip("SS", "invalid rate: 02", "SS not supported (USB model)");
    rep.skip("SS", "the current rate: 03", "SS not supported (USB model)");
  } else {
    rep.skip("SS", "USB model: 04 not supported", "an RS-232 model");
    expect_status(rep, "SS", "invalid rate: 02", ss, {"02"});
    expect_status(rep, "SS", "not numeric: 01", s.command("SS12345A", Body::kStatusOnly), {"01"});
    char cur[16];
    std::snprintf(cur, sizeof cur, "SS%06u", line_rate);
    expect_status(rep, "SS", "the current rate: 03", s.command(cur, Body::kStatusOnly), {"03"});
  }
  // HS: optional (scip2.md: 03 incompatible).
  Reply hs = s.command("HS0", Body::kStatusOnly);
  if (hs.status() == "03" || hs.status() == "0D" || hs.status() == "0E") {
    rep.skip("HS", "HS0 at power-up setting: 02",
             "the sensor has no high-sensitivity mode (" + hs.status() + ")");
    rep.skip("HS", "bad parameter: 01", "the sensor has no high-sensitivity mode");
  } else {
    expect_status(rep, "HS", "HS0 at power-up setting: 02", hs, {"02"});
    expect_status(rep, "HS", "bad parameter: 01", s.command("HS2", Body::kStatusOnly), {"01"});
  }
  Reply cr = s.command("CR99", Body::kStatusOnly);
  if (cr.status() == "0D" || cr.status() == "0E") {
    rep.skip("CR", "CR99 (default speed) accepted", "the sensor has no CR command");
  } else {
    expect_status(rep, "CR", "CR99 (default speed) accepted", cr, {"00", "02"});
    Reply crx = s.command("CRxx", Body::kStatusOnly);
    rep.expect(!crx.status().empty() && crx.status() != "00", "CR",
               "CR with a non-numeric level refused", "status " + status_of(crx), crx.raw);
  }
  expect_status(rep, "RB", "first RB: 01 (must be sent twice)", s.command("RB", Body::kStatusOnly),
                {"01"});
}

void scan_checks(Session& s, Report& rep, const SpecModel& m, const Geometry& g,
                 const ScipSensorOptions& o) {
  const size_t n = g.amax - g.amin + 1;
  // A whole scan takes a while on a UART: wait for its bytes (payload, checksums, LFs).
  const double t_full = 1.0 + s.line_s(n * 6 * 66.0 / 64 + 100);
  Reply gd = s.command(fmt("GD%04u%04u%02u", g.amin, g.amax, 1), Body::kScan, t_full);
  expect_status(rep, "GD", "GD: 00", gd, {"00"});
  const auto gds = scipwire::decode_scan(gd, 3, false);
  const bool gd_ok = scan_ok(rep, "GD", "one 3-character value per step", gd, gds, n);
  std::this_thread::sleep_for(std::chrono::milliseconds(g.period_ms + 5));
  Reply gd2 = s.command(fmt("GD%04u%04u%02u", g.amin, g.amax, 1), Body::kScan, t_full);
  const auto gd2s = scipwire::decode_scan(gd2, 3, false);
  if (gd_ok && gd2s.error.empty()) {
    const uint32_t d = (gd2s.stamp_ms - gds.stamp_ms) & (kTimerModulo - 1);
    rep.expect(d > 0 && d < 10000, "timing", "GD time stamps advance",
               std::to_string(gds.stamp_ms) + " then " + std::to_string(gd2s.stamp_ms),
               gd2.raw.substr(0, 40));
  } else {
    rep.fail("timing", "GD time stamps advance", "GD did not decode", gd2.raw.substr(0, 200));
  }

  Reply gs = s.command(fmt("GS%04u%04u%02u", g.amin, g.amax, 1), Body::kScan, t_full);
  expect_status(rep, "GS", "GS: 00", gs, {"00"});
  const auto gss = scipwire::decode_scan(gs, 2, false);
  if (scan_ok(rep, "GS", "one 2-character value per step", gs, gss, n) && gd_ok) {
    const auto [f, both] = agreement(gds.values, gss.values, g.dmin, 4095, o.range_tolerance_mm);
    rep.expect(both > 0 && f >= o.consistent_fraction, "consistency", "GS agrees with GD",
               pct(f) + " of " + std::to_string(both) + " steps within " +
                   std::to_string(static_cast<int>(o.range_tolerance_mm)) + " mm");
  }
  Reply ge = s.command(fmt("GE%04u%04u%02u", g.amin, g.amax, 1), Body::kAny, t_full);
  if (!m.has_intensity && (ge.status() == "0D" || ge.status() == "0E")) {
    rep.skip("GE", "GE: 00", "the model has no intensity (GE " + ge.status() + ")");
  } else {
    s.framing(ge, fmt("GE%04u%04u%02u", g.amin, g.amax, 1), Body::kScan);
    expect_status(rep, "GE", "GE: 00", ge, {"00"});
    const auto ges = scipwire::decode_scan(ge, 3, true);
    if (scan_ok(rep, "GE", "a 3-character range and intensity per step", ge, ges, n) && gd_ok) {
      const auto [f, both] =
          agreement(gds.values, ges.values, g.dmin, 1u << 18, o.range_tolerance_mm);
      rep.expect(both > 0 && f >= o.consistent_fraction, "consistency", "GE ranges agree with GD",
                 pct(f) + " of " + std::to_string(both) + " steps within tolerance");
    }
  }
  // Cluster semantics: each group of c steps reports its smallest valid value.
  const unsigned c = 4;
  Reply gc = s.command(fmt("GD%04u%04u%02u", g.amin, g.amax, c), Body::kScan, t_full);
  const auto gcs = scipwire::decode_scan(gc, 3, false);
  if (scan_ok(rep, "cluster", "cluster 4: one value per group of 4 steps", gc, gcs,
              (n + c - 1) / c) &&
      gd_ok) {
    size_t groups = 0, agree = 0, nearer_min = 0, spread = 0;
    for (size_t k = 0; k < gcs.values.size(); ++k) {
      uint32_t lo = UINT32_MAX, hi = 0;
      for (size_t i = k * c; i < std::min(n, (k + 1) * c); ++i) {
        const uint32_t v = gds.values[i];
        if (v < g.dmin) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      if (lo == UINT32_MAX || gcs.values[k] < g.dmin) continue;
      ++groups;
      agree += std::abs(static_cast<double>(gcs.values[k]) - lo) <= o.range_tolerance_mm;
      if (hi - lo > 4 * o.range_tolerance_mm) {  // groups where min and max can be told apart
        ++spread;
        nearer_min += std::abs(static_cast<double>(gcs.values[k]) - lo) <
                      std::abs(static_cast<double>(gcs.values[k]) - hi);
      }
    }
    const double f = groups ? static_cast<double>(agree) / groups : 0.0;
    rep.expect(groups > 0 && f >= o.consistent_fraction && nearer_min == spread, "cluster",
               "a group reports its smallest valid value",
               pct(f) + " of " + std::to_string(groups) + " groups at the group's minimum; " +
                   std::to_string(nearer_min) + " of " + std::to_string(spread) +
                   " wide groups nearer the minimum than the maximum",
               gc.raw.substr(0, 200));
  }
}

void md_checks(Session& s, Report& rep, const SpecModel& m, const Geometry& g) {
  s.command("QT", Body::kStatusOnly);
  const unsigned lo = g.afrt - 8, hi = g.afrt + 8;
  const double wait_s = 4.0 * g.period_ms / 1000.0 + 0.3;
  // MD, interval 0, 3 scans.
  const std::string md = fmt("MD%04u%04u%02u", lo, hi, 1) + "003";
  Reply first = s.command(md, Body::kStatusOnly);
  expect_status(rep, "MD", "MD: 00 at once", first, {"00"});
  std::vector<Reply> bs = blocks(s, 3, wait_s);
  std::vector<Clock::time_point> arrivals;
  bool counts = bs.size() == 3, status99 = true, data = true;
  std::vector<uint32_t> stamps;
  std::string bad_count, bad_status, bad_data;
  for (size_t i = 0; i < bs.size(); ++i) {
    const std::string want = md.substr(0, md.size() - 2) + "0" + std::to_string(2 - i);
    s.framing(bs[i], want, Body::kScan);
    if (bs[i].echo() != want) {
      counts = false;
      bad_count = bs[i].raw;
    }
    if (bs[i].lines.size() < 2 || bs[i].lines[1] != "99b") {
      status99 = false;
      bad_status = bs[i].raw;
    }
    const auto sc = scipwire::decode_scan(bs[i], 3, false);
    if (!sc.error.empty() || sc.values.size() != hi - lo + 1) {
      data = false;
      bad_data = bs[i].raw;
    }
    stamps.push_back(sc.stamp_ms);
  }
  rep.expect(counts, "MD", "remaining counts 02, 01, 00 in the echoes",
             std::to_string(bs.size()) + " blocks; echo with a wrong count", bad_count);
  rep.expect(status99 && !bs.empty(), "MD", "each scan block has status 99b", "status line",
             bad_status);
  rep.expect(data && !bs.empty(), "MD", "each block has one value per step", "block", bad_data);
  bool steady = stamps.size() == 3;
  std::string diffs;
  for (size_t i = 1; i < stamps.size(); ++i) {
    const uint32_t d = (stamps[i] - stamps[i - 1]) & (kTimerModulo - 1);
    diffs += (diffs.empty() ? "" : ", ") + std::to_string(d);
    steady = steady && d + 1 >= g.period_ms && d <= g.period_ms + 1;
  }
  rep.expect(steady, "timing",
             "scan period " + std::to_string(g.period_ms) + " ms (MD stamps, interval 0)",
             "stamp steps " + diffs + " ms");
  Reply after = s.next(2.0 * g.period_ms / 1000.0 + 0.05);
  rep.expect(after.raw.empty(), "MD", "the stream ends after the last scan",
             "more bytes after the 00 block", after.raw);
  Reply off = s.command(fmt("GD%04u%04u%02u", lo, hi, 1), Body::kStatusOnly);
  expect_status(rep, "MD", "the laser is off after MD's last scan (GD: 10)", off, {"10"});

  // Interval 1: a scan every second period.
  const std::string md1 = fmt("MD%04u%04u%02u", lo, hi, 1) + "102";
  s.command(md1, Body::kStatusOnly);
  bs = blocks(s, 2, 2 * wait_s);
  if (bs.size() == 2) {
    const auto a = scipwire::decode_scan(bs[0], 3, false),
               b = scipwire::decode_scan(bs[1], 3, false);
    const uint32_t d = (b.stamp_ms - a.stamp_ms) & (kTimerModulo - 1);
    rep.expect(
        a.error.empty() && b.error.empty() && d + 1 >= 2 * g.period_ms && d <= 2 * g.period_ms + 1,
        "MD", "interval 1: a scan every 2 periods", "stamp step " + std::to_string(d) + " ms",
        bs[1].raw.substr(0, 40));
  } else {
    rep.fail("MD", "interval 1: a scan every 2 periods",
             std::to_string(bs.size()) + " of 2 blocks arrived");
  }
  s.drain(50);

  // Unlimited (scans 00): the count stays 00; QT stops it.
  const std::string md0 = fmt("MD%04u%04u%02u", lo, hi, 1) + "000";
  s.command(md0, Body::kStatusOnly);
  bs = blocks(s, 4, wait_s);
  const auto t_first = Clock::now();
  bool zeros = bs.size() == 4;
  std::string bad;
  for (const auto& b : bs)
    if (b.echo() != md0) {
      zeros = false;
      bad = b.raw;
    }
  rep.expect(zeros, "MD", "unlimited scans: the count stays 00",
             std::to_string(bs.size()) + " blocks", bad);
  (void)t_first;
  // QT while streaming: its reply comes after at most a block in flight.
  s.next(0.0);
  Reply qt = s.command("QT", Body::kAny, 1.0);
  for (int i = 0; i < 3 && qt.echo() != "QT" && !qt.raw.empty(); ++i) qt = s.next(0.5);
  rep.expect(qt.echo() == "QT" && qt.status() == "00", "MD", "QT stops the stream", "reply",
             qt.raw);
  s.drain(2 * g.period_ms);

  // MS: 2-character values.
  const std::string ms = fmt("MS%04u%04u%02u", lo, hi, 1) + "001";
  Reply ms0 = s.command(ms, Body::kStatusOnly);
  bs = blocks(s, 1, wait_s);
  rep.expect(ms0.status() == "00" && bs.size() == 1 && bs[0].lines.size() >= 2 &&
                 bs[0].lines[1] == "99b" &&
                 scipwire::decode_scan(bs[0], 2, false).values.size() == hi - lo + 1,
             "MS", "MS: 00, then one block of 2-character values", "reply",
             bs.empty() ? ms0.raw : bs[0].raw);
  if (!bs.empty()) s.framing(bs[0], ms.substr(0, ms.size() - 2) + "00", Body::kScan);
  s.drain(50);
  // ME (intensity models).
  const std::string me = fmt("ME%04u%04u%02u", lo, hi, 1) + "001";
  Reply me0 = s.command(me, Body::kAny);
  if (!m.has_intensity && (me0.status() == "0D" || me0.status() == "0E")) {
    rep.skip("ME", "ME: 00, then one block of ranges and intensities",
             "the model has no intensity (ME " + me0.status() + ")");
  } else {
    s.framing(me0, me, Body::kStatusOnly);
    bs = blocks(s, 1, wait_s);
    rep.expect(me0.status() == "00" && bs.size() == 1 && bs[0].lines.size() >= 2 &&
                   bs[0].lines[1] == "99b" &&
                   scipwire::decode_scan(bs[0], 3, true).values.size() == hi - lo + 1,
               "ME", "ME: 00, then one block of ranges and intensities", "reply",
               bs.empty() ? me0.raw : bs[0].raw);
    if (!bs.empty()) s.framing(bs[0], me.substr(0, me.size() - 2) + "00", Body::kScan);
  }
  s.drain(50);
}

void reset_checks(Session& s, Report& rep, const Geometry& g) {
  expect_status(rep, "BM", "BM before RS: 00", s.command("BM", Body::kStatusOnly), {"00"});
  expect_status(rep, "RS", "RS: 00", s.command("RS", Body::kStatusOnly), {"00"});
  expect_status(rep, "RS", "RS turns the laser off (GD: 10)",
                s.command(fmt("GD%04u%04u%02u", g.afrt, g.afrt + 4, 1), Body::kStatusOnly), {"10"});
  expect_status(rep, "QT", "QT: 00", s.command("QT", Body::kStatusOnly), {"00"});
}

}  // namespace

const SpecModel* spec_model(const std::string& name) {
  if (name == kUtm.name) return &kUtm;
  if (name == kUrg.name) return &kUrg;
  return nullptr;
}

Report run_scip_sensor_suite(TtyClient& tty, const ScipSensorOptions& o) {
  const SpecModel* m = spec_model(o.model);
  if (!m) throw std::invalid_argument("unknown model " + o.model);
  Report rep("scip-sensor");
  Session s(tty, rep, o);
  const uint32_t rate = o.bit_rate ? o.bit_rate : (m->usb ? 115200 : m->default_bit_rate);
  s.set_rate(rate);
  if (!connect(s, rep, *m)) {
    s.finish();
    return rep;
  }
  const Geometry g = info_checks(s, rep, *m);
  const auto timer = adjust_checks(s, rep, g);
  wrap_check(s, rep, g, timer, o.wrap_window_s);
  error_checks(s, rep, *m, g, rate);
  scan_checks(s, rep, *m, g, o);
  md_checks(s, rep, *m, g);
  reset_checks(s, rep, g);
  s.finish();
  return rep;
}

}  // namespace rig::conform
