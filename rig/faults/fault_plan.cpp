#include "rig/faults/fault_plan.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <set>

#include <Eigen/Geometry>

#include "rig/faults/wire_faults.h"
#include "rig/scenario/scenario_error.h"
#include "rig/world/world_error.h"

namespace rig::faults {

namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();
constexpr double kDefaultNoiseBurstS = 0.05;  // s: a burst of interference
constexpr double kDefaultRebootOffS = 0.5;    // s: power off before the sensor restarts
constexpr double kMaxGustWindMps = 10.0;      // m/s: as disturbances.gusts[].wind_mps
constexpr double kMaxGustAccelMps2 = 5.0;     // m/s^2: above full stick (g tan 17.5 deg = 3.1)
constexpr double kDefaultDoorOpeningS = 1.0;  // s: a door pushed open by hand
constexpr double kMaxDoorOpeningS = 60.0;     // s
constexpr double kMaxDoorSwingDeg = 180.0;    // deg, either way
constexpr double kMaxDoorSlideM = 20.0;       // m, either way
// s: a moving door is re-placed at most this often (200 Hz, five times the UTM-30LX's scan
// rate: a 1 m door swinging 90 deg in 1 s moves under 1 cm between placements). Each
// placement re-validates the world and rebuilds the caster's copy.
constexpr double kDoorUpdatePeriodS = 0.005;
constexpr double kDegToRad = M_PI / 180.0;

const std::set<std::string> kWires = {"laser", "vehicle", "telemetry"};
const std::set<std::string> kTargets = {"laser", "vehicle", "telemetry", "world"};

struct Kind {
  std::string name;
  bool on_wires;        // any of the three wires
  std::string device;   // "laser", "vehicle" or "world" for device faults, "" for wire faults
  std::set<std::string> params;
};

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> k = {
      {"byte_errors", true, "", {"rate", "direction"}},
      {"drop_bytes", true, "", {"rate", "count", "direction"}},
      {"bit_flip", true, "", {"rate", "count", "direction"}},
      {"insert_bytes", true, "", {"rate", "count", "direction"}},
      {"noise_burst", true, "", {"bytes", "probability", "direction"}},
      {"delay", true, "", {"delay_s", "jitter_s", "direction"}},
      {"stall", true, "", {"direction"}},
      {"cable_pull", true, "", {}},
      {"bit_rate_mismatch", true, "", {"bit_rate", "direction"}},
      {"silent", false, "laser", {}},
      {"stream_stop", false, "laser", {"after_scans"}},
      {"error_code", false, "laser", {"command", "status", "count"}},
      {"malfunction", false, "laser", {}},
      {"checksum_errors", false, "laser", {"probability"}},
      {"repeat_stamps", false, "laser", {"scans"}},
      {"stamp_jump", false, "laser", {"ms"}},
      {"stuck_ranges", false, "laser", {"scans"}},
      {"cut_reply", false, "laser", {"after_bytes"}},
      {"reboot", false, "laser", {"scip11"}},
      {"link_loss", false, "vehicle", {}},
      {"baro_stuck", false, "vehicle", {}},
      {"baro_noise", false, "vehicle", {"sigma_m"}},
      {"baro_fail", false, "vehicle", {}},
      {"yaw_jump", false, "vehicle", {"deg"}},
      {"yaw_fail", false, "vehicle", {}},
      {"battery_sag", false, "vehicle", {"drop_v"}},
      {"transmitter_loss", false, "vehicle", {}},
      {"pilot_take_over", false, "vehicle", {"u_x", "u_y", "u_z", "u_yaw"}},
      {"gust", false, "world", {"wind_x_mps", "wind_y_mps", "accel_x_mps2", "accel_y_mps2"}},
      {"door", false, "world", {"wall", "swing_deg", "slide_m", "hinge", "opening_s"}},
  };
  return k;
}

[[noreturn]] void refuse(const scenario::FaultEntry& e, const std::string& key, const std::string& problem) {
  throw scenario::ScenarioError(e.source.file, e.source.line,
                                e.source.key_path.empty() ? key : e.source.key_path + (key.empty() ? "" : "." + key),
                                problem);
}

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out.empty() ? "none" : out;
}

const Kind& kind_of(const scenario::FaultEntry& e) {
  if (kTargets.count(e.target) == 0)
    refuse(e, "target", "unknown fault target '" + e.target + "' (" + join(kTargets) + ")");
  for (const Kind& k : kinds()) {
    if (k.name != e.kind) continue;
    if (k.on_wires ? kWires.count(e.target) == 0 : k.device != e.target)
      refuse(e, "target", "fault kind '" + e.kind + "' applies to " + (k.on_wires ? "laser, vehicle or telemetry" : k.device) +
                              ", not '" + e.target + "'");
    for (const auto& [name, v] : e.params)
      if (k.params.count(name) == 0)
        refuse(e, "params." + name, "unknown parameter for '" + e.kind + "' (allowed: " + join(k.params) + ")");
    return k;
  }
  std::set<std::string> names;
  for (const Kind& k : kinds()) names.insert(k.name);
  refuse(e, "kind", "unknown fault kind '" + e.kind + "' (known: " + join(names) + ")");
}

double number(const scenario::FaultEntry& e, const std::string& name, double fallback, double lo, double hi,
              bool required = false) {
  auto it = e.params.find(name);
  if (it == e.params.end()) {
    if (required) refuse(e, "params", "fault '" + e.kind + "' needs parameter '" + name + "'");
    return fallback;
  }
  const double* v = std::get_if<double>(&it->second);
  if (!v) refuse(e, "params." + name, "expected a number, got '" + std::get<std::string>(it->second) + "'");
  if (!std::isfinite(*v) || *v < lo || *v > hi)
    refuse(e, "params." + name, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(*v));
  return *v;
}

std::string text(const scenario::FaultEntry& e, const std::string& name, const std::string& fallback) {
  auto it = e.params.find(name);
  if (it == e.params.end()) return fallback;
  if (const std::string* s = std::get_if<std::string>(&it->second)) return *s;
  // A status written unquoted (55) reads as a number: keep its two digits.
  const double v = std::get<double>(it->second);
  if (v >= 0 && v <= 99 && v == std::floor(v)) {
    char b[8];
    std::snprintf(b, sizeof b, "%02d", static_cast<int>(v));
    return b;
  }
  refuse(e, "params." + name, "expected text, got a number");
}

void direction(const scenario::FaultEntry& e, WireFaultRule& r) {
  const std::string d = text(e, "direction", "both");
  if (d == "both") r.to_board = r.from_board = true;
  else if (d == "to_board") r.to_board = true, r.from_board = false;
  else if (d == "from_board") r.to_board = false, r.from_board = true;
  else refuse(e, "params.direction", "must be to_board, from_board or both, got '" + d + "'");
}

// Checks one entry's parameters (and fills the wire rule when it is a wire fault).
void check(const scenario::FaultEntry& e, WireFaultRule* rule, const scenario::WireRates& rates) {
  const Kind& k = kind_of(e);
  WireFaultRule r;
  r.from_s = e.t_s;
  r.until_s = e.duration_s ? e.t_s + *e.duration_s : kForever;
  const std::string& n = e.kind;
  if (k.on_wires && n != "cable_pull") direction(e, r);
  if (n == "byte_errors") {
    r.kind = WireFaultKind::kByteErrors;
    r.rate = number(e, "rate", 0, 1e-9, 1, true);
  } else if (n == "drop_bytes" || n == "bit_flip" || n == "insert_bytes") {
    r.kind = n == "drop_bytes" ? WireFaultKind::kDropBytes : n == "bit_flip" ? WireFaultKind::kBitFlip : WireFaultKind::kInsertBytes;
    const bool has_rate = e.params.count("rate") != 0, has_count = e.params.count("count") != 0;
    if (has_rate == has_count) refuse(e, "params", "fault '" + n + "' needs exactly one of 'rate' and 'count'");
    if (has_rate) r.rate = number(e, "rate", 0, 1e-9, 1);
    else r.count = static_cast<int64_t>(number(e, "count", 0, 1, 1e9));
  } else if (n == "noise_burst") {
    r.kind = WireFaultKind::kNoiseBurst;
    r.burst_bytes = static_cast<int64_t>(number(e, "bytes", 32, 0, 1e6));
    r.rate = number(e, "probability", 0.5, 0, 1);
    if (!e.duration_s) r.until_s = e.t_s + kDefaultNoiseBurstS;
  } else if (n == "delay") {
    r.kind = WireFaultKind::kDelay;
    r.delay_s = number(e, "delay_s", 0, 0, 10, true);
    r.jitter_s = number(e, "jitter_s", 0, 0, 10);
  } else if (n == "stall" || n == "cable_pull" || n == "link_loss") {
    r.kind = WireFaultKind::kStall;
  } else if (n == "bit_rate_mismatch") {
    r.kind = WireFaultKind::kBitRateMismatch;
    r.receiver_bit_rate = static_cast<uint32_t>(number(e, "bit_rate", 0, 300, 12e6, true));
    r.line_bit_rate = e.target == "laser" ? rates.laser : e.target == "vehicle" ? rates.vehicle : rates.telemetry;
  } else if (n == "stream_stop") {
    number(e, "after_scans", 0, 0, 1e6, true);
  } else if (n == "error_code") {
    const std::string c = text(e, "command", "");
    if (c.size() != 2 && c != "*") refuse(e, "params.command", "a command's two letters (e.g. MD) or '*', got '" + c + "'");
    const std::string s = text(e, "status", "");
    if (s.size() != 2) refuse(e, "params.status", "a two-character SCIP status (e.g. \"0E\", \"55\"), got '" + s + "'");
    number(e, "count", 1, 1, 1e6);
  } else if (n == "checksum_errors") {
    number(e, "probability", 0, 0, 1, true);
  } else if (n == "repeat_stamps" || n == "stuck_ranges") {
    number(e, "scans", 0, 1, 1e6, true);
  } else if (n == "stamp_jump") {
    number(e, "ms", 0, -1e6, 1e6, true);
  } else if (n == "cut_reply") {
    number(e, "after_bytes", 0, 0, 1e6, true);
  } else if (n == "reboot") {
    number(e, "scip11", 0, 0, 1);
  } else if (n == "baro_noise") {
    number(e, "sigma_m", 0, 0, 10, true);
  } else if (n == "yaw_jump") {
    number(e, "deg", 0, -360, 360, true);
  } else if (n == "battery_sag") {
    number(e, "drop_v", 0, 0, 12, true);
  } else if (n == "pilot_take_over") {
    for (const char* p : {"u_x", "u_y", "u_z", "u_yaw"}) number(e, p, 0, -1, 1);
    if (!e.duration_s) refuse(e, "duration_s", "pilot_take_over needs duration_s (when the pilot gives back)");
  } else if (n == "gust") {
    if (!e.duration_s) refuse(e, "duration_s", "gust needs duration_s (how long it blows)");
    const double wx = number(e, "wind_x_mps", 0, -kMaxGustWindMps, kMaxGustWindMps);
    const double wy = number(e, "wind_y_mps", 0, -kMaxGustWindMps, kMaxGustWindMps);
    const double ax = number(e, "accel_x_mps2", 0, -kMaxGustAccelMps2, kMaxGustAccelMps2);
    const double ay = number(e, "accel_y_mps2", 0, -kMaxGustAccelMps2, kMaxGustAccelMps2);
    if (std::hypot(wx, wy) > kMaxGustWindMps)
      refuse(e, "params", "the gust's wind must be at most " + std::to_string(kMaxGustWindMps) + " m/s, got " +
                              std::to_string(std::hypot(wx, wy)));
    if (std::hypot(ax, ay) > kMaxGustAccelMps2)
      refuse(e, "params", "the gust's push must be at most " + std::to_string(kMaxGustAccelMps2) + " m/s^2, got " +
                              std::to_string(std::hypot(ax, ay)));
    if (wx == 0 && wy == 0 && ax == 0 && ay == 0)
      refuse(e, "params", "gust needs a wind (wind_x_mps, wind_y_mps) or a push (accel_x_mps2, accel_y_mps2)");
  } else if (n == "door") {
    if (e.params.count("wall") == 0) refuse(e, "params", "door needs parameter 'wall' (the id of the wall that moves)");
    if (text(e, "wall", "").empty()) refuse(e, "params.wall", "must be a wall id, got ''");
    const bool swing = e.params.count("swing_deg") != 0, slide = e.params.count("slide_m") != 0;
    if (swing == slide) refuse(e, "params", "door needs exactly one of 'swing_deg' and 'slide_m'");
    const double amount = swing ? number(e, "swing_deg", 0, -kMaxDoorSwingDeg, kMaxDoorSwingDeg)
                                : number(e, "slide_m", 0, -kMaxDoorSlideM, kMaxDoorSlideM);
    if (amount == 0) refuse(e, swing ? "params.swing_deg" : "params.slide_m", "must not be 0 (the door would not move)");
    if (e.params.count("hinge")) {
      if (!swing) refuse(e, "params.hinge", "only a swinging door has a hinge (remove it, or give swing_deg)");
      const std::string h = text(e, "hinge", "from");
      if (h != "from" && h != "to") refuse(e, "params.hinge", "must be from or to (the wall's end it turns about), got '" + h + "'");
    }
    const double opening_s = number(e, "opening_s", kDefaultDoorOpeningS, 0, kMaxDoorOpeningS);
    if (e.duration_s && *e.duration_s < opening_s)
      refuse(e, "duration_s", "a door that closes again must stay at least opening_s (" + std::to_string(opening_s) +
                                  " s) to open, got " + std::to_string(*e.duration_s));
  }
  if (rule) *rule = r;
}

// The index of a door's wall in the world; refuses an id the world does not have.
std::size_t door_wall(const scenario::FaultEntry& e, const world::World& w) {
  const std::string id = text(e, "wall", "");
  try {
    return w.index_of(id);
  } catch (const world::WorldError&) {
    refuse(e, "params.wall", "the world has no wall with id '" + id + "' (a door names the wall it moves by the wall's id)");
  }
}

}  // namespace

void validate_faults(const std::vector<scenario::FaultEntry>& entries, const world::World* world) {
  for (const auto& e : entries) {
    check(e, nullptr, scenario::WireRates{});
    if (world && e.kind == "door") door_wall(e, *world);
  }
}

FaultPlan::FaultPlan(const std::vector<scenario::FaultEntry>& entries, uint64_t seed, const scenario::WireRates& rates,
                     FaultTargets targets)
    : targets_(std::move(targets)), seed_(seed) {
  uint64_t salt = 1;
  for (const char* w : {"laser", "vehicle", "telemetry"})
    wires_.push_back(std::make_unique<WireFaults>(w, seed * 6364136223846793005ull + 1442695040888963407ull * salt++));
  records_.reserve(entries.size());
  for (const auto& e : entries) {
    FaultRecord r;
    r.entry = e;
    r.end_s = e.duration_s ? e.t_s + *e.duration_s : kForever;
    if (e.kind == "noise_burst" && !e.duration_s) r.end_s = e.t_s + kDefaultNoiseBurstS;
    if (e.kind == "reboot" && !e.duration_s) r.end_s = e.t_s + kDefaultRebootOffS;
    records_.push_back(r);
  }
  for (auto& r : records_) {
    const scenario::FaultEntry& e = r.entry;
    WireFaultRule rule;
    check(e, &rule, rates);
    const Kind& k = kind_of(e);
    if (k.device == "laser" && !targets_.hokuyo) refuse(e, "target", "this run has no Hokuyo to fail");
    if (k.device == "vehicle" && !targets_.vehicle) refuse(e, "target", "this run has no AR100B to fail");
    if (e.kind == "gust" && !targets_.physics) refuse(e, "target", "this run has no physics for the gust to blow on");
    if (e.kind == "door") {
      if (!targets_.world) refuse(e, "target", "this run has no world for the door to move in");
      door_wall(e, *targets_.world);
    }
    if (e.kind == "cable_pull" && !targets_.cable) refuse(e, "kind", "this run cannot pull cables");
    if (k.on_wires || e.kind == "link_loss") {
      rule.injected = &r.injected;
      hook(e.target);  // exists
      for (auto& w : wires_)
        if (w->wire() == e.target) w->add(rule);
    }
  }
}

FaultPlan::~FaultPlan() = default;

WireFaultHook* FaultPlan::hook(const std::string& wire) {
  for (auto& w : wires_)
    if (w->wire() == wire) return w.get();
  throw std::invalid_argument("no wire '" + wire + "'");
}

uint64_t FaultPlan::total_injected() const {
  uint64_t n = 0;
  for (const auto& r : records_) n += r.injected;
  return n;
}

void FaultPlan::emit(double t_s, const std::string& name, const FaultRecord& r, nlohmann::json extra) {
  if (!targets_.event) return;
  nlohmann::json d = {{"target", r.entry.target}, {"fault", r.entry.kind},
                      {"where", r.entry.source.file + ":" + std::to_string(r.entry.source.line)}};
  if (std::isfinite(r.end_s)) d["until_s"] = r.end_s;
  d["injected"] = r.injected;
  for (auto& [k, v] : extra.items()) d[k] = v;
  targets_.event(t_s, name, d);
}

void FaultPlan::step(double t_s) {
  for (auto& r : records_) {
    if (!r.started && t_s >= r.entry.t_s) {
      r.started = true;
      start(r, t_s);
      emit(t_s, "fault_start", r);
    }
    if (r.started && !r.ended && t_s >= r.end_s) {
      r.ended = true;
      end(r, t_s);
      emit(t_s, "fault_end", r);
    }
    if (r.watch_recovery) watch(r, t_s);
    if (r.counting) r.injected = device_count(r.entry.kind) - r.device_count_before;
  }
  move_doors(t_s);
}

uint64_t FaultPlan::device_count(const std::string& kind) const {
  const auto* h = targets_.hokuyo;
  if (!h) return 0;
  const auto& f = h->faults();
  if (kind == "stuck_ranges") return f.stuck_scans_sent;
  if (kind == "repeat_stamps") return f.repeated_stamps_sent;
  if (kind == "stamp_jump") return f.stamp_jumps_sent;
  if (kind == "scip11_replies") return f.scip11_replies_sent;
  return 0;
}

void FaultPlan::move_doors(double t_s) {
  for (Door& d : doors_) {
    auto ramp = [&](double from_s) {
      return d.opening_s > 0 ? std::clamp((t_s - from_s) / d.opening_s, 0.0, 1.0) : (t_s >= from_s ? 1.0 : 0.0);
    };
    const double f = t_s >= d.close_from_s ? 1.0 - ramp(d.close_from_s) : ramp(d.open_from_s);
    if (f == d.fraction) continue;
    if (t_s >= d.next_update_s || f == 0.0 || f == 1.0) place_door(d, f, t_s);
  }
}

void FaultPlan::place_door(Door& d, double fraction, double t_s) {
  Eigen::Vector2d a = d.closed_a_m, b = d.closed_b_m;
  if (d.swing) {
    const Eigen::Rotation2Dd turn(fraction * d.amount);
    if (d.hinge_at_b) a = b + turn * (d.closed_a_m - b);
    else b = a + turn * (d.closed_b_m - a);
  } else {
    const Eigen::Vector2d along = (d.closed_b_m - d.closed_a_m).normalized() * (fraction * d.amount);
    a += along;
    b += along;
  }
  targets_.world->move_wall(d.wall, a, b);
  if (targets_.caster) targets_.caster->sync(*targets_.world);
  if (targets_.physics) targets_.physics->sync_world(*targets_.world);
  d.fraction = fraction;
  d.next_update_s = t_s + kDoorUpdatePeriodS;
  if (fraction == 0.0 || fraction == 1.0)
    emit(t_s, fraction == 1.0 ? "door_open" : "door_closed", records_[d.record],
         {{"wall", targets_.world->walls[d.wall].id}, {"from_m", {a.x(), a.y()}}, {"to_m", {b.x(), b.y()}}});
}

void FaultPlan::watch(FaultRecord& r, double t_s) {
  auto* h = targets_.hokuyo;
  if (!h || !r.started) return;
  if (std::isnan(r.ref_s)) {
    if (r.entry.kind == "stream_stop") {
      if (h->faults().streams_stopped > r.streams_stopped_before) r.ref_s = t_s;
    } else if (r.entry.kind == "error_code") {
      r.ref_s = r.entry.t_s;
    } else if (r.ended) {
      r.ref_s = r.end_s;
    }
    return;
  }
  if (!std::isnan(r.recovered_s)) return;
  const double started = h->stream_started_s();
  if (started >= r.ref_s && h->last_stream_block_s() >= started) {
    r.recovered_s = h->last_stream_block_s();
    r.watch_recovery = false;
    emit(t_s, "fault_recovered", r, {{"recover_s", r.recovered_s - r.ref_s}, {"from_s", r.ref_s}});
  }
}

void FaultPlan::start(FaultRecord& r, double t_s) {
  const scenario::FaultEntry& e = r.entry;
  const std::string& k = e.kind;
  auto num = [&](const char* n, double d) { return number(e, n, d, -1e12, 1e12); };
  if (e.target == "laser" && targets_.hokuyo) {
    // Faults after which the stream has to come back: time the firmware's recovery.
    static const std::set<std::string> watched = {"cable_pull", "stall", "stream_stop", "silent", "reboot",
                                                  "error_code", "malfunction", "noise_burst", "bit_rate_mismatch"};
    r.watch_recovery = watched.count(k) != 0 && (k == "stream_stop" || k == "error_code" || std::isfinite(r.end_s));
    r.streams_stopped_before = targets_.hokuyo->faults().streams_stopped;
  }
  if (k == "cable_pull") {
    targets_.cable(e.target, false, t_s);
    ++r.injected;
    return;
  }
  if (k == "stuck_ranges" || k == "repeat_stamps" || k == "stamp_jump") {
    // Counted by the twin as the scans go out; an earlier entry of the kind stops counting.
    for (auto& o : records_)
      if (&o != &r && o.counting && o.entry.kind == k) o.counting = false;
    r.counting = true;
    r.device_count_before = device_count(k);
  }
  if (k == "reboot") r.scip11_before = device_count("scip11_replies");
  if (e.target == "world") {
    if (k == "gust") {
      physics::Gust g;
      g.start_s = t_s;
      g.duration_s = r.end_s - t_s;
      g.wind_mps = {num("wind_x_mps", 0), num("wind_y_mps", 0)};
      g.accel_mps2 = {num("accel_x_mps2", 0), num("accel_y_mps2", 0), 0.0};
      targets_.physics->add_gust(g);
    } else if (k == "door") {
      Door d;
      d.record = static_cast<std::size_t>(&r - records_.data());
      d.wall = door_wall(e, *targets_.world);
      d.closed_a_m = targets_.world->walls[d.wall].a_m;
      d.closed_b_m = targets_.world->walls[d.wall].b_m;
      d.swing = e.params.count("swing_deg") != 0;
      d.hinge_at_b = text(e, "hinge", "from") == "to";
      d.amount = d.swing ? num("swing_deg", 0) * kDegToRad : num("slide_m", 0);
      d.opening_s = num("opening_s", kDefaultDoorOpeningS);
      d.open_from_s = t_s;
      d.next_update_s = t_s;
      doors_.push_back(d);
    }
    ++r.injected;  // one gust; one door movement (a close at the end is a second)
    return;
  }
  auto* h = targets_.hokuyo;
  if (e.target == "laser" && h) {
    auto& f = h->faults();
    if (k == "silent") {
      f.silent_from_s = t_s;
      f.silent_until_s = r.end_s;
    } else if (k == "stream_stop") {
      f.stream_stops_after_scans = static_cast<uint32_t>(num("after_scans", 0));
    } else if (k == "error_code") {
      const std::string c = text(e, "command", "**"), s = text(e, "status", "00");
      f.forced_status_command[0] = c == "*" ? '*' : c[0];
      f.forced_status_command[1] = c == "*" ? '*' : c[1];
      f.forced_status[0] = s[0];
      f.forced_status[1] = s[1];
      f.forced_status_count = static_cast<uint32_t>(num("count", 1));
    } else if (k == "malfunction") {
      h->set_malfunction(true);
    } else if (k == "checksum_errors") {
      f.data_checksum_error_probability = num("probability", 0);
    } else if (k == "repeat_stamps") {
      f.repeat_stamp_scans = static_cast<uint32_t>(num("scans", 1));
    } else if (k == "stamp_jump") {
      f.stamp_offset_ms += static_cast<int32_t>(num("ms", 0));
    } else if (k == "stuck_ranges") {
      f.stuck_range_scans = static_cast<uint32_t>(num("scans", 1));
    } else if (k == "cut_reply") {
      f.cut_next_reply_after_bytes = static_cast<size_t>(num("after_bytes", 0));
    } else if (k == "reboot") {
      if (num("scip11", 0) > 0.5) h->set_start_in_scip11(true);
      h->power_off();
    }
    if (kind_of(e).device == "laser" && !r.counting) ++r.injected;
    return;
  }
  auto* v = targets_.vehicle;
  if (e.target == "vehicle" && v && kind_of(e).device == "vehicle") {
    if (k == "baro_fail") v->set_barometer_failed(true);
    else if (k == "baro_stuck") v->set_barometer_stuck(true);
    else if (k == "yaw_fail") v->set_yaw_failed(true);
    else if (k == "transmitter_loss") v->set_transmitter_signal(false);
    else if (k == "pilot_take_over") v->pilot_take_over({num("u_x", 0), num("u_y", 0), num("u_z", 0), num("u_yaw", 0)});
    if (k != "link_loss") ++r.injected;  // link_loss counts the bytes it dropped
  }
}

void FaultPlan::end(FaultRecord& r, double t_s) {
  const scenario::FaultEntry& e = r.entry;
  const std::string& k = e.kind;
  if (k == "cable_pull") {
    targets_.cable(e.target, true, t_s);
    return;
  }
  if (k == "door") {
    for (Door& d : doors_)
      if (d.record == static_cast<std::size_t>(&r - records_.data())) d.close_from_s = t_s;
    ++r.injected;
    return;
  }
  if (auto* h = targets_.hokuyo; h && e.target == "laser") {
    auto& f = h->faults();
    if (k == "malfunction") h->set_malfunction(false);
    else if (k == "checksum_errors") f.data_checksum_error_probability = 0;
    else if (k == "reboot") {
      h->power_on(t_s);
      h->set_start_in_scip11(std::nullopt);
    }
  }
  if (auto* v = targets_.vehicle; v && e.target == "vehicle") {
    if (k == "baro_fail") v->set_barometer_failed(false);
    else if (k == "baro_stuck") v->set_barometer_stuck(false);
    else if (k == "yaw_fail") v->set_yaw_failed(false);
    else if (k == "transmitter_loss") v->set_transmitter_signal(true);
    else if (k == "pilot_take_over") v->pilot_give_back();
  }
}

void FaultPlan::adjust_vehicle_sensors(devices::ar100b::VehicleSensors& s, double t_s) {
  for (auto& r : records_) {
    if (r.entry.target != "vehicle" || !r.started) continue;
    const bool active = !r.ended && t_s < r.end_s;
    const std::string& k = r.entry.kind;
    const scenario::FaultEntry& e = r.entry;
    if (k == "yaw_jump") {
      // A jump stays (the vehicle's estimate re-references) until the fault's end, if any.
      if (active) s.yaw_rad = std::remainder(s.yaw_rad + number(e, "deg", 0, -360, 360) * M_PI / 180.0, 2 * M_PI);
    } else if (!active) {
      continue;
    } else if (k == "baro_noise") {
      s.altitude_m += std::normal_distribution<double>(0.0, number(e, "sigma_m", 0, 0, 10))(rng_);
    } else if (k == "battery_sag") {
      s.battery_v -= number(e, "drop_v", 0, 0, 12);
    }
  }
}

nlohmann::json FaultPlan::summary() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : records_) {
    nlohmann::json j = {{"t_s", r.entry.t_s}, {"target", r.entry.target}, {"kind", r.entry.kind},
                        {"started", r.started}, {"ended", r.ended}, {"injected", r.injected},
                        {"where", r.entry.source.file + ":" + std::to_string(r.entry.source.line)}};
    if (r.entry.duration_s) j["duration_s"] = *r.entry.duration_s;
    if (!std::isnan(r.ref_s)) j["recovery_from_s"] = r.ref_s;
    if (r.entry.kind == "reboot" && r.started) {
      // Replies the twin sent in SCIP 1.1 since this reboot (its power-up mode when scip11: 1).
      j["scip11_replies"] = device_count("scip11_replies") - r.scip11_before;
    }
    for (const Door& d : doors_)
      if (d.record == static_cast<std::size_t>(&r - records_.data())) j["door_open_fraction"] = d.fraction;
    if (r.watch_recovery || !std::isnan(r.recovered_s)) {
      j["recovered"] = !std::isnan(r.recovered_s);
      if (!std::isnan(r.recovered_s)) j["recover_s"] = r.recovered_s - r.ref_s;
    }
    out.push_back(j);
  }
  return out;
}

}  // namespace rig::faults
