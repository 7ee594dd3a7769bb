// icam-host: both ICAM boards as one Linux process, over ttys (ptys from the rig, or real
// serial ports). Lockstep when the rig starts it (--lockstep FD: the rig owns simulated time),
// wall clock when started by hand.
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "protocol/lockstep/receiver.h"
#include "target/apps/nav_board.h"
#include "target/apps/slam_board.h"
#include "target/ports/host/fd_uart.h"
#include "target/ports/host/memory_uart.h"
#include "target/ports/host/param_overrides.h"
#include "target/ports/host/settable_clock.h"
#include "target/ports/host/tty.h"
#include "target/ports/host/udp_socket.h"

namespace {

using icam::host::FdUart;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitFault = 3;
constexpr int kLockstepWaitMs = 10000;  // ms: the rig's bytes must arrive within this
constexpr int kMaxParams = 64;          // --param options kept (the tables hold about 35 names)
constexpr int kClockPollMs = 200;       // ms: one sleep waiting for the rig on a non-blocking clock fd
constexpr int kPortPollMs = 50;         // ms: one sleep waiting for the rig's bytes on the ports

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

const char kUsage[] =
    "usage: icam-host --laser DEV --vehicle DEV --telemetry DEV [options]\n"
    "\n"
    "Runs the SLAM board and the navigation board of the ICAM on this machine. Each DEV is a\n"
    "tty: a pty the rig created (benchrig run --target pty prints them) or a real serial port.\n"
    "\n"
    "options:\n"
    "  --laser DEV           the Hokuyo (SCIP 2.0), SLAM board\n"
    "  --vehicle DEV         the AR100B quad link, nav board\n"
    "  --telemetry DEV       the WLAN module's serial bridge to the ground station, SLAM board;\n"
    "                        or udp:[HOST:]PORT to send it as UDP datagrams to the ground station\n"
    "                        (HOST 127.0.0.1 unless given; numeric addresses only)\n"
    "  --board both|slam|nav run one board only (default both; the board link is in-process)\n"
    "  --boardlink DEV       the board link tty when running one board\n"
    "  --laser-baud N        bit rate of the laser tty (default 115200); an RS-232 laser found\n"
    "                        at another rate is searched for and moved to it with SS\n"
    "  --vehicle-baud N      bit rate of the quad link (default 57600)\n"
    "  --telemetry-baud N    bit rate of the telemetry link (default 115200)\n"
    "  --boardlink-baud N    bit rate of the board link (default 115200)\n"
    "  --model M             expected laser: utm-30lx (default) or urg-04lx\n"
    "  --altitude-m X        cruise altitude (default 1.0)\n"
    "  --wall-distance-m X   distance kept to the left wall (default 1.75)\n"
    "  --speed-mps X         speed along the wall (default 0.3)\n"
    "  --return-radius-m X   the loop is closed within this of the start (default 1.0)\n"
    "  --mission-time-s X    end the mission after this flight time (default: at loop closure)\n"
    "  --param NAME=VALUE    set a SLAM board parameter (repeatable): slam.* and heading.* fields by\n"
    "                        name, angles as *_deg, prediction 0|1, heading.track_rotation 0|1,\n"
    "                        initial_yaw_deg (the known\n"
    "                        start heading), laser.start_step|end_step|cluster; benchrig replay --through-wire passes its\n"
    "                        real-log parameters this way\n"
    "  --lockstep FD         run in lockstep with the rig over the inherited fd FD\n"
    "                        (protocol/lockstep/README.md); otherwise wall clock\n"
    "  --help                this text\n"
    "\n"
    "exit codes: 0 finished (rig said quit, or SIGINT/SIGTERM), 2 bad usage, 3 a port failed\n";

struct Options {
  const char* laser = nullptr;
  const char* vehicle = nullptr;
  const char* telemetry = nullptr;
  const char* boardlink = nullptr;
  const char* board = "both";
  uint32_t laser_baud = 115200, vehicle_baud = 57600, telemetry_baud = 115200, boardlink_baud = 115200;
  icam::drivers::ScipModel model = icam::drivers::ScipModel::kUtm30lx;
  int lockstep_fd = -1;
  float altitude_m = -1.0f, wall_distance_m = -1.0f, speed_mps = -1.0f, return_radius_m = -1.0f;
  float mission_time_s = -1.0f;
  const char* params[kMaxParams] = {};
  int param_count = 0;
};

bool parse_metres(const char* s, float lo, float hi, float* out) {
  char* end = nullptr;
  errno = 0;
  const float v = strtof(s, &end);
  if (errno != 0 || end == s || *end != '\0' || !(v >= lo && v <= hi)) return false;
  *out = v;
  return true;
}

bool parse_u32(const char* s, uint32_t* out) {
  char* end = nullptr;
  errno = 0;
  const unsigned long v = strtoul(s, &end, 10);
  if (errno != 0 || end == s || *end != '\0' || v > 0xFFFFFFFFul) return false;
  *out = static_cast<uint32_t>(v);
  return true;
}

int usage_error(const char* what, const char* value) {
  fprintf(stderr, "icam-host: %s%s%s\n(see icam-host --help)\n", what, value ? ": " : "", value ? value : "");
  return kExitUsage;
}

int parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(kUsage, stdout);
      exit(kExitOk);
    }
    if (i + 1 >= argc) return usage_error("option needs a value", a);
    const char* v = argv[++i];
    uint32_t n = 0;
    if (strcmp(a, "--laser") == 0) o->laser = v;
    else if (strcmp(a, "--vehicle") == 0) o->vehicle = v;
    else if (strcmp(a, "--telemetry") == 0) o->telemetry = v;
    else if (strcmp(a, "--boardlink") == 0) o->boardlink = v;
    else if (strcmp(a, "--board") == 0) {
      if (strcmp(v, "both") != 0 && strcmp(v, "slam") != 0 && strcmp(v, "nav") != 0)
        return usage_error("--board must be both, slam or nav, not", v);
      o->board = v;
    } else if (strcmp(a, "--model") == 0) {
      if (strcmp(v, "utm-30lx") == 0) o->model = icam::drivers::ScipModel::kUtm30lx;
      else if (strcmp(v, "urg-04lx") == 0) o->model = icam::drivers::ScipModel::kUrg04lx;
      else return usage_error("--model must be utm-30lx or urg-04lx, not", v);
    } else if (strcmp(a, "--altitude-m") == 0) {
      if (!parse_metres(v, 0.3f, 3.0f, &o->altitude_m)) return usage_error("--altitude-m must be 0.3..3, not", v);
    } else if (strcmp(a, "--wall-distance-m") == 0) {
      if (!parse_metres(v, 0.8f, 3.0f, &o->wall_distance_m)) return usage_error("--wall-distance-m must be 0.8..3, not", v);
    } else if (strcmp(a, "--speed-mps") == 0) {
      if (!parse_metres(v, 0.05f, 1.0f, &o->speed_mps)) return usage_error("--speed-mps must be 0.05..1, not", v);
    } else if (strcmp(a, "--return-radius-m") == 0) {
      if (!parse_metres(v, 0.2f, 5.0f, &o->return_radius_m)) return usage_error("--return-radius-m must be 0.2..5, not", v);
    } else if (strcmp(a, "--mission-time-s") == 0) {
      if (!parse_metres(v, 1.0f, 36000.0f, &o->mission_time_s)) return usage_error("--mission-time-s must be 1..36000, not", v);
    } else if (strcmp(a, "--param") == 0) {
      if (o->param_count >= kMaxParams) return usage_error("too many --param options", v);
      icam::apps::SlamBoardParams probe;
      const icam::host::ParamError e = icam::host::apply_param(v, &probe);
      if (e != icam::host::ParamError::kNone) {
        fprintf(stderr, "icam-host: --param %s: %s\n", v, icam::host::describe(e));
        return kExitUsage;
      }
      o->params[o->param_count++] = v;
    } else if (strcmp(a, "--lockstep") == 0) {
      if (!parse_u32(v, &n) || n > 65535) return usage_error("--lockstep needs a file descriptor number, not", v);
      o->lockstep_fd = static_cast<int>(n);
    } else if (strcmp(a, "--laser-baud") == 0 || strcmp(a, "--vehicle-baud") == 0 ||
               strcmp(a, "--telemetry-baud") == 0 || strcmp(a, "--boardlink-baud") == 0) {
      if (!parse_u32(v, &n) || n == 0) return usage_error("bit rate must be a positive number, not", v);
      if (a[2] == 'l') o->laser_baud = n;
      else if (a[2] == 'v') o->vehicle_baud = n;
      else if (a[2] == 't') o->telemetry_baud = n;
      else o->boardlink_baud = n;
    } else {
      return usage_error("unknown option", a);
    }
  }
  const bool slam = strcmp(o->board, "nav") != 0;
  const bool nav = strcmp(o->board, "slam") != 0;
  if (slam && (o->laser == nullptr || o->telemetry == nullptr)) return usage_error("the SLAM board needs --laser and --telemetry", nullptr);
  if (nav && o->vehicle == nullptr) return usage_error("the nav board needs --vehicle", nullptr);
  // Only the telemetry goes over a WLAN module; the laser, the quad link and the board link are UARTs.
  const char* const uart_only[] = {o->laser, o->vehicle, o->boardlink};
  for (const char* path : uart_only)
    if (icam::host::is_udp_path(path)) return usage_error("only --telemetry may be udp:HOST:PORT, not", path);
  if (o->lockstep_fd >= 0 && icam::host::is_udp_path(o->telemetry))
    return usage_error("--lockstep needs a tty for --telemetry (the rig counts its bytes), not", o->telemetry);
  if (!(slam && nav) && o->boardlink == nullptr) return usage_error("one board alone needs --boardlink", nullptr);
  if (o->lockstep_fd >= 0 && !(slam && nav)) return usage_error("--lockstep runs both boards only", nullptr);
  return -1;
}

bool open_port(FdUart* uart, const char* path, uint32_t baud, const char* what) {
  // The WLAN module's UART is still paced at baud (FdUart); only its far side is UDP.
  const bool udp = icam::host::is_udp_path(path);
  const int fd = udp ? icam::host::open_udp(path) : icam::host::open_tty(path, baud);
  if (fd < 0) {
    fprintf(stderr, "icam-host: cannot open %s port %s at %u bit/s: %s\n", what, path, baud, strerror(errno));
    return false;
  }
  icam::host::FdUartParams p;
  p.bit_rate = baud;
  uart->attach(fd, p);
  uart->set_path(path);
  return true;
}

uint64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

// The process's state lives in static storage: no heap, as on a board.
FdUart g_laser, g_vehicle, g_telemetry, g_boardlink;
icam::host::MemoryPipe g_slam_to_nav, g_nav_to_slam;
icam::host::MemoryUart g_slam_side(g_nav_to_slam, g_slam_to_nav);
icam::host::MemoryUart g_nav_side(g_slam_to_nav, g_nav_to_slam);
icam::host::SettableClock g_clock;

// --- lockstep ---------------------------------------------------------------------------

class LockstepPeer final : public icam::lockstep::Handler {
 public:
  explicit LockstepPeer(int fd) : fd_(fd), rx_(*this), tx_(icam::lockstep::make_encoder(icam::lockstep::kSourceFirmware)) {}

  // Blocks until a message arrives; false on EOF/error.
  bool next() {
    got_ = false;
    uint8_t buf[256];
    // The clock channel is blocking: one read per message sleeps until the rig's RunUntil
    // (a poll then a read would be two system calls per tick). A signal interrupts it
    // (EINTR: the handlers are installed without SA_RESTART) so g_stop is seen.
    while (!got_) {
      if (g_stop) return false;
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n > 0) {
        rx_.push(icam::ByteView(buf, static_cast<size_t>(n)));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        // A non-blocking fd after all (inherited so): sleep in poll instead.
        pollfd p{fd_, POLLIN, 0};
        ::poll(&p, 1, kClockPollMs);
        continue;
      }
      return false;
    }
    return true;
  }
  template <typename M>
  bool send(const M& m) {
    uint8_t frame[icam::framing::kMaxFrame];
    const size_t n = tx_.encode(m, frame, sizeof frame);
    size_t off = 0;
    while (off < n) {
      const ssize_t w = ::write(fd_, frame + off, n - off);
      if (w > 0) off += static_cast<size_t>(w);
      else if (w < 0 && errno == EINTR) continue;
      else if (w < 0 && errno == EAGAIN) { pollfd p{fd_, POLLOUT, 0}; ::poll(&p, 1, 200); }
      else return false;
    }
    return true;
  }

  void on_hello(const icam::lockstep::Hello& m) override { hello = m; got_ = true; kind = Kind::kHello; }
  void on_run_until(const icam::lockstep::RunUntil& m) override { run = m; got_ = true; kind = Kind::kRun; }
  void on_quit(const icam::lockstep::Quit& m) override { quit = m; got_ = true; kind = Kind::kQuit; }

  enum class Kind { kHello, kRun, kQuit } kind = Kind::kQuit;
  icam::lockstep::Hello hello;
  icam::lockstep::RunUntil run;
  icam::lockstep::Quit quit;

 private:
  int fd_;
  icam::lockstep::Receiver rx_;
  icam::framing::Encoder tx_;
  bool got_ = false;
};

FdUart* port_of(icam::lockstep::PortKind k) {
  switch (k) {
    case icam::lockstep::PortKind::kLaser: return &g_laser;
    case icam::lockstep::PortKind::kVehicle: return &g_vehicle;
    case icam::lockstep::PortKind::kTelemetry: return &g_telemetry;
    case icam::lockstep::PortKind::kBoardLink: return &g_boardlink;
  }
  return nullptr;
}

int run_lockstep(int fd, icam::apps::SlamBoard& slam, icam::apps::NavBoard& nav) {
  LockstepPeer peer(fd);
  if (!peer.next() || peer.kind != LockstepPeer::Kind::kHello) {
    fprintf(stderr, "icam-host: lockstep: expected Hello from the rig\n");
    return kExitFault;
  }
  FdUart* ports[icam::lockstep::kMaxPorts] = {};
  const uint8_t port_count = peer.hello.port_count;
  for (uint8_t i = 0; i < port_count; ++i) {
    ports[i] = port_of(peer.hello.ports[i]);
    if (ports[i] == nullptr || ports[i]->fd() < 0) {
      fprintf(stderr, "icam-host: lockstep: the rig lists a port this process does not have\n");
      return kExitFault;
    }
  }
  icam::lockstep::Hello mine = peer.hello;
  mine.role = icam::lockstep::Role::kFirmware;
  if (!peer.send(mine)) return kExitFault;
  g_clock.set_us(peer.hello.start_t_us);

  for (;;) {
    if (!peer.next()) {
      if (g_stop) return kExitOk;
      fprintf(stderr, "icam-host: lockstep: the rig closed the clock channel\n");
      return kExitFault;
    }
    if (peer.kind == LockstepPeer::Kind::kQuit) return kExitOk;
    if (peer.kind != LockstepPeer::Kind::kRun) continue;
    const icam::lockstep::RunUntil& run = peer.run;
    // Wait until every byte the rig wrote up to t has arrived (ptys deliver asynchronously).
    // One poll over the ports says which have bytes or hung up; only those are read, and
    // each only up to the rig's count (no read to find it empty): a quiet tick costs this
    // one poll instead of a read and a poll per port.
    const uint64_t wait_start = monotonic_us();
    int poll_ms = 0;
    for (;;) {
      pollfd fds[icam::lockstep::kMaxPorts];
      for (uint8_t i = 0; i < port_count; ++i) fds[i] = {ports[i]->fd(), POLLIN, 0};
      ::poll(fds, port_count, poll_ms);
      bool caught_up = true;
      for (uint8_t i = 0; i < port_count && i < run.written.count; ++i) {
        FdUart& port = *ports[i];
        if (port.fd() < 0) {
          // A hang-up is a pulled cable: the rig counts no bytes to a port it has closed, and
          // plugs a new pty in behind the same path; open it again as soon as it is there.
          if (port.hung_up() && port.try_reopen()) port.pump_rx();
        } else if ((fds[i].revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
          if (port.pump_rx() < 0 && port.hung_up() && port.try_reopen()) port.pump_rx();
        } else if ((fds[i].revents & POLLIN) != 0) {
          port.pump_rx(run.written.bytes[i]);
        }
        if (port.bytes_read_total() < run.written.bytes[i]) caught_up = false;
      }
      if (caught_up) break;
      if (monotonic_us() - wait_start > static_cast<uint64_t>(kLockstepWaitMs) * 1000u) {
        for (uint8_t i = 0; i < port_count; ++i)
          if (ports[i]->hung_up()) fprintf(stderr, "icam-host: lockstep: port %u closed and not back\n", i);
        fprintf(stderr, "icam-host: lockstep: bytes from the rig did not arrive in %d ms\n", kLockstepWaitMs);
        return kExitFault;
      }
      poll_ms = kPortPollMs;
    }
    g_clock.set_us(run.t_us);
    slam.step();
    nav.step();
    icam::lockstep::Done done;
    done.t_us = run.t_us;
    done.written.count = port_count;
    for (uint8_t i = 0; i < port_count; ++i) {
      if (!ports[i]->pump_tx(run.t_us, true)) {
        fprintf(stderr, "icam-host: lockstep: write to port %u failed: %s\n", i, strerror(errno));
        return kExitFault;
      }
      done.written.bytes[i] = ports[i]->bytes_written_total();
    }
    if (!peer.send(done)) return kExitFault;
  }
}

// --- wall clock -----------------------------------------------------------------------------

int run_wall_clock(icam::apps::SlamBoard* slam, icam::apps::NavBoard* nav) {
  FdUart* ports[4];
  int n = 0;
  if (slam) { ports[n++] = &g_laser; ports[n++] = &g_telemetry; }
  if (nav) ports[n++] = &g_vehicle;
  if (!(slam && nav)) ports[n++] = &g_boardlink;
  const uint64_t t0 = monotonic_us();
  while (!g_stop) {
    pollfd fds[4];
    for (int i = 0; i < n; ++i) fds[i] = {ports[i]->fd(), POLLIN, 0};
    ::poll(fds, static_cast<nfds_t>(n), 1);
    for (int i = 0; i < n; ++i) {
      if (ports[i]->pump_rx() < 0 && ports[i]->hung_up()) {
        // A pulled cable: keep running (the drivers notice the silence) and open the port
        // again once the rig has plugged a new pty in behind the same path.
        ports[i]->try_reopen();
      }
    }
    const uint64_t now = monotonic_us() - t0;
    g_clock.set_us(now);
    if (slam) slam->step();
    if (nav) nav->step();
    for (int i = 0; i < n; ++i) ports[i]->pump_tx(now, false);
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const int rc = parse(argc, argv, &o);
  if (rc >= 0) return rc;
  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);

  const bool run_slam = strcmp(o.board, "nav") != 0;
  const bool run_nav = strcmp(o.board, "slam") != 0;
  if (run_slam && (!open_port(&g_laser, o.laser, o.laser_baud, "laser") ||
                   !open_port(&g_telemetry, o.telemetry, o.telemetry_baud, "telemetry")))
    return kExitFault;
  if (run_nav && !open_port(&g_vehicle, o.vehicle, o.vehicle_baud, "vehicle")) return kExitFault;
  if (!(run_slam && run_nav) && !open_port(&g_boardlink, o.boardlink, o.boardlink_baud, "board link"))
    return kExitFault;
  if (o.lockstep_fd >= 0) fcntl(o.lockstep_fd, F_SETFL, fcntl(o.lockstep_fd, F_GETFL) & ~O_NONBLOCK);

  static icam::apps::SlamBoardParams slam_params;
  slam_params.laser.model = o.model;
  // The laser tty's rate is the one the client keeps: an RS-232 sensor found at another is
  // moved to it with SS (a USB model ignores it).
  slam_params.laser.bit_rate_bps = o.laser_baud;
  for (int i = 0; i < o.param_count; ++i) icam::host::apply_param(o.params[i], &slam_params);  // checked in parse()
  static icam::apps::NavBoardParams nav_params;
  if (o.altitude_m > 0) nav_params.follow.cruise_altitude_m = o.altitude_m;
  if (o.wall_distance_m > 0) nav_params.follow.wall_distance_m = o.wall_distance_m;
  if (o.speed_mps > 0) nav_params.follow.speed_mps = o.speed_mps;
  if (o.return_radius_m > 0) nav_params.follow.end.return_radius_m = o.return_radius_m;
  if (o.mission_time_s > 0) nav_params.follow.end.time_limit_s = o.mission_time_s;
  icam::hal::Uart& slam_link = run_nav ? static_cast<icam::hal::Uart&>(g_slam_side) : g_boardlink;
  icam::hal::Uart& nav_link = run_slam ? static_cast<icam::hal::Uart&>(g_nav_side) : g_boardlink;
  static icam::apps::SlamBoard slam(slam_params, g_laser, slam_link, g_telemetry, g_clock);
  static icam::apps::NavBoard nav(nav_params, g_vehicle, nav_link, g_clock);

  if (o.lockstep_fd >= 0) return run_lockstep(o.lockstep_fd, slam, nav);
  return run_wall_clock(run_slam ? &slam : nullptr, run_nav ? &nav : nullptr);
}
