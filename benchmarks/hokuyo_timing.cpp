// The Hokuyo twin's timing as a client sees it, against the twin's own clock: `benchrig
// hokuyo --world fixtures/worlds/room.yaml` started as a process on a pty (wall clock: its
// simulated time is wall time since it started), an MD stream read for a few seconds.
// Prints, per model:
// - the time stamps' step (every one should be the scan period: 25 ms UTM, 100 ms URG);
// - the blocks' arrival period at the client (mean, and the spread p1..p99 and worst);
// - the twin's timer against the client's clock: the drift of (arrival - stamp) over the
//   run, in ppm, and its jitter (p99 - p1 of the residual);
// - the first MD block after 00P, repeated: its scan's step 0 (its stamp) minus the 00P's
//   sending (its arrival less its line time) on the twin's clock, which must fall in
//   (0, period] ("one scan after 00P"), and the wait from then to that block's last byte.
// A measurement, not a test: it asserts nothing (docs/performance.md reports the figures).
//   hokuyo_timing BENCHRIG [SECONDS]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "rig/conform/scip_wire.h"
#include "rig/conform/tty_client.h"
#include "rig/sim/child_process.h"

namespace {

namespace sw = rig::conform::scipwire;
using rig::conform::Clock;
using rig::conform::TtyClient;

constexpr int kFirstBlockRepeats = 20;
constexpr uint32_t kStampWrap = 1u << 24;  // 24-bit ms timer

double ms_since(Clock::time_point t0, Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(t - t0).count();
}

double pct(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t i = static_cast<size_t>(std::lround(p / 100.0 * static_cast<double>(v.size() - 1)));
  return v[i];
}

// Reads complete replies (up to their empty line), each with the time its end arrived.
struct Reader {
  TtyClient& c;
  std::string buf;
  bool next(sw::Reply& out, Clock::time_point& at, Clock::time_point deadline) {
    for (;;) {
      const size_t end = buf.find("\n\n");
      if (end != std::string::npos) {
        out = sw::split_reply(buf.substr(0, end + 2), true);
        buf.erase(0, end + 2);
        return true;
      }
      const size_t before = buf.size();
      c.read_until(buf, deadline, [&](const std::string& b) { return b.size() > before; });
      at = Clock::now();
      if (buf.size() == before) return false;
    }
  }
};

struct Model {
  const char* name;
  uint32_t bit_rate;
  const char* md;  // a cluster small enough for every scan to fit the line
  double period_ms;
};

void measure(const std::string& benchrig, const Model& m, double seconds) {
  const std::string link = (std::filesystem::temp_directory_path() /
                            ("hokuyo_timing_" + std::to_string(::getpid()))).string();
  rig::sim::ChildProcess proc;
  proc.start({benchrig, "hokuyo", "--model", m.name, "--scip20", "--world",
              std::string(ICAM_SOURCE_DIR) + "/fixtures/worlds/room.yaml", "--link", link},
             {});
  for (int i = 0; i < 200 && !std::filesystem::exists(link); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  TtyClient c(link, m.bit_rate);
  c.write_all("\nQT\n");
  c.drain(200);
  Reader r{c, {}};
  const Clock::time_point t0 = Clock::now();
  // The scan completes at step AMAX, AMAX/ARES of a turn after its step 0 (the stamp).
  c.write_all("PP\n");
  sw::Reply pp;
  Clock::time_point pp_at;
  int ares = 0, amax = 0;
  while (r.next(pp, pp_at, Clock::now() + std::chrono::seconds(2))) {
    if (pp.echo() != "PP") continue;
    for (const auto& l : pp.lines)
      if (auto k = sw::key_line(l)) {
        if (k->key == "ARES") ares = std::stoi(k->value);
        if (k->key == "AMAX") amax = std::stoi(k->value);
      }
    break;
  }
  const double amax_ms = m.period_ms * amax / ares;
  // step 0 of a block's scan on the client's clock: its end less the turn to AMAX and the
  // block's own time on the line (10 bits a byte).
  auto step0_client_ms = [&](const sw::Reply& b, Clock::time_point end) {
    return ms_since(t0, end) - amax_ms - static_cast<double>(b.raw.size()) * 10.0 * 1000.0 / m.bit_rate;
  };

  // The stream.
  c.write_all(std::string(m.md) + "\n");
  std::vector<double> arrival_ms, stamp_ms, step0_ms;
  sw::Reply rep;
  Clock::time_point at;
  const auto stop = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  uint32_t first_stamp = 0;
  while (Clock::now() < stop && r.next(rep, at, stop)) {
    if (rep.status() != "99") continue;
    const sw::Scan s = sw::decode_scan(rep, 3, false);
    if (!s.error.empty()) continue;
    if (stamp_ms.empty()) first_stamp = s.stamp_ms;
    arrival_ms.push_back(ms_since(t0, at));
    step0_ms.push_back(step0_client_ms(rep, at));
    stamp_ms.push_back(static_cast<double>((s.stamp_ms - first_stamp) % kStampWrap));
  }
  c.write_all("QT\n");
  c.drain(200);
  std::vector<double> stamp_step, arrival_step, offset;
  for (size_t i = 1; i < stamp_ms.size(); ++i) {
    stamp_step.push_back(stamp_ms[i] - stamp_ms[i - 1]);
    arrival_step.push_back(arrival_ms[i] - arrival_ms[i - 1]);
  }
  // The twin's timer against the client's clock: a line fit of arrival on stamp.
  const size_t n = stamp_ms.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i) {
    sx += stamp_ms[i];
    sy += arrival_ms[i];
    sxx += stamp_ms[i] * stamp_ms[i];
    sxy += stamp_ms[i] * arrival_ms[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double icpt = (sy - slope * sx) / n;
  for (size_t i = 0; i < n; ++i) offset.push_back(arrival_ms[i] - (icpt + slope * stamp_ms[i]));
  // Timer to client clock: step 0 (as the client infers it) less the stamp, at its least
  // (the block the pty and the client's reading delayed least).
  double min_lag = 1e300;
  for (size_t i = 0; i < n; ++i) min_lag = std::min(min_lag, step0_ms[i] - stamp_ms[i]);

  std::printf("%s MD %s at %u bit/s, %.1f s: %zu blocks\n", m.name, m.md, m.bit_rate, seconds, n);
  std::printf("  stamp step: min %.0f / max %.0f ms (period %.0f ms)\n",
              *std::min_element(stamp_step.begin(), stamp_step.end()),
              *std::max_element(stamp_step.begin(), stamp_step.end()), m.period_ms);
  double mean = 0;
  for (double d : arrival_step) mean += d;
  mean /= static_cast<double>(arrival_step.size());
  std::printf("  arrival period: mean %.3f ms, p1 %.2f / p50 %.2f / p99 %.2f, min %.2f / max %.2f ms\n",
              mean, pct(arrival_step, 1), pct(arrival_step, 50), pct(arrival_step, 99),
              pct(arrival_step, 0), pct(arrival_step, 100));
  std::printf("  timer vs client clock: drift %+.0f ppm, residual p1 %.2f / p99 %.2f ms (jitter %.2f ms)\n",
              (slope - 1.0) * 1e6, pct(offset, 1), pct(offset, 99), pct(offset, 99) - pct(offset, 1));

  // First block after 00P, repeated from quiet.
  std::vector<double> phase_ms, wait_ms;
  for (int k = 0; k < kFirstBlockRepeats; ++k) {
    // Start at a varying phase of the scan.
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int>(m.period_ms * 1000 * k / kFirstBlockRepeats) + 3000));
    c.write_all(std::string(m.md).substr(0, std::string(m.md).size() - 2) + "01\n");  // one scan
    Clock::time_point at_ack{}, at_block{};
    uint32_t stamp = 0;
    bool got_ack = false, got_block = false;
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    while (!(got_ack && got_block) && r.next(rep, at, deadline)) {
      if (rep.status() == "00") {
        got_ack = true;
        // When the twin acted on the command: the 00P's end less its own line time.
        at_ack = at - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                          static_cast<double>(rep.raw.size()) * 10.0 / m.bit_rate));
      } else if (rep.status() == "99") {
        const sw::Scan s = sw::decode_scan(rep, 3, false);
        if (s.error.empty()) {
          got_block = true;
          at_block = at;
          stamp = s.stamp_ms;
        }
      }
    }
    if (!(got_ack && got_block)) continue;
    const double ack_on_timer = ms_since(t0, at_ack) - min_lag;  // 00P sent, timer ms
    (void)at_block;
    const double stamp_rel = static_cast<double>((stamp - first_stamp) % kStampWrap);
    phase_ms.push_back(stamp_rel - ack_on_timer);
    wait_ms.push_back(ms_since(at_ack, at_block));
  }
  std::printf("  first block: its scan's step 0 after the 00P was sent (twin's clock): min %.1f / max %.1f ms "
              "(the first scan to start after the command: within one period, %.0f ms)\n"
              "  00P sent to the first block's last byte: min %.1f / p50 %.1f / max %.1f ms "
              "(turn to AMAX %.2f ms + its line time; %zu starts)\n",
              pct(phase_ms, 0), pct(phase_ms, 100), m.period_ms, pct(wait_ms, 0), pct(wait_ms, 50),
              pct(wait_ms, 100), amax_ms, wait_ms.size());
  proc.stop();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: hokuyo_timing BENCHRIG [SECONDS]\n");
    return 2;
  }
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
  // Cluster 20 (55 values) fits a 25 ms scan at 115200; the URG's at 19200 fits 100 ms.
  measure(argv[1], {"utm-30lx", 115200, "MD0000108020000", 25.0}, seconds);
  measure(argv[1], {"urg-04lx", 19200, "MD0044072520000", 100.0}, seconds);
  return 0;
}
