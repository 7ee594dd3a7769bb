#include "rig/scenario/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "rig/scenario/world_reader.h"
#include "rig/scenario/yaml_fields.h"

namespace rig::scenario {
namespace {

using detail::Field;
using detail::FieldMap;

// Parameter ranges. Each is what the rig can simulate sensibly; outside it is a typo.
constexpr double kMaxTimeLimit_s = 86400.0;  // a day of simulated time
constexpr double kMaxWind_mps = 10.0;        // indoor gusts; a fan in a hall, not a storm
constexpr double kMaxAirflowStrength = 5.0;  // gain on the physics table's nominal effect
constexpr double kMaxSigma_m = 1.0;
constexpr double kMaxDrift_mps = 1.0;
constexpr double kMaxYawDrift_dps = 90.0;
constexpr double kMinWallDistance_m = 0.6;   // the vehicle is 1 m across: 0.5 m is touching
constexpr double kMaxWallDistance_m = 10.0;
constexpr double kMaxSpeed_mps = 2.0;        // the AR100B indoors
constexpr double kMinAltitude_m = 0.3;
constexpr double kMaxAltitude_m = 5.0;

std::string join(const std::vector<uint32_t>& v) {
  std::string out;
  for (uint32_t x : v) out += (out.empty() ? "" : ", ") + std::to_string(x);
  return out;
}

// The text of line (0-based) of text, for hints about a parse error there.
std::string line_of(std::string_view text, int line) {
  std::size_t at = 0;
  for (int i = 0; i < line && at != std::string_view::npos; ++i) {
    at = text.find('\n', at);
    if (at != std::string_view::npos) ++at;
  }
  if (at == std::string_view::npos || at >= text.size()) return {};
  return std::string(text.substr(at, text.find('\n', at) - at));
}

YAML::Node parse_yaml(std::string_view text, const std::string& file_name) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    std::string problem = "not valid YAML: " + e.msg;
    // '>' starts a folded block in YAML, so an unquoted ">=" is a syntax error, and the
    // parser's own words ("unknown token") do not say so.
    const std::string l = line_of(text, e.mark.line);
    if (l.find(": >=") != std::string::npos) problem += " (write operators quoted: op: \">=\")";
    throw ScenarioError(file_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", problem);
  }
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string(), 0, "", "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

uint32_t bit_rate(const Field& f, const std::vector<uint32_t>& allowed) {
  const uint64_t v = f.unsigned_integer();
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    f.fail("must be one of " + join(allowed) + ", got " + std::to_string(v));
  }
  return static_cast<uint32_t>(v);
}

double time_within(const Field& f, double limit_s) {
  const double t = f.non_negative(f.number());
  if (t > limit_s) {
    std::ostringstream m;
    m << "is after time_limit_s (" << t << " > " << limit_s << ")";
    f.fail(m.str());
  }
  return t;
}

void read_bit_rates(const Field& f, WireRates& r) {
  FieldMap m(f);
  if (auto v = m.optional("laser")) r.laser = bit_rate(*v, laser_bit_rates());
  if (auto v = m.optional("vehicle")) r.vehicle = bit_rate(*v, serial_bit_rates());
  if (auto v = m.optional("telemetry")) r.telemetry = bit_rate(*v, serial_bit_rates());
  m.finish();
}

void read_ports(const Field& f, WirePorts& p) {
  FieldMap m(f);
  auto name = [](const Field& v) { return PortName{v.text(), v.source()}; };
  if (auto v = m.optional("laser")) p.laser = name(*v);
  if (auto v = m.optional("vehicle")) p.vehicle = name(*v);
  if (auto v = m.optional("telemetry")) p.telemetry = name(*v);
  m.finish();
  // Only the telemetry comes over a WLAN module; the laser and the quad link are UARTs.
  for (const auto* port : {&p.laser, &p.vehicle})
    if (*port && (*port)->name.rfind("udp:", 0) == 0)
      throw ScenarioError((*port)->source.file, (*port)->source.line, (*port)->source.key_path,
                          "only the telemetry may be a UDP address, got '" + (*port)->name + "'");
}

LaserModel read_laser(const Field& f) {
  FieldMap m(f);
  const Field model = m.required("model");
  m.finish();
  const std::string s = model.text();
  if (s == "utm-30lx") return LaserModel::kUtm30lx;
  if (s == "urg-04lx") return LaserModel::kUrg04lx;
  model.fail("must be one of utm-30lx, urg-04lx, got '" + s + "'");
}

void read_overrides(const Field& f, std::map<std::string, VehicleOverride>& out) {
  FieldMap m(f);
  for (const std::string& key : m.keys()) {
    const Field v = *m.optional(key);
    // The physics table checks names and ranges later; here only the form.
    if (!detail::is_identifier(key)) v.fail("a parameter name must be lower-case (a-z, 0-9, _)");
    out[key] = VehicleOverride{v.number(), v.source()};
  }
  m.finish();
}

std::vector<PilotEpisode> read_pilot(const Field& f, double limit_s) {
  std::vector<PilotEpisode> out;
  for (const Field& item : f.items()) {
    FieldMap m(item);
    PilotEpisode e;
    const Field take = m.required("take_over_s");
    e.take_over_s = time_within(take, limit_s);
    const Field give = m.required("give_back_s");
    e.give_back_s = time_within(give, limit_s);
    if (e.give_back_s <= e.take_over_s) give.fail("must be after take_over_s");
    if (!out.empty() && e.take_over_s < out.back().give_back_s) {
      take.fail("overlaps the previous episode (it gives back at " +
                std::to_string(out.back().give_back_s) + " s)");
    }
    if (auto sticks = m.optional("sticks")) {
      for (const Field& s : sticks->items()) {
        FieldMap sm(s);
        StickCommand c;
        const Field t = sm.required("t_s");
        c.t_s = t.number();
        if (c.t_s < e.take_over_s || c.t_s >= e.give_back_s) {
          t.fail("must be within the episode [take_over_s, give_back_s)");
        }
        if (!e.sticks.empty() && c.t_s <= e.sticks.back().t_s) t.fail("must be after the previous stick entry");
        auto deflection = [&](const char* key, double& out_u) {
          if (auto u = sm.optional(key)) out_u = u->within(u->number(), -1, 1);
        };
        deflection("u_x", c.u_x);
        deflection("u_y", c.u_y);
        deflection("u_z", c.u_z);
        deflection("u_yaw", c.u_yaw);
        sm.finish();
        e.sticks.push_back(c);
      }
    }
    m.finish();
    out.push_back(std::move(e));
  }
  return out;
}

void read_disturbances(const Field& f, double limit_s, Disturbances& d) {
  FieldMap m(f);
  if (auto gusts = m.optional("gusts")) {
    for (const Field& g : gusts->items()) {
      FieldMap gm(g);
      Gust gust;
      gust.t_s = time_within(gm.required("t_s"), limit_s);
      const Field dur = gm.required("duration_s");
      gust.duration_s = dur.positive(dur.number());
      const Field wind = gm.required("wind_mps");
      gust.wind_mps = wind.point();
      if (gust.wind_mps.norm() > kMaxWind_mps) wind.fail("must be at most 10 m/s");
      gm.finish();
      d.gusts.push_back(gust);
    }
  }
  if (auto a = m.optional("wall_airflow")) {
    FieldMap am(*a);
    if (auto e = am.optional("enabled")) d.wall_airflow.enabled = e->boolean();
    if (auto s = am.optional("strength")) {
      d.wall_airflow.strength = s->within(s->number(), 0, kMaxAirflowStrength);
    }
    am.finish();
  }
  if (auto n = m.optional("sensor_noise")) {
    FieldMap nm(*n);
    auto read = [&](const char* key, double hi, std::optional<double>& out) {
      if (auto v = nm.optional(key)) out = v->within(v->number(), 0, hi);
    };
    read("laser_range_sigma_m", kMaxSigma_m, d.sensor_noise.laser_range_sigma_m);
    read("barometer_sigma_m", kMaxSigma_m, d.sensor_noise.barometer_sigma_m);
    read("barometer_drift_mps", kMaxDrift_mps, d.sensor_noise.barometer_drift_mps);
    read("yaw_drift_dps", kMaxYawDrift_dps, d.sensor_noise.yaw_drift_dps);
    nm.finish();
  }
  m.finish();
}

std::vector<FaultEntry> read_faults(const Field& f, double limit_s) {
  std::vector<FaultEntry> out;
  for (const Field& item : f.items()) {
    FieldMap m(item);
    FaultEntry e;
    e.source = item.source();
    e.t_s = time_within(m.required("t_s"), limit_s);
    e.target = m.required("target").identifier();
    e.kind = m.required("kind").identifier();
    if (auto d = m.optional("duration_s")) e.duration_s = d->positive(d->number());
    if (auto p = m.optional("params")) {
      FieldMap pm(*p);
      for (const std::string& key : pm.keys()) {
        const Field v = *pm.optional(key);
        if (!detail::is_identifier(key)) v.fail("a parameter name must be lower-case (a-z, 0-9, _)");
        if (!v.is_scalar()) v.fail("a fault parameter must be a number or text");
        // A plain scalar that reads as a number is one; anything else is text.
        try {
          e.params[key] = v.number();
        } catch (const ScenarioError&) {
          e.params[key] = v.text();
        }
      }
      pm.finish();
    }
    m.finish();
    out.push_back(std::move(e));
  }
  // The schedule runs in time order; entries at one time keep the file's order.
  std::stable_sort(out.begin(), out.end(),
                   [](const FaultEntry& a, const FaultEntry& b) { return a.t_s < b.t_s; });
  return out;
}

void read_end(const Field& f, double limit_s, EndCondition& end) {
  FieldMap m(f);
  const Field kind = m.required("kind");
  const std::string k = kind.text();
  if (k == "back_at_start") {
    end.kind = EndKind::kBackAtStart;
    if (auto r = m.optional("radius_m")) end.radius_m = r->within(r->positive(r->number()), 0, 5);
    if (auto t = m.optional("min_travel_m")) end.min_travel_m = t->non_negative(t->number());
  } else if (k == "time") {
    end.kind = EndKind::kTime;
    const Field a = m.required("after_s");
    end.after_s = time_within(a, limit_s);
    if (end.after_s <= 0) a.fail("must be > 0, got 0");
  } else if (k == "coverage") {
    end.kind = EndKind::kCoverage;
    const Field fr = m.required("fraction");
    end.fraction = fr.within(fr.number(), 0, 1);
    if (end.fraction <= 0) fr.fail("must be > 0, got 0");
  } else {
    kind.fail("must be one of back_at_start, time, coverage, got '" + k + "'");
  }
  m.finish();
}

void read_mission(const Field& f, double limit_s, Mission& mission) {
  FieldMap m(f);
  if (auto w = m.optional("wall_distance_m")) {
    mission.wall_distance_m = w->within(w->number(), kMinWallDistance_m, kMaxWallDistance_m);
  }
  if (auto s = m.optional("speed_mps")) mission.speed_mps = s->within(s->positive(s->number()), 0, kMaxSpeed_mps);
  if (auto a = m.optional("altitude_m")) {
    mission.altitude_m = a->within(a->number(), kMinAltitude_m, kMaxAltitude_m);
  }
  read_end(m.required("end"), limit_s, mission.end);
  m.finish();
}

std::vector<PassCriterion> read_criteria(const Field& f) {
  std::vector<PassCriterion> out;
  for (const Field& item : f.items()) {
    FieldMap m(item);
    PassCriterion c;
    c.source = item.source();
    c.metric = m.required("metric").identifier();
    const Field op = m.required("op");
    const std::string o = op.text();
    if (o == "<=") c.op = CompareOp::kLessEqual;
    else if (o == ">=") c.op = CompareOp::kGreaterEqual;
    else if (o == "==") c.op = CompareOp::kEqual;
    else op.fail("must be one of <=, >=, == (quoted), got '" + o + "'");
    c.limit = m.required("limit").number();
    m.finish();
    out.push_back(c);
  }
  return out;
}

}  // namespace

const std::vector<uint32_t>& laser_bit_rates() {
  // scip2.md, SS: 019200, 038400 (some models), 057600, 115200, 250000, 500000, 750000.
  static const std::vector<uint32_t> rates{19200, 38400, 57600, 115200, 250000, 500000, 750000};
  return rates;
}

const std::vector<uint32_t>& serial_bit_rates() {
  static const std::vector<uint32_t> rates{9600, 19200, 38400, 57600, 115200, 230400};
  return rates;
}

Scenario parse_scenario(std::string_view yaml, const std::string& file_name,
                        const std::filesystem::path& base_dir) {
  Scenario sc;
  sc.source_file = file_name;
  const YAML::Node root = parse_yaml(yaml, file_name);
  const Field top(root, &sc.source_file, "");
  FieldMap m(top);

  sc.name = m.required("name").identifier();
  if (auto d = m.optional("description")) sc.description = d->text();
  // The time limit first: other times are checked against it.
  const Field limit = m.required("time_limit_s");
  sc.time_limit_s = limit.within(limit.positive(limit.number()), 0, kMaxTimeLimit_s);
  sc.seed = m.required("seed").unsigned_integer();

  const Field world = m.required("world");
  if (world.is_scalar()) {
    // A world file, relative to this scenario's directory; its errors name that file.
    const std::filesystem::path path = (base_dir / world.text()).lexically_normal();
    sc.world_source.file = path.string();
    std::string text;
    try {
      text = read_file(path);
    } catch (const ScenarioError&) {
      world.fail("cannot read the world file " + path.string());
    }
    const YAML::Node world_root = parse_yaml(text, sc.world_source.file);
    read_world(Field(world_root, &sc.world_source.file, ""), sc.world, sc.world_source);
  } else {
    sc.world_source.file = sc.source_file;
    read_world(world, sc.world, sc.world_source);
  }
  if (auto s = m.optional("start")) detail::read_start(*s, sc.world, sc.world_source);
  detail::check_start_clearance(sc.world, sc.world_source);

  if (auto v = m.optional("vehicle_overrides")) read_overrides(*v, sc.vehicle_overrides);
  if (auto l = m.optional("laser")) sc.laser = read_laser(*l);
  if (auto b = m.optional("bit_rates")) read_bit_rates(*b, sc.bit_rates);
  if (auto p = m.optional("ports")) read_ports(*p, sc.ports);
  if (auto p = m.optional("pilot")) sc.pilot = read_pilot(*p, sc.time_limit_s);
  if (auto d = m.optional("disturbances")) read_disturbances(*d, sc.time_limit_s, sc.disturbances);
  if (auto f = m.optional("faults")) sc.faults = read_faults(*f, sc.time_limit_s);
  read_mission(m.required("mission"), sc.time_limit_s, sc.mission);
  sc.pass_criteria = read_criteria(m.required("pass_criteria"));
  m.finish();
  return sc;
}

WorldFile load_world_file(const std::filesystem::path& file) {
  WorldFile w;
  w.source.file = file.string();
  const std::string text = read_file(file);
  const YAML::Node root = parse_yaml(text, w.source.file);
  read_world(Field(root, &w.source.file, ""), w.world, w.source);
  return w;
}

Scenario load_scenario(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  return parse_scenario(text, file.string(), file.parent_path());
}

}  // namespace rig::scenario
